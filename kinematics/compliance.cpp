#include "kinematics/compliance.hpp"

#include <Eigen/LU>
#include <cmath>
#include <fmt/format.h>

namespace hardpoint {

namespace {

using P = Point;

// Rows of a linkage of one to kMaxBodies bodies plus its unknowns: the Newton system's size.
constexpr int kMaxSystem = kMaxUnknowns + kMaxUnknowns;
using MatS = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxSystem, kMaxSystem>;
using VecS = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSystem, 1>;

// Forward-difference step of the second-order block: rad and mm.
constexpr double kDifference = 1e-6;

// The rows' balance J^T t - Q + dV/dx at `pose` (stages solved), and the residuals f.
struct Balance {
  VecN f, balance;
  double load_scale = 0;  // the largest generalised force of the load and the elements
  std::string_view problem;  // why there is none (the T-bar cannot be assembled)
};

// A T-bar's twist moment (N mm) with this corner at `pose` and the other corner's drop-link end
// at `other_lower`, and the twist's rate per mm of this corner's lower end's move along the link
// (the link's unit vector u, from the lower end up): J d(heave, twist) = (u . d lower) e_side,
// J the links' length rates in (heave, twist) (tbar.hpp). nullopt: the T cannot be assembled.
struct TBarTwist {
  double moment = 0, rate = 0;
  Vec3 u = Vec3::Zero();
};
std::optional<TBarTwist> tbar_twist(const CornerCompliance& k, const Pose& pose, const Vec3& other_lower) {
  const TBar& t = *k.tbar;
  std::array<Vec3, 2> lower;
  lower[std::size_t(k.side)] = pose.apply(k.lower);
  lower[std::size_t(1 - k.side)] = other_lower;
  const std::optional<TBarPose> at = solve_tbar(t, lower, {});
  if (!at) return std::nullopt;
  Eigen::Matrix2d j;
  tbar_residual(t, *at, lower, &j);
  const Vec3 u = (tbar_point(t, *at, t.end[std::size_t(k.side)]) - lower[std::size_t(k.side)]).normalized();
  return TBarTwist{k.bar * at->twist, j.inverse()(1, k.side), u};
}

// J_l(theta)^-1 = I - [theta]x / 2 + c [theta]x^2, c = 1/phi^2 - (1 + cos phi) / (2 phi sin phi),
// phi = |theta|; its series below 1e-4 rad.
Eigen::Matrix3d left_jacobian_inverse(const Vec3& theta) {
  const double phi = theta.norm();
  const double c = phi < 1e-4 ? 1.0 / 12 + phi * phi / 720
                              : 1 / (phi * phi) - (1 + std::cos(phi)) / (2 * phi * std::sin(phi));
  Eigen::Matrix3d cross;
  cross << 0, -theta.z(), theta.y(), theta.z(), 0, -theta.x(), -theta.y(), theta.x(), 0;
  return Eigen::Matrix3d::Identity() - 0.5 * cross + c * cross * cross;
}

Balance balance_at(const CornerModel& m, const CornerCompliance& k, const CornerInput& in, const BodyPose& body,
                   const WheelLoad& load, const Pose* other, const Pose& pose, const VecN& t, MatN* jacobian) {
  const Linkage& l = m.linkage;
  Balance b;
  MatN J;
  linkage_residual(l, in, pose, b.f, &J);
  VecN q = upright_load(l, pose, wheel_wrench(m, in, pose, body, load));
  const Stage* arm = k.bar > 0 && !k.tbar ? stage_of(m, kBarArm) : nullptr;
  std::optional<TBarTwist> tbar;
  if (k.tbar) {
    tbar = tbar_twist(k, pose, other ? other->apply(k.other_lower) : k.other_lower.p);
    if (!tbar) {
      b.problem = "the T-bar cannot be assembled on the compliant corners";
      return b;
    }
  }
  // An A-arm's turn about its pivot axis, from static, and the axis's across direction at its
  // ball joint (the joint's velocity along it over the radius is the turn's rate).
  struct Torsion {
    double moment = 0;  // N mm: stiffness times turn
    BodyPoint ball;
    Vec3 across = Vec3::Zero();
  };
  FixedList<Torsion, 2> torsion;
  for (int i = 0; i < 2; ++i) {
    if (k.arm_torsion[std::size_t(i)] == 0) continue;
    const Point pivot = i == 0 ? P::CHAS_LowFor : P::CHAS_UppFor, aft = i == 0 ? P::CHAS_LowAft : P::CHAS_UppAft;
    const BodyPoint ball = m.body_point(i == 0 ? P::UPRI_LowPnt : P::UPRI_UppPnt);
    const Vec3 axis = (m[aft] - m[pivot]).normalized();
    auto across_axis = [&](const Vec3& p) { const Vec3 r = p - m[pivot]; return Vec3(r - r.dot(axis) * axis); };
    const Vec3 r0 = across_axis(ball.p), r = across_axis(pose.apply(ball));
    const double turn = std::atan2(axis.dot(r0.cross(r)), r0.dot(r));
    torsion.push({k.arm_torsion[std::size_t(i)] * turn, ball, axis.cross(r) / r.squaredNorm()});
  }
  if (k.spring > 0 || k.torsion_bar > 0 || k.third > 0 || arm || tbar || torsion.count) {
    // The elements' energy gradient: their stretch times their rate per unit of each unknown.
    const std::pair<Point, Point>& s = m.layout.spring;
    const BodyPoint end = m.body_point(s.first), base = m.body_point(s.second);
    const Vec3 e = pose.apply(end) - pose.apply(base);
    const double stretch = k.spring * (e.norm() - k.spring_length);
    const std::size_t slot = std::size_t(kBarArm - kMaxBodies);
    const double twist = arm ? k.bar * (pose.angle[slot] - (other ? other->angle[slot] : 0)) : 0;
    // A torsion bar twists with the rocker from static: its energy k_t angle^2 / 2.
    const double wound = k.torsion_bar * pose.angle[std::size_t(kRocker - kMaxBodies)];
    const Vec3 third = k.third > 0 ? Vec3(pose.apply(k.third_end) - (other ? other->apply(k.third_other) : k.third_other.p))
                                   : Vec3::UnitX();
    const double pull = k.third * (third.norm() - k.third_length);
    for (int i = 0; i < l.unknowns(); ++i) {
      const VecN unit = VecN::Unit(l.unknowns(), i);
      const PointVelocities v(l, m.stage_list(), pose, unit);
      if (k.spring > 0) q[i] -= stretch * e.normalized().dot(v(end) - v(base));
      if (arm) q[i] -= twist * v.angle_rate(kBarArm);
      if (k.torsion_bar > 0) q[i] -= wound * v.angle_rate(kRocker);
      if (k.third > 0) q[i] -= pull * third.normalized().dot(v(k.third_end));
      if (tbar) q[i] -= tbar->moment * tbar->rate * tbar->u.dot(v(k.lower));
      for (const Torsion& t : torsion) q[i] -= t.moment * t.across.dot(v(t.ball));
    }
  }
  if (!k.arm_rotational.isZero(0)) {
    // The arm's energy theta^T K theta / 2, theta its turn from static: perturbed() turns it by
    // omega on the left, so d(theta) = J_l(theta)^-1 omega, SO(3)'s inverse left Jacobian.
    const Eigen::AngleAxisd turn(pose.upright().rotation);
    const Vec3 theta = turn.angle() * turn.axis();
    q.head<3>() -= left_jacobian_inverse(theta).transpose() * (k.arm_rotational * theta);
  }
  b.load_scale = q.cwiseAbs().maxCoeff();
  b.balance = J.transpose() * t - q;
  if (jacobian) *jacobian = J;
  return b;
}

}  // namespace

bool arm_pivot(const AxleLayout& layout, Point p) {
  if (const auto& pivot = layout.type->pivot) return p == pivot->first || p == pivot->second;
  return !layout.type->link_axes &&
         (p == P::CHAS_LowFor || p == P::CHAS_LowAft || p == P::CHAS_UppFor || p == P::CHAS_UppAft);
}

std::vector<Point> bushing_points(const AxleLayout& layout) {
  if (const auto& pivot = layout.type->pivot) return {pivot->first, pivot->second};
  if (layout.type->link_axes) {
    std::vector<Point> out;
    for (const TypeLink& l : layout.type->upright_links) out.insert(out.end(), {l.chassis, l.upright});
    out.insert(out.end(), {P::CHAS_TiePnt, P::UPRI_TiePnt});
    return out;
  }
  std::vector<Point> out{P::CHAS_LowFor, P::CHAS_LowAft, P::UPRI_LowPnt, P::CHAS_TiePnt, P::UPRI_TiePnt};
  if (layout.type->type == SuspensionType::DoubleWishbone)
    out.insert(out.end(), {P::CHAS_UppFor, P::CHAS_UppAft, P::UPRI_UppPnt});
  else
    out.push_back(P::CHAS_StrPnt);
  return out;
}

void CompliantOptions::validate() const {
  if (!(tolerance > 0)) throw std::invalid_argument("CompliantOptions.tolerance must be positive");
  if (!(force_tolerance > 0)) throw std::invalid_argument("CompliantOptions.force_tolerance must be positive");
  if (max_iterations < 1) throw std::invalid_argument("CompliantOptions.max_iterations must be at least 1");
  if (!(max_rotation_step > 0)) throw std::invalid_argument("CompliantOptions.max_rotation_step must be positive");
}

CornerCompliance corner_compliance(const Model& model, Corner c) {
  require_forces(model);
  const CornerModel& m = model.corner(c);
  const AxleSpec& spec = model.spec.axle(axle_of(c));
  const Linkage& l = m.linkage;
  CornerCompliance k;
  k.rows = MatN::Zero(l.rows, l.rows);
  // Each row's ends (the points a bushing may sit at) and, per end, the direction a unit force
  // along the row moves it: +e at its upright end, -e at its chassis end, a strut's normals.
  struct End {
    Point point;
    int row;
    Vec3 direction;
  };
  FixedList<End, 2 * kMaxConstraints> ends;
  const CornerStatics statics = corner_statics(m);
  for (const CornerStatics::Member& mb : statics.members) {
    if (mb.row < 0) continue;
    const Vec3 e = (mb.pa.p - mb.pb.p).normalized();
    ends.push({mb.a, mb.row, e});
    ends.push({mb.b, mb.row, -e});
  }
  // A pivot axis's first pivot holds the arm's point in x, y, z; a point-on-line joint's two rows
  // (a strut's top mount, an arm's second pivot, which slides along the axis: its bushing's
  // stiffness along it carries nothing) end at its chassis point.
  const auto& pivot = m.type->pivot;
  if (pivot)
    for (int j = 0; j < 3; ++j) ends.push({pivot->first, statics.pivot_row + j, Vec3::Unit(j)});
  const int line_row = pivot ? statics.pivot_row + 3 : statics.top_mount_row;
  if (line_row >= 0)
    for (int k2 = 0; k2 < l.constraints; ++k2) {
      const Constraint& cn = l.constraint[std::size_t(k2)];
      if (cn.kind != Constraint::Kind::PointOnLine) continue;
      const Point at = pivot ? pivot->second : P::CHAS_StrPnt;
      ends.push({at, line_row, cn.normal1});
      ends.push({at, line_row + 1, cn.normal2});
    }
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, m.side, 1).asDiagonal();
  double spring_give = 0;  // mm/N along the spring, from a top mount's bushing
  const Vec3 spring_axis = (m[m.layout.spring.first] - m[m.layout.spring.second]).normalized();
  for (const BushingSpec& b : spec.bushings) {
    // K^-1 in hardpoint coordinates, the right side's the left's mirrored.
    const Eigen::Matrix3d compliance =
        mirror * b.axes * b.stiffness.cwiseInverse().asDiagonal() * b.axes.transpose() * mirror;
    const std::optional<Point> at_point = m.layout.find(b.point);
    bool used = false;
    for (const End& i : ends)
      for (const End& j : ends)
        if (i.point == at_point && j.point == at_point) {
          k.rows(i.row, j.row) += i.direction.dot(compliance * j.direction);
          used = true;
        }
    if (!used)
      throw ModelError(fmt::format("{} axle: a bushing at {}: no link holding the upright ends there",
                                   axle_name(axle_of(c)), b.point));
    if (at_point == P::CHAS_StrPnt) spring_give += spring_axis.dot(compliance * spring_axis);
    if (b.rotational != Vec3::Zero() && pivot) {
      // The arm turns in it as a rigid body: about every axis, N mm per rad from N m per deg.
      k.arm_rotational += 1000 / rad(1) * (mirror * b.axes * b.rotational.asDiagonal() * b.axes.transpose() * mirror);
    } else if (b.rotational != Vec3::Zero()) {
      // About the arm's pivot axis, N mm per rad from N m per deg.
      const bool lower = at_point == P::CHAS_LowFor || at_point == P::CHAS_LowAft;
      const Vec3 axis = (m[lower ? P::CHAS_LowAft : P::CHAS_UppAft] - m[lower ? P::CHAS_LowFor : P::CHAS_UppFor]).normalized();
      const Eigen::Matrix3d torsion = mirror * b.axes * b.rotational.asDiagonal() * b.axes.transpose() * mirror;
      k.arm_torsion[lower ? 0 : 1] += 1000 * axis.dot(torsion * axis) / rad(1);
    }
  }
  if (!std::isinf(spec.tire.vertical)) k.rows(l.ground_row, l.ground_row) += 1 / spec.tire.vertical;
  k.rigid = k.rows.isZero(0);
  if (spec.spring_rate) k.spring = 1 / (1 / *spec.spring_rate + spring_give);
  if (spec.torsion_bar_rate) k.torsion_bar = 1000 * *spec.torsion_bar_rate / rad(1);  // N mm/rad from N m/deg
  if (spec.third_spring.kind() == ThirdSpring::Rockers && spec.third_spring.rate) {
    k.third = *spec.third_spring.rate;
    k.third_end = m.body_point(P::ROCK_3rdPnt);
    k.third_other = model.corner(corner_of(axle_of(c), side_of(c) == Side::Left ? Side::Right : Side::Left)).body_point(P::ROCK_3rdPnt);
    k.third_length = (k.third_end.p - k.third_other.p).norm();
  }
  k.spring_length = (m[m.layout.spring.first] - m[m.layout.spring.second]).norm();
  // N mm per rad from N m per deg.
  if (spec.bar.type != BarSpec::Type::None) k.bar = 1000 * spec.bar.stiffness / rad(1);
  if ((k.tbar = model.tbar(axle_of(c)))) {
    k.side = int(side_of(c));
    k.lower = m.body_point(k.tbar->lower);
    k.other_lower = model.corner(corner_of(axle_of(c), Side(1 - k.side))).body_point(k.tbar->lower);
  }
  k.tire_lateral = spec.tire.lateral;
  return k;
}

