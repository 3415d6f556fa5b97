#include "kinematics/forces.hpp"

#include <Eigen/LU>
#include <cmath>
#include <fmt/format.h>

namespace hardpoint {

namespace {

using P = Point;

// A force on a body at a point, in the corner's body frame.
struct PointForce {
  int body = kChassis;
  Vec3 at = Vec3::Zero(), force = Vec3::Zero();
};
using Loads = FixedList<PointForce, 10>;

// The moment of `loads` on `body` about the axis through `pivot`.
double axial_moment(const Loads& loads, int body, const Vec3& pivot, const Vec3& axis) {
  double moment = 0;
  for (const PointForce& f : loads)
    if (f.body == body) moment += axis.dot((f.at - pivot).cross(f.force));
  return moment;
}

// The bearings' forces on a body turning about the axis p1-p2 that balance its `loads` (whose
// moment about the axis is zero): the force, and the moment about p1 across the axis, give the
// radial parts; the thrust along the axis, which one cannot tell from the other, is shared equally.
std::pair<Vec3, Vec3> bearings(const Loads& loads, int body, const Vec3& p1, const Vec3& p2) {
  Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
  for (const PointForce& f : loads)
    if (f.body == body) {
      sum += f.force;
      moment += (f.at - p1).cross(f.force);
    }
  const Vec3 axis = p2 - p1;
  const double length = axis.norm();
  const Vec3 a = axis / length;
  // (p2 - p1) x R2 = -moment across the axis: R2 radial = a x moment / length.
  const Vec3 radial2 = a.cross(moment) / length;
  const Vec3 thrust = -0.5 * sum.dot(a) * a;
  const Vec3 radial1 = -(sum - sum.dot(a) * a) - radial2;
  return {radial1 + thrust, radial2 + thrust};
}

// Adds a force (body frame) on the chassis at p to the pickups, in the ground frame.
void add_pickup(CornerForces& out, const AxleLayout& layout, const BodyPose& body, Point p, const Vec3& force_body) {
  const Vec3 f = body.rotation * force_body;
  for (std::size_t i = 0; i < out.pickups.count; ++i)
    if (out.pickups.item[i].point == p) {
      out.pickups.item[i].force += f;
      return;
    }
  out.pickups.push({p, f, layout.name(p)});
}

// Of a lever's rotation about `axis`: a link's force along e at q has moment arm
// axis.((q - pivot) x e); below this (mm) relative to |q - pivot| it cannot turn it.
constexpr double kDeadPoint = 1e-9;

}  // namespace

Wrench wheel_wrench(const CornerModel& m, const CornerInput& in, const Pose& pose, const BodyPose& body,
                    const WheelLoad& load) {
  return wheel_wrench(pose.upright(), m.wheel_centre, m.spin_axis, m.wheel_radius, in, body, load);
}

Wrench wheel_wrench(const RigidPose& carrier, const Vec3& wheel_centre, const Vec3& spin_axis, double radius,
                    const CornerInput& in, const BodyPose& body, const WheelLoad& load) {
  const Vec3 centre = carrier.apply(wheel_centre);
  const Vec3 axis = carrier.rotation * spin_axis;
  const Vec3& n = in.ground_normal;
  Wrench w;
  // As corner_geometry places the contact patch: the wheel's lowest point.
  w.point = centre - radius * (n - n.dot(axis) * axis).normalized();
  const Vec3 at_centre = body.rotation.transpose() * load.centre_force;
  w.force = body.rotation.transpose() * load.force + at_centre;
  w.moment = 1000 * (body.rotation.transpose() * load.moment) + (centre - w.point).cross(at_centre);
  return w;
}

const Stage* stage_of(const CornerModel& m, int body) {
  for (const Stage& s : m.stage_list())
    if (s.body == body) return &s;
  return nullptr;
}

VecN upright_load(const Linkage& l, const Pose& pose, const Wrench& w) {
  VecN q = VecN::Zero(l.unknowns());
  q.head<3>() = (w.point - pose.upright().apply(l.reference[0])).cross(w.force) + w.moment;
  q.segment<3>(3) = w.force;
  return q;
}

std::string forces_refusal(const AxleLayout& layout, Axle a) {
  if (layout.third_spring != ThirdSpring::TBar) return {};
  return fmt::format("{} axle: its third spring on the T-bar, which the member forces and the K&C rig do not "
                     "carry yet", axle_name(a));
}

void require_forces(const Model& model) {
  for (Axle a : kAxles) {
    if (!model.has(a)) continue;
    if (const std::string why = forces_refusal(model.corner(corner_of(a, Side::Left)).layout, a); !why.empty())
      throw ModelError(why);
    const AxleSpec& spec = model.spec.axle(a);
    if (spec.third_spring.rate && !spec.spring_rate && !spec.torsion_bar_rate)
      throw ModelError(fmt::format("{} axle: its third spring's rate needs the springs' own (spring_rate or "
                                   "torsion_bar_rate): the member forces share the load between them by their rates",
                                   axle_name(a)));
  }
}

CornerStatics corner_statics(const CornerModel& m) {
  CornerStatics s;
  const Linkage& l = m.linkage;
  int row = 0;
  std::size_t link = 0;  // the linkage's Distance rows: the type's upright links, then the tie rod
  const std::span<const TypeLink> links = m.type->upright_links;
  for (int k = 0; k < l.constraints; ++k) {
    const Constraint& c = l.constraint[std::size_t(k)];
    if (c.kind == Constraint::Kind::Coincident) s.pivot_row = row;
    if (c.kind == Constraint::Kind::PointOnLine && s.pivot_row < 0) s.top_mount_row = row;
    if (c.kind == Constraint::Kind::Distance) {
      const TypeLink t = link < links.size() ? links[link++]
                                             : TypeLink{P::UPRI_TiePnt, P::CHAS_TiePnt,
                                                        c.steered ? "tie_rod" : "toe_link"};
      s.members.push({t.name, t.upright, t.chassis, c.a, c.b, row});
    }
    row += c.rows();
  }
  const AxleLayout& layout = m.layout;
  auto element = [&](int& index, std::string_view name, Point a, Point b) {
    index = int(s.members.count);
    s.members.push({name, a, b, m.body_point(a), m.body_point(b), -1});
  };
  if (layout.actuation.rocker()) element(s.rod, actuation_name(layout.actuation.type), mount_point(layout.actuation.rod_on, true).point, P::ROCK_RodPnt);
  if (layout.bar.type != BarSpec::Type::None) {
    const Point lower = mount_point(layout.bar.on, false).point;
    const Point upper = layout.bar.type == BarSpec::Type::UBar ? P::BARA_LnkPnt : P::TBAR_LnkPnt;
    element(s.drop_link, "drop_link", lower, upper);
  }
  // A torsion bar's axle has the damper's ends as its spring element's (suspension.hpp).
  s.torsion_bar = layout.actuation.torsion_bar;
  if (!s.torsion_bar) element(s.spring, "spring", layout.spring.first, layout.spring.second);
  if (s.torsion_bar || layout.damper != layout.spring) element(s.damper, "damper", layout.damper.first, layout.damper.second);
  s.arm_carries = {stage_of(m, kLowerArm) != nullptr, stage_of(m, kUpperArm) != nullptr};
  s.third_spring = layout.third_spring == ThirdSpring::Rockers;
  if (s.third_spring) s.third_end = m.body_point(P::ROCK_3rdPnt);
  return s;
}

const MemberForce* CornerForces::member(std::string_view name) const {
  for (const MemberForce& f : members)
    if (f.name == name) return &f;
  return nullptr;
}

const PickupForce* CornerForces::pickup(Point p) const {
  for (const PickupForce& f : pickups)
    if (f.point == p) return &f;
  return nullptr;
}

CornerForces corner_forces(const CornerModel& m, const CornerStatics& s, const CornerInput& in, const Pose& pose,
                           const BodyPose& body, const SolveReport& solved, const Wrench& load, const BarLoad& bar,
                           const ThirdSpringLoad& third) {
  CornerForces out;
  const Linkage& l = m.linkage;
  const VecN& rate = solved.bump_rate();
  const PointVelocities velocity(l, m.stage_list(), pose, rate);
  const Vec3 centre = pose.upright().apply(l.reference[0]);
  const Vec3 omega = rate.head<3>(), v0 = rate.segment<3>(3);
  // Each member's ends now (the tie rod's chassis end moved by the rack), and its direction from b to a.
  const Eigen::Matrix3d upright = pose.upright().rotation.toRotationMatrix();
  auto place = [&](const BodyPoint& p) -> Vec3 {
    if (p.body == kUpright) return upright * p.p + pose.upright().translation;
    return pose.apply(p);
  };
  std::array<Vec3, 10> end_a, end_b, along;
  for (std::size_t i = 0; i < s.members.count; ++i) {
    const CornerStatics::Member& mb = s.members.item[i];
    end_a[i] = place(mb.pa);
    end_b[i] = mb.pb.body == kTBar        ? bar.link_end
               : mb.b == P::CHAS_TiePnt ? Vec3(mb.pb.p + in.tie)
                                        : place(mb.pb);
    along[i] = (end_a[i] - end_b[i]).normalized();
  }
  std::array<double, 10> tension{};  // by member
  Loads loads;  // on the moving bodies: the upright's and the stage bodies' besides the bearings
  // Every return is of `out` itself, which is then built in place (no copy of the lists).
  auto fail = [&](std::string_view why) { out.problem = why; };

  // The anti-roll bar: the drop link's tension from the bar arm's balance about its axis (U-bar)
  // or from the axle (T-bar); its force on the link's lower end, tension along the link.
  double bar_power = 0;  // the drop link's on its lower end, along bump
  if (s.drop_link >= 0) {
    const std::size_t i = std::size_t(s.drop_link);
    const CornerStatics::Member& d = s.members.item[i];
    const Vec3 e = -along[i];  // from the lower end up
    double t = bar.tension;
    if (d.pb.body == kBarArm) {
      const Stage& arm = *stage_of(m, kBarArm);
      const Vec3 q = end_b[i] - arm.pivot;
      const double lever = arm.axis.dot(q.cross(e));
      if (!(std::abs(lever) > kDeadPoint * q.norm())) { fail("the drop link cannot turn the bar arm (a dead point)"); return out; }
      t = bar.torque / lever;  // the tube's torque and the link's -t e at q balance
      out.bar_torque = bar.torque / 1000;
    }
    tension[std::size_t(s.drop_link)] = t;
    loads.push({d.pa.body, end_a[i], t * e});
    bar_power = t * e.dot(velocity(d.pa));
  }

  // The spring from the power of every load along bump: the loads' power and the spring's,
  // -tension times its length rate (a torsion bar's: its torque on the rocker times the rocker's
  // turn rate), add to zero. The damper carries nothing quasi-statically.
  double power = load.force.dot(omega.cross(load.point - centre) + v0) + load.moment.dot(omega) + bar_power;
  out.bump_power = power;
  if (s.third_spring) {
    // The third spring's tension pulls this rocker's end towards the other one's.
    const Vec3 end = pose.apply(s.third_end), e = (end - third.other_end).normalized();
    out.third_rate = e.dot(velocity(s.third_end));
    out.third_spring = third.tension;
    loads.push({kRocker, end, -third.tension * e});
    power -= third.tension * out.third_rate;
  }
  double torsion = 0;  // N mm, the torsion bar's on the rocker about its axis
  if (s.torsion_bar) {
    const double turn_rate = velocity.angle_rate(kRocker);
    out.spring_rate = turn_rate;
    if (!(std::abs(turn_rate) > kDeadPoint)) { fail("the torsion bar cannot hold the corner in bump (twist rate 0)"); return out; }
    torsion = -power / turn_rate;
    out.torsion_bar_torque = m.side * torsion / 1000;  // signed as rocker_angle: mirrored loads, equal values
  } else {
    const CornerStatics::Member& spring = s.members.item[std::size_t(s.spring)];
    const Vec3& e_spring = along[std::size_t(s.spring)];
    const double length_rate = e_spring.dot(velocity(spring.pa) - velocity(spring.pb));
    out.spring_rate = length_rate;
    if (!(std::abs(length_rate) > kDeadPoint)) { fail("the spring cannot hold the corner in bump (motion ratio 0)"); return out; }
    const double spring_force = power / length_rate;
    tension[std::size_t(s.spring)] = spring_force;
    loads.push({spring.pa.body, end_a[std::size_t(s.spring)], -spring_force * e_spring});
  }

  // The rocker: the rod's tension balances the spring and the drop link about its axis.
  std::pair<Vec3, Vec3> rocker{Vec3::Zero(), Vec3::Zero()};
  if (s.rod >= 0) {
    const std::size_t i = std::size_t(s.rod);
    const CornerStatics::Member& rod = s.members.item[i];
    const Stage& r = *stage_of(m, kRocker);
    const Vec3 e = -along[i];  // from the outer end to the rocker
    const Vec3 q = end_b[i] - r.pivot;
    const double lever = r.axis.dot(q.cross(e));
    if (!(std::abs(lever) > kDeadPoint * q.norm())) { fail("the rod cannot turn the rocker (a dead point)"); return out; }
    const double t = (axial_moment(loads, kRocker, r.pivot, r.axis) + torsion) / lever;
    tension[std::size_t(s.rod)] = t;
    loads.push({kRocker, end_b[i], -t * e});
    rocker = bearings(loads, kRocker, m[P::CHAS_RocAx1], m[P::CHAS_RocAx2]);
    loads.push({rod.pa.body, end_a[i], t * e});
  }

  // An A-arm carrying a rod or drop link turns about its pivots with its ball joint: what the
  // joint passes on to the upright beyond the two legs' forces is a force along the joint's
  // path about the axis, of the loads' moment about it over the joint's radius.
  std::array<std::pair<Vec3, Vec3>, 2> arm{rocker, rocker};
  for (int i = 0; i < 2; ++i) {
    if (!s.arm_carries[std::size_t(i)]) continue;
    const Stage& a = *stage_of(m, i == 0 ? kLowerArm : kUpperArm);
    const Vec3 ball = pose.apply(a.driver), across = a.axis.cross(ball - a.pivot);
    const double push = axial_moment(loads, a.body, a.pivot, a.axis) / across.norm();
    const Vec3 on_upright = push * across.normalized();
    loads.push({a.body, ball, -on_upright});
    arm[std::size_t(i)] = bearings(loads, a.body, m[i == 0 ? P::CHAS_LowFor : P::CHAS_UppFor],
                                   m[i == 0 ? P::CHAS_LowAft : P::CHAS_UppAft]);
    loads.push({kUpright, ball, on_upright});
  }

  // The upright: J^T t = Q, Q the generalised force of the wheel load and of everything the
  // elements and stage bodies put on it (per body: moment about its reference, then force).
  VecN q = upright_load(l, pose, load);
  for (const PointForce& f : loads)
    if (f.body == kUpright) {
      q.head<3>() += (f.at - centre).cross(f.force);
      q.segment<3>(3) += f.force;
    }
  out.row = solved.solve_transposed(q);
  out.unbalanced = out.row[l.ground_row];

  // Members, and the chassis' side of every joint.
  auto on_chassis = [&](Point p, const Vec3& force_body) { add_pickup(out, m.layout, body, p, force_body); };
  for (std::size_t i = 0; i < s.members.count; ++i) {
    const CornerStatics::Member& mb = s.members.item[i];
    const double t = mb.row >= 0 ? out.row[mb.row] : tension[i];
    out.members.push({mb.name, mb.a, mb.b, t, {m.layout.name(mb.a), m.layout.name(mb.b)}});
    // A tension pulls the chassis end towards the other.
    if (mb.pb.body == kChassis) on_chassis(mb.b, t * along[i]);
  }
  // The one point-on-line joint (a strut's top mount, an arm's second pivot) and its rows' force
  // across its line, its normals turning with the body carrying the line.
  const Constraint* on_line = nullptr;
  for (int k = 0; k < l.constraints; ++k)
    if (l.constraint[std::size_t(k)].kind == Constraint::Kind::PointOnLine) on_line = &l.constraint[std::size_t(k)];
  auto across_line = [&](int r) {
    const Eigen::Matrix3d turn = on_line->b.body == kChassis ? Eigen::Matrix3d::Identity() : upright;
    return Vec3(out.row[r] * (turn * on_line->normal1) + out.row[r + 1] * (turn * on_line->normal2));
  };
  // The strut's rows hold the top mount (their point a) on the strut axis with t_j n_j on the upright.
  if (s.top_mount_row >= 0) on_chassis(P::CHAS_StrPnt, -across_line(s.top_mount_row));
  if (s.pivot_row >= 0) {
    // The arm's pivots: its first holds it with the 3 rows' force, its second across the axis
    // (the two a couple carrying the moment across the axis). The thrust along the axis, all on
    // the first in the rows, is shared equally as in every pair of bearings (moving a force
    // along the axis changes no moment).
    const auto [first, second] = *m.type->pivot;
    const Vec3 at_first = out.row.segment<3>(s.pivot_row), at_second = across_line(s.pivot_row + 3);
    const Vec3 half_thrust = 0.5 * at_first.dot(on_line->direction) * on_line->direction;
    on_chassis(first, at_first - half_thrust);
    on_chassis(second, at_second + half_thrust);
  }
  if (s.rod >= 0) {
    on_chassis(P::CHAS_RocAx1, -rocker.first);
    on_chassis(P::CHAS_RocAx2, -rocker.second);
  }
  for (int i = 0; i < 2; ++i)
    if (s.arm_carries[std::size_t(i)]) {
      on_chassis(i == 0 ? P::CHAS_LowFor : P::CHAS_UppFor, -arm[std::size_t(i)].first);
      on_chassis(i == 0 ? P::CHAS_LowAft : P::CHAS_UppAft, -arm[std::size_t(i)].second);
    }
  return out;
}

std::optional<std::array<BarLoad, 2>> bar_loads(const Model& model, Axle a, const Pose& left, const Pose& right,
                                                TBarPose& tbar) {
  const BarSpec& bar = model.spec.axle(a).bar;
  // N mm per rad of twist, from N m per deg.
  const double k = 1000 * bar.stiffness / rad(1);
  std::array<BarLoad, 2> out{};
  if (bar.type == BarSpec::Type::UBar) {
    // Both arms turn about the same axis (through both bearings); the twist is left minus right.
    const std::size_t slot = std::size_t(kBarArm - kMaxBodies);
    const double twist = left.angle[slot] - right.angle[slot];
    out[0].torque = -k * twist;
    out[1].torque = k * twist;
  } else if (bar.type == BarSpec::Type::TBar) {
    const TBar& t = *model.tbar(a);
    const std::array<const Pose*, 2> pose{&left, &right};
    std::array<Vec3, 2> lower;
    for (int i = 0; i < 2; ++i)
      lower[std::size_t(i)] = pose[std::size_t(i)]->apply(model.corner(corner_of(a, Side(i))).body_point(t.lower));
    const std::optional<TBarPose> solved = solve_tbar(t, lower, tbar);
    if (!solved) return std::nullopt;
    tbar = *solved;
    // The links' forces on the T balance its elastic torque about the shaft, its heave free:
    // J^T tension = (0, -k twist), J the links' length rates in (heave, twist).
    Eigen::Matrix2d j;
    tbar_residual(t, tbar, lower, &j);
    const Eigen::Vector2d tension = j.transpose().partialPivLu().solve(Eigen::Vector2d(0, -k * tbar.twist));
    for (int i = 0; i < 2; ++i)
      out[std::size_t(i)] = {0, tension[i], tbar_point(t, tbar, t.end[std::size_t(i)])};
  }
  return out;
}

void axle_forces(const Model& model, Axle a, const BodyPose& body, const std::array<Pose, 4>& pose,
                 const std::array<SolveReport, 4>& report, const std::array<CornerInput, 4>& input,
                 const std::array<WheelLoad, 4>& loads, std::array<CornerForces, 4>& out) {
  const int l = int(corner_of(a, Side::Left)), r = int(corner_of(a, Side::Right));
  TBarPose tbar;
  const std::optional<std::array<BarLoad, 2>> bar = bar_loads(model, a, pose[l], pose[r], tbar);
  if (!bar) {
    out[l] = {};
    out[l].problem = "the T-bar cannot be assembled on the solved corners";
    return;
  }
  const std::array<int, 2> side{l, r};
  std::array<CornerStatics, 2> statics;
  std::array<Wrench, 2> wrench;
  std::array<ThirdSpringLoad, 2> third{};
  for (std::size_t k = 0; k < 2; ++k) {
    const CornerModel& m = model.corner(Corner(side[k]));
    statics[k] = corner_statics(m);
    wrench[k] = wheel_wrench(m, input[side[k]], pose[side[k]], body, loads[side[k]]);
  }
  auto solve = [&] {
    for (std::size_t k = 0; k < 2; ++k) {
      const int i = side[k];
      out[i] = corner_forces(model.corner(Corner(i)), statics[k], input[i], pose[i], body, report[i], wrench[k],
                             (*bar)[k], third[k]);
    }
  };
  const AxleSpec& spec = model.spec.axle(a);
  const bool third_spring = statics[0].third_spring && spec.third_spring.rate;
  if (third_spring)
    for (std::size_t k = 0; k < 2; ++k) third[k].other_end = pose[side[1 - k]].apply(statics[1 - k].third_end);
  solve();
  if (third_spring && out[l].problem.empty() && out[r].problem.empty()) {
    // The axle's two bump freedoms z share the loads' powers Q with the springs: each corner's
    // own stiffness c (k s^2, a torsion bar's k_t w^2) and the third spring's k3 along its
    // length rates a: (diag(c) + k3 a a^T) z = Q, and the third spring's tension is k3 a.z.
    const double k3 = *spec.third_spring.rate;
    std::array<double, 2> c{}, q{}, rate{};
    for (std::size_t k = 0; k < 2; ++k) {
      const CornerForces& f = out[side[k]];
      const double stiffness = spec.spring_rate ? *spec.spring_rate : 1000 * *spec.torsion_bar_rate / rad(1);
      c[k] = stiffness * f.spring_rate * f.spring_rate;
      q[k] = f.bump_power;
      rate[k] = f.third_rate;
    }
    const double tension = k3 * (rate[0] * c[1] * q[0] + rate[1] * c[0] * q[1]) /
                           (c[0] * c[1] + k3 * (c[0] * rate[1] * rate[1] + c[1] * rate[0] * rate[0]));
    third = {ThirdSpringLoad{third[0].other_end, tension}, ThirdSpringLoad{third[1].other_end, tension}};
    solve();
  }
  Loads tube;  // a U-bar's drop links on its arms, which turn with the tube in its two bearings
  for (std::size_t k = 0; k < 2; ++k) {
    const int i = side[k];
    const CornerStatics& s = statics[k];
    if (s.drop_link < 0 || s.members.item[std::size_t(s.drop_link)].pb.body != kBarArm || !out[i].problem.empty())
      continue;
    const CornerStatics::Member& d = s.members.item[std::size_t(s.drop_link)];
    // In the left corner's body frame, which is the right one's (the car's body frame).
    const Vec3 end = pose[i].apply(d.pb), e = (end - pose[i].apply(d.pa)).normalized();
    tube.push({kBarArm, end, -out[i].members.item[std::size_t(s.drop_link)].force * e});
  }
  if (tube.count == 2) {
    const auto [left, right] = bearings(tube, kBarArm, model.corner(Corner(l))[P::CHAS_BarPnt],
                                        model.corner(Corner(r))[P::CHAS_BarPnt]);
    add_pickup(out[l], model.corner(Corner(l)).layout, body, P::CHAS_BarPnt, -left);
    add_pickup(out[r], model.corner(Corner(r)).layout, body, P::CHAS_BarPnt, -right);
  }
}

std::array<CornerForces, 4> car_forces(const Model& model, const SolvedCar& car, const std::array<WheelLoad, 4>& loads) {
  require_forces(model);
  std::array<CornerForces, 4> out;
  for (Axle a : kAxles)
    if (model.has(a)) axle_forces(model, a, car.body, car.pose, car.report, car.input, loads, out);
  return out;
}

}  // namespace hardpoint
