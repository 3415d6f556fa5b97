#include "kinematics/solid_axle.hpp"

#include "kinematics/solid_axle_forces.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <Eigen/SVD>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <stdexcept>
#include <vector>

namespace hardpoint {

namespace {

using A = AxlePoint;

constexpr std::array<std::string_view, kAxlePointCount> kNames{
    "CHAS_LowLnk", "AXLE_LowLnk", "CHAS_UppLnk", "AXLE_UppLnk", "CHAS_SprPnt", "AXLE_SprPnt", "CHAS_PanPnt",
    "AXLE_PanPnt", "AXLE_WatPiv", "WATT_UppPnt", "WATT_LowPnt", "CHAS_WatUpp", "CHAS_WatLow"};
constexpr std::array<std::string_view, 2> kLinksNames{"four_link", "three_link"};
constexpr std::array<std::string_view, 3> kLateralNames{"none", "panhard", "watt"};

// mm: points closer than this coincide; a rank is counted down to this relative singular value.
constexpr double kDegenerate = 1e-6, kRankTolerance = 1e-9;
// mm: the second point of the Watt's bar's axis, along x from its pivot (any length would do).
constexpr double kWattAxisLength = 100;
// The KKT system of a Gauss-Newton step: the unknowns (two bodies) and the hard rows (a Watt's
// pivot's five, two wheels).
constexpr int kMaxKkt = 6 * 2 + 7;
using MatK = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxKkt, kMaxKkt>;
using VecK = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxKkt, 1>;

template <class T, std::size_t N>
std::optional<T> find_name(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return T(i);
  return std::nullopt;
}

std::string where(Axle a, const SolidAxleSpec& s) {
  return fmt::format("{} axle ({})", axle_name(a), axle_layout_name(s.links, s.lateral));
}

}  // namespace

std::string_view axle_links_name(AxleLinks l) { return kLinksNames[std::size_t(l)]; }
std::string_view lateral_locator_name(LateralLocator l) { return kLateralNames[std::size_t(l)]; }
std::optional<AxleLinks> find_axle_links(std::string_view name) { return find_name<AxleLinks>(kLinksNames, name); }
std::optional<LateralLocator> find_lateral_locator(std::string_view name) {
  return find_name<LateralLocator>(kLateralNames, name);
}
std::string_view axle_point_name(AxlePoint p) { return kNames[std::size_t(p)]; }
std::optional<AxlePoint> find_axle_point(std::string_view name) { return find_name<AxlePoint>(kNames, name); }

FixedList<AxlePoint, kAxlePointCount> axle_points(AxleLinks, LateralLocator lateral) {
  FixedList<AxlePoint, kAxlePointCount> out;
  for (A p : {A::CHAS_LowLnk, A::AXLE_LowLnk, A::CHAS_UppLnk, A::AXLE_UppLnk, A::CHAS_SprPnt, A::AXLE_SprPnt}) out.push(p);
  if (lateral == LateralLocator::Panhard)
    for (A p : {A::CHAS_PanPnt, A::AXLE_PanPnt}) out.push(p);
  if (lateral == LateralLocator::Watt)
    for (A p : {A::AXLE_WatPiv, A::WATT_UppPnt, A::WATT_LowPnt, A::CHAS_WatUpp, A::CHAS_WatLow}) out.push(p);
  return out;
}

bool per_side(AxlePoint p, AxleLinks links) {
  if (p == A::CHAS_UppLnk || p == A::AXLE_UppLnk) return links == AxleLinks::FourLink;
  return p <= A::AXLE_SprPnt;
}

std::string axle_layout_name(AxleLinks links, LateralLocator lateral) {
  constexpr std::array<std::string_view, 3> with{"", " with a Panhard rod", " with a Watt's linkage"};
  return fmt::format("{} solid axle{}", axle_links_name(links), with[std::size_t(lateral)]);
}

void SolidAxleOptions::validate() const {
  if (!(tolerance > 0) || !std::isfinite(tolerance)) throw std::invalid_argument("SolidAxleOptions.tolerance must be a positive number");
  if (max_iterations < 1) throw std::invalid_argument("SolidAxleOptions.max_iterations must be >= 1");
  if (!(max_rotation_step > 0)) throw std::invalid_argument("SolidAxleOptions.max_rotation_step must be positive");
  if (!(max_bind >= 0) || !std::isfinite(max_bind)) throw std::invalid_argument("SolidAxleOptions.max_bind must be a number >= 0");
}

std::string AxleLink::label() const {
  return fmt::format("{}{} {}-{}", side ? (*side == Side::Left ? "left " : "right ") : "", name, axle_point_name(axle_end),
                     axle_point_name(chassis_end));
}

void solid_axle_residual(const SolidAxleModel& m, const CornerInput& in, const Pose& pose, VecN& f, MatN* jacobian) {
  linkage_residual(m.linkage, in, pose, f, jacobian);
}

Pose solid_axle_static_pose(const SolidAxleModel&) { return Pose{}; }

SolidAxleModel build_solid_axle(const SolidAxleSpec& spec, Axle axle) {
  const std::string at = where(axle, spec);
  auto fail = [&](const std::string& what) { throw ModelError(fmt::format("{}: {}", at, what)); };
  const auto points = axle_points(spec.links, spec.lateral);
  std::vector<std::string_view> names;
  for (A p : points) names.push_back(axle_point_name(p));
  for (std::size_t i = 0; i < kAxlePointCount; ++i) {
    const bool used = std::find(points.begin(), points.end(), A(i)) != points.end();
    if (!used && spec.point[i])
      fail(fmt::format("{} is not a point of this axle (it has: {})", kNames[i], fmt::join(names, ", ")));
    if (used && !spec.point[i]) fail(fmt::format("{} is missing (it needs: {})", kNames[i], fmt::join(names, ", ")));
  }

  SolidAxleModel m;
  m.axle = axle;
  m.spec = spec;
  const double ground_z = spec.wheel.vertical_offset;
  for (A p : points)
    for (Side s : {Side::Left, Side::Right}) {
      Vec3 v = *spec.point[std::size_t(p)];
      v.z() -= ground_z;
      m.point[std::size_t(s)][std::size_t(p)] = s == Side::Right && per_side(p, spec.links) ? mirror(v) : v;
    }
  for (Side s : {Side::Left, Side::Right}) {
    const WheelPlacement w = place_wheel(spec.wheel, s, at);
    m.wheel_centre[std::size_t(s)] = w.centre;
    m.spin_axis[std::size_t(s)] = w.spin_axis;
    m.wheel_radius = w.radius;
  }
  m.centre = 0.5 * (m.wheel_centre[0] + m.wheel_centre[1]);
  for (A p : points)
    if (const double d = (m(p, Side::Left) - m.centre).norm(); !(d <= kPointReach.hi))
      fail(fmt::format("{}: expected {:g} to {:g} mm from the axle's centre, got {:.6g}", axle_point_name(p),
                       kPointReach.lo, kPointReach.hi, d));

  // The links, axle end first.
  for (Side s : {Side::Left, Side::Right}) m.links.push({A::AXLE_LowLnk, A::CHAS_LowLnk, s, "lower_link"});
  if (spec.links == AxleLinks::FourLink)
    for (Side s : {Side::Left, Side::Right}) m.links.push({A::AXLE_UppLnk, A::CHAS_UppLnk, s, "upper_link"});
  else
    m.links.push({A::AXLE_UppLnk, A::CHAS_UppLnk, std::nullopt, "upper_link"});
  if (spec.lateral == LateralLocator::Panhard) m.links.push({A::AXLE_PanPnt, A::CHAS_PanPnt, std::nullopt, "panhard_rod"});
  if (spec.lateral == LateralLocator::Watt) {
    m.links.push({A::WATT_UppPnt, A::CHAS_WatUpp, std::nullopt, "watt_upper_link"});
    m.links.push({A::WATT_LowPnt, A::CHAS_WatLow, std::nullopt, "watt_lower_link"});
  }
  for (const AxleLink& l : m.links) {
    const Side s = l.side.value_or(Side::Left);
    if ((m(l.axle_end, s) - m(l.chassis_end, s)).norm() <= kDegenerate)
      fail(fmt::format("the {}'s ends coincide; they must be distinct points", l.label()));
  }
  if ((m(A::AXLE_SprPnt, Side::Left) - m(A::CHAS_SprPnt, Side::Left)).norm() <= kDegenerate)
    fail("AXLE_SprPnt and CHAS_SprPnt coincide; the spring runs between them");

  Linkage& l = m.linkage;
  l.bodies = spec.lateral == LateralLocator::Watt ? 2 : 1;
  l.reference[0] = m.centre;
  const int watt = 1;
  for (const AxleLink& k : m.links) {
    const Side s = k.side.value_or(Side::Left);
    const bool on_bar = k.axle_end == A::WATT_UppPnt || k.axle_end == A::WATT_LowPnt;
    l.add(distance({on_bar ? watt : 0, m(k.axle_end, s)}, {kChassis, m(k.chassis_end, s)}));
  }
  if (spec.lateral == LateralLocator::Watt) {
    // The centre bar turns on the axle about the axle's x axis through AXLE_WatPiv.
    const Vec3 pivot = m(A::AXLE_WatPiv, Side::Left);
    for (A end : {A::WATT_UppPnt, A::WATT_LowPnt})
      if (Vec3::UnitX().cross(m(end, Side::Left) - pivot).norm() <= kDegenerate)
        fail(fmt::format("{} lies on the Watt's centre bar's axis (along x through AXLE_WatPiv): the bar has no lever",
                         axle_point_name(end)));
    l.reference[1] = pivot;
    const int before = l.rows;
    l.add({Constraint::Kind::Coincident, {watt, pivot}, {0, pivot}});
    l.add(point_on_line({watt, pivot + kWattAxisLength * Vec3::UnitX()}, {0, pivot}, Vec3::UnitX()));
    m.joint_rows = l.rows - before;
  }
  for (Side s : {Side::Left, Side::Right}) {
    Constraint ground{Constraint::Kind::Ground, {0, m.wheel_centre[std::size_t(s)]}, {}};
    ground.length = m.wheel_radius;
    ground.direction = m.spin_axis[std::size_t(s)];
    l.add(ground);
  }

  // The links and joints must leave the axle heave and roll (two freedoms), which the wheels on
  // the ground then fix.
  VecN f;
  MatN j;
  solid_axle_residual(m, CornerInput{}, Pose{}, f, &j);
  const int held = m.link_rows() + m.joint_rows;
  auto rank = [](const MatN& rows) {
    const Eigen::JacobiSVD<MatN> svd(rows);
    const auto& sv = svd.singularValues();
    int r = 0;
    for (int i = 0; i < sv.size(); ++i) r += sv[i] > kRankTolerance * sv[0];
    return r;
  };
  const int free = l.unknowns() - rank(j.topRows(held));
  if (free < 2)
    fail(fmt::format(
        "the links leave the axle {} degree{} of freedom where heave and roll need 2: they bind (links not parallel "
        "in side view with a lateral locator lock the axle's roll; make the upper and lower links parallel, or drop the "
        "lateral locator where angled links locate the axle)",
        free, free == 1 ? "" : "s"));
  if (free > 2)
    fail(fmt::format("the links leave the axle {} degrees of freedom where heave and roll need 2: it is not located "
                     "(links parallel in plan view need a Panhard rod or a Watt's linkage)",
                     free));
  if (rank(j) < l.unknowns()) fail("both wheels on the ground do not fix the axle's heave and roll");
  m.redundant = l.rows - l.unknowns();
  return m;
}

namespace {

// A Gauss-Newton step (or rate) of the least-squares pose: the links' rows J_L in least squares,
// the hard rows J_H (the Watt's pivot, the wheels on the ground) exact, through the KKT system
//   [J_L^T J_L  J_H^T] [dx]   [-J_L^T f_L]
//   [J_H        0    ] [mu] = [-f_H      ]
// (with no redundant row J itself is square and the step Newton's). Factored once: both wheels'
// rates are two solves of it.
// Its transpose gives the statics (solid_axle_multipliers): the least-norm link tensions t = J_L y
// with J_L^T t + J_H^T mu = q, from the same matrix (symmetric) with the right-hand side (q, 0).
class Step {
 public:
  Step(const SolidAxleModel& m, const MatN& j) : m_(m), j_(j) {
    if (m.redundant == 0) {
      square_.compute(j);
      return;
    }
    const int n = m.linkage.unknowns();
    MatK k = MatK::Zero(n + hard(), n + hard());
    const auto jl = j.topRows(links()), jh = j.bottomRows(hard());
    k.topLeftCorner(n, n).noalias() = jl.transpose() * jl;
    k.topRightCorner(n, hard()) = jh.transpose();
    k.bottomLeftCorner(hard(), n) = jh;
    kkt_.compute(k);
  }
  VecN solve(const VecN& f) const {
    if (m_.redundant == 0) return square_.solve(-f);
    const int n = m_.linkage.unknowns();
    VecK rhs(n + hard());
    rhs.head(n).noalias() = -j_.topRows(links()).transpose() * f.head(links());
    rhs.tail(hard()) = -f.tail(hard());
    return kkt_.solve(rhs).head(n);
  }
  VecN multipliers(const VecN& q) const {
    if (m_.redundant == 0) return Eigen::PartialPivLU<MatN>(j_.transpose()).solve(q);
    const int n = m_.linkage.unknowns();
    VecK rhs = VecK::Zero(n + hard());
    rhs.head(n) = q;
    const VecK y = kkt_.solve(rhs);
    VecN out(j_.rows());
    out.head(links()).noalias() = j_.topRows(links()) * y.head(n);
    out.tail(hard()) = y.tail(hard());
    return out;
  }