CompliantSolve solve_compliant(const CornerModel& m, const CornerCompliance& k, const CornerInput& in,
                               const BodyPose& body, const WheelLoad& load, const Pose* other, Pose& pose,
                               const SolveReport& solved, const CompliantOptions& opt) {
  opt.validate();
  const Linkage& l = m.linkage;
  const int rows = l.rows, unknowns = l.unknowns(), size = rows + unknowns;
  CompliantSolve out;
  // The rows' forces that balance the load at the kinematic pose: with every row rigid, the answer.
  Balance b = balance_at(m, k, in, body, load, other, pose, VecN::Zero(rows), nullptr);
  if (!b.problem.empty()) {
    out.problem = b.problem;
    return out;
  }
  out.force = solved.solve_transposed(-b.balance);
  MatN J;
  MatS A(size, size);
  VecS rhs(size);
  for (out.iterations = 0;; ++out.iterations) {
    b = balance_at(m, k, in, body, load, other, pose, out.force, &J);
    if (!b.problem.empty()) {
      out.problem = b.problem;
      return out;
    }
    const VecN give = b.f - k.rows * out.force;
    out.residual = give.cwiseAbs().maxCoeff();
    const double unbalanced = b.balance.cwiseAbs().maxCoeff();
    if (!std::isfinite(out.residual) || !std::isfinite(unbalanced)) {
      out.problem = "the equilibrium left the assembled linkage (a residual is not finite)";
      return out;
    }
    if (out.residual < opt.tolerance && unbalanced <= opt.force_tolerance * std::max(1.0, b.load_scale)) {
      out.converged = true;
      return out;
    }
    if (out.iterations == opt.max_iterations) {
      out.problem = "the compliant linkage found no equilibrium under the load (it cannot hold it)";
      return out;
    }
    // [J  -C] [dx]   [-(f - C t)]
    // [K J^T] [dt] = [-balance  ], K the balance's change with the pose at fixed t.
    A.setZero();
    A.topLeftCorner(rows, unknowns) = J;
    A.topRightCorner(rows, rows) = -k.rows;
    A.bottomRightCorner(unknowns, rows) = J.transpose();
    for (int i = 0; i < unknowns; ++i) {
      Pose moved = perturbed(l, pose, kDifference * VecN::Unit(unknowns, i));
      if (solve_stages(m.stage_list(), moved)) {
        out.problem = "a rocker or bar arm cannot follow the compliant upright";
        return out;
      }
      const Balance near = balance_at(m, k, in, body, load, other, moved, out.force, nullptr);
      if (!near.problem.empty()) {
        out.problem = near.problem;
        return out;
      }
      A.block(rows, i, unknowns, 1) = (near.balance - b.balance) / kDifference;
    }
    rhs.head(rows) = -give;
    rhs.tail(unknowns) = -b.balance;
    const Eigen::PartialPivLU<MatS> lu(A);
    const VecS step = lu.solve(rhs);
    VecN dx = step.head(unknowns);
    double turn = 0;
    for (int i = 0; i < l.bodies; ++i) turn = std::max(turn, dx.segment<3>(6 * i).norm());
    const double scale = turn > opt.max_rotation_step ? opt.max_rotation_step / turn : 1.0;
    perturb(l, pose, VecN(scale * dx));
    out.force += scale * step.tail(rows);
    if (solve_stages(m.stage_list(), pose)) {
      out.problem = "a rocker or bar arm cannot follow the compliant upright";
      return out;
    }
  }
}

}  // namespace hardpoint