 private:
  int links() const { return m_.link_rows(); }
  int hard() const { return int(j_.rows()) - links(); }
  const SolidAxleModel& m_;
  const MatN& j_;
  Eigen::PartialPivLU<MatN> square_;
  Eigen::PartialPivLU<MatK> kkt_;
};

}  // namespace

SolidAxleReport solve_solid_axle(const SolidAxleModel& m, const CornerInput& in, Pose& pose, const SolidAxleOptions& opt) {
  const Linkage& l = m.linkage;
  const int links = m.link_rows();
  SolidAxleReport r;
  VecN f;
  MatN j;
  double last_step = HUGE_VAL;
  for (int k = 0; k <= opt.max_iterations; ++k) {
    solid_axle_residual(m, in, pose, f, &j);
    r.iterations = k;
    if (!f.allFinite()) {
      r.status = SolveStatus::NotConverged;
      r.residual = HUGE_VAL;
      return r;
    }
    r.residual = f.tail(l.rows - links).cwiseAbs().maxCoeff();
    Eigen::Index worst = 0;
    r.bind = f.head(links).cwiseAbs().maxCoeff(&worst);
    r.bind_link = int(worst);
    // Compatible links converge quadratically to no error; binding ones to the least-squares
    // pose, where the step vanishes.
    if (r.residual < opt.tolerance && (r.bind < opt.tolerance || last_step < opt.tolerance)) {
      if (r.bind < opt.tolerance) r.bind = 0, r.bind_link = -1;
      r.status = r.bind <= opt.max_bind ? SolveStatus::Converged : SolveStatus::NotConverged;
      return r;
    }
    if (k == opt.max_iterations) break;
    VecN dx = Step(m, j).solve(f);
    if (!dx.allFinite()) {
      r.status = SolveStatus::Singular;
      return r;
    }
    for (int b = 0; b < l.bodies; ++b)
      if (const double turn = dx.segment<3>(6 * b).norm(); turn > opt.max_rotation_step) dx *= opt.max_rotation_step / turn;
    // The step's largest move of a point of the axle, mm (its rotation at the wheels).
    last_step = 0;
    for (int b = 0; b < l.bodies; ++b)
      last_step = std::max({last_step, dx.segment<3>(6 * b + 3).cwiseAbs().maxCoeff(),
                            dx.segment<3>(6 * b).norm() * m.wheel_centre[0].y()});
    perturb(l, pose, dx);
  }
  r.status = SolveStatus::NotConverged;
  return r;
}

std::array<VecN, 2> solid_axle_rates(const SolidAxleModel& m, const CornerInput& in, const Pose& pose) {
  VecN f;
  MatN j;
  solid_axle_residual(m, in, pose, f, &j);
  std::array<VecN, 2> rates;
  const Step step(m, j);
  for (Side s : {Side::Left, Side::Right}) {
    // The ground under that wheel rising 1 mm lowers its row by 1: the step that puts it back.
    VecN d = VecN::Zero(m.linkage.rows);
    d[m.ground_row(s)] = -1;
    rates[std::size_t(s)] = step.solve(d);
  }
  return rates;
}

VecN solid_axle_multipliers(const SolidAxleModel& m, const MatN& j, const VecN& q) { return Step(m, j).multipliers(q); }

std::span<const SolidAxleColumn> solid_axle_columns() {
  using W = SolidAxleWheel;
  using C = SolidAxleChannels;
  using I = ChannelId;
  static constexpr SolidAxleColumn columns[] = {
      {I::camber, &W::camber}, {I::toe, &W::toe}, {I::wheel_centre_x, &W::wheel_centre_x},
      {I::wheel_centre_y, &W::wheel_centre_y}, {I::wheel_centre_z, &W::wheel_centre_z},
      {I::contact_patch_x, &W::contact_patch_x}, {I::contact_patch_y, &W::contact_patch_y},
      {I::coilover_length, &W::coilover_length}, {I::motion_ratio, &W::motion_ratio},
      {I::wheel_rate_heave, &W::wheel_rate_heave, nullptr, true}, {I::wheel_travel, &W::wheel_travel},
      {I::track, nullptr, &C::track}, {I::axle_roll, nullptr, &C::axle_roll},
      {I::axle_roll_steer, nullptr, &C::axle_roll_steer}, {I::axle_lateral_shift, nullptr, &C::axle_lateral_shift},
      {I::pinion_angle, nullptr, &C::pinion_angle}, {I::roll_axis_z, nullptr, &C::roll_axis_z},
      {I::axle_anti_squat, nullptr, &C::anti_squat}, {I::link_bind, nullptr, &C::link_bind}};
  return columns;
}

std::string solid_axle_problem(const SolidAxleModel& m, const SolidAxleReport& r, const SolidAxleOptions& opt) {
  const std::string at = where(m.axle, m.spec);
  if (r.status == SolveStatus::NotConverged && r.residual < opt.tolerance && r.bind_link >= 0)
    return fmt::format("{}: the links bind by {:.3g} mm (most the {}), more than the {:g} mm allowed", at, r.bind,
                       m.links.item[std::size_t(r.bind_link)].label(), opt.max_bind);
  return fmt::format("{}: could not be assembled: {} (wheels and joints off by {:.3g} mm{})", at, describe(r.status),
                     r.residual,
                     r.bind_link >= 0 ? fmt::format(", the {} off by {:.3g} mm", m.links.item[std::size_t(r.bind_link)].label(), r.bind)
                                      : std::string());
}

SolidAxleChannels solid_axle_channels(const SolidAxleModel& m, const CornerInput& in, const Pose& pose,
                                      const BodyPose& body, const SolidAxleReport& report, double wheelbase,
                                      const VehicleSpec& vehicle) {
  const RigidPose& axle = pose.body[0];
  const Eigen::Matrix3d R = axle.rotation.toRotationMatrix();
  const Vec3 centre = axle.apply(m.centre);
  const std::array<VecN, 2> rate = solid_axle_rates(m, in, pose);
  const VecN heave = rate[0] + rate[1], roll = rate[0] - rate[1];
  auto velocity = [&](const VecN& twist, const Vec3& at) -> Vec3 {  // a point of the axle, body frame
    return twist.head<3>().cross(at - centre) + twist.segment<3>(3);
  };
  const Vec3& n = in.ground_normal;
  SolidAxleChannels c;
  std::array<Vec3, 2> contact;
  double anti = 0;
  for (Side s : {Side::Left, Side::Right}) {
    const std::size_t i = std::size_t(s);
    SolidAxleWheel& w = c.wheel[i];
    const Vec3 wc = axle.apply(m.wheel_centre[i]), a = R * m.spin_axis[i];
    const Vec3 cp = wc - m.wheel_radius * (n - n.dot(a) * a).normalized();
    const Vec3 ga = body.rotation * a, gc = body.to_ground(wc);
    contact[i] = body.to_ground(cp);
    w.camber = -deg(std::asin(ga.z()));
    w.toe = deg(std::atan2(a.x(), side_sign(s) * a.y()));
    w.wheel_centre_x = gc.x(), w.wheel_centre_y = gc.y(), w.wheel_centre_z = gc.z();
    w.contact_patch_x = contact[i].x(), w.contact_patch_y = contact[i].y();
    w.wheel_travel = wc.z() - m.wheel_centre[i].z();
    const Vec3 spring = axle.apply(m(A::AXLE_SprPnt, s)) - m(A::CHAS_SprPnt, s);
    w.coilover_length = spring.norm();
    // Per mm of heave each wheel centre rises about 1 mm against the body and the spring
    // shortens by the motion ratio.
    const double spring_rate = spring.normalized().dot(velocity(heave, axle.apply(m(A::AXLE_SprPnt, s))));
    w.motion_ratio = -spring_rate / velocity(heave, wc).z();
    w.wheel_rate_heave = m.spec.spring_rate ? *m.spec.spring_rate * w.motion_ratio * w.motion_ratio : 0;
    const Vec3 v = body.rotation * velocity(heave, cp);
    anti += 0.5 * v.x() / v.z();
  }
  c.track = contact[0].y() - contact[1].y();
  const Vec3 ex = R.col(0), ey = R.col(1);
  c.axle_roll = deg(std::atan2(ey.z(), ey.y()));
  c.pinion_angle = deg(std::atan2(ex.z(), ex.x()));
  c.axle_lateral_shift = centre.y() - m.centre.y();
  const Vec3 omega = roll.head<3>();
  c.axle_roll_steer = omega.z() / omega.x();
  // The axis of the axle's turn against the body as its wheels move oppositely, where it crosses
  // the plane x = the axle centre's.
  const Axis axis = Twist{omega, roll.segment<3>(3), centre}.axis();
  const Vec3 crossing = axis.point + axis.direction * ((centre.x() - axis.point.x()) / axis.direction.x());
  c.roll_axis_z = body.to_ground(crossing).z();
  // The contact patch moves normal to the line to the side-view instant centre (rear: ahead of
  // it), and the axle takes the drive torque, so the line runs from the contact patch.
  const bool front = m.axle == Axle::Front;
  const double drive = front ? vehicle.drive_front_fraction : 1 - vehicle.drive_front_fraction;
  c.anti_squat = drive * 100.0 * wheelbase / vehicle.cg_height * (front ? 1.0 : -1.0) * anti;
  c.link_bind = report.bind;
  return c;
}

}  // namespace hardpoint
