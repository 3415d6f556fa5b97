#include "kinematics/channels.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <stdexcept>
#include <cmath>
#include <limits>

#include "kinematics/forces.hpp"

namespace hardpoint {

CornerGeometry corner_geometry(const CornerModel& m, const CornerInput& in, const Pose& pose,
                               const BodyPose& body, const SolveReport& solved, Rates rates) {
  CornerGeometry g;
  const RigidPose& upright = pose.upright();
  const Eigen::Matrix3d R = upright.rotation.toRotationMatrix();
  auto carrier = [&](const Vec3& p) { return R * p + upright.translation; };
  const Vec3 centre = carrier(m.wheel_centre);
  const Vec3 axis = R * m.spin_axis;
  const Vec3& n = in.ground_normal;
  const Vec3 contact = centre - m.wheel_radius * (n - n.dot(axis) * axis).normalized();

  std::array<int, kPointCount> body_of{};  // the body carrying each of the layout's points
  for (const TypePoint& t : m.layout.points) {
    body_of[std::size_t(t.point)] = t.body;
    if (t.body == kTBar) continue;  // the axle's T-bar solve places them
    Vec3 p = t.body == 0 ? carrier(m[t.point]) : pose.apply({t.body, m[t.point]});
    if (t.point == Point::CHAS_TiePnt) p += in.tie;
    g.point[std::size_t(t.point)] = body.to_ground(p);
  }
  g.wheel_centre = body.to_ground(centre);
  g.contact = body.to_ground(contact);
  g.spin_axis = body.rotation * axis;
  g.body_up = body.rotation.col(2);
  g.body_forward = body.rotation.col(0);
  if (m.layout.actuation.rocker()) g.rocker_angle = pose.angle[kRocker - kMaxBodies];
  if (m.layout.bar.type == BarSpec::Type::UBar) g.bar_angle = pose.angle[kBarArm - kMaxBodies];
  if (rates == Rates::None) return g;

  // Bump: the ground offset rises by 1 mm; only the ground residual depends on it, with
  // derivative -1, so J * delta = e_ground (the solve's report keeps that rate).
  const VecN& rate = solved.bump_rate();
  const Vec3 omega = rate.head<3>(), v = rate.segment<3>(3);
  g.contact_rate = body.rotation * (omega.cross(contact - centre) + v);
  g.centre_rate = body.rotation * v;
  g.centre_rise_rate = v.z();
  if (rates == Rates::Carrier) return g;

  const PointVelocities point_rate(m.linkage, m.stage_list(), pose, rate);
  auto length_rate = [&](std::pair<Point, Point> element) {
    const BodyPoint end{body_of[std::size_t(element.first)], m[element.first]},
        base{body_of[std::size_t(element.second)], m[element.second]};
    // Along the element in the ground frame (its ends are placed already), its ends' bump
    // velocities turned there from the body frame.
    const Vec3 e = g[element.first] - g[element.second];
    return e.normalized().dot(body.rotation * (point_rate(end) - point_rate(base)));
  };
  g.coil_rate = length_rate(m.layout.spring);
  // A coil-over: one element.
  g.damper_rate = m.layout.damper == m.layout.spring ? g.coil_rate : length_rate(m.layout.damper);
  if (m.layout.actuation.rocker()) g.rocker_rate = point_rate.angle_rate(kRocker);
  if (m.layout.bar.type == BarSpec::Type::UBar) {
    g.bar_rate = point_rate.angle_rate(kBarArm);
  } else if (m.layout.bar.type == BarSpec::Type::TBar) {
    const Point lower = mount_point(m.layout.bar.on, false).point;
    g.bar_point_rate = body.rotation * point_rate({body_of[std::size_t(lower)], m[lower]});
  }
  if (m.layout.third_spring == ThirdSpring::Rockers) g.third_point_rate = body.rotation * point_rate({kRocker, m[Point::ROCK_3rdPnt]});
  return g;
}

double toe_deg(const CornerModel& m, const Pose& pose) {
  const Vec3 a = pose.upright().rotation * m.spin_axis;
  return deg(std::atan2(a.x(), m.side * a.y()));
}

double toe_rack_rate(const CornerModel& m, const CornerInput& in, const Pose& pose, const SolveReport& solved) {
  const Vec3 omega = -solved.solve(rack_derivative(m.linkage, in, pose)).head<3>();
  const Vec3 a = pose.upright().rotation * m.spin_axis, da = omega.cross(a);
  // toe = atan2(x, y) with x = a.x, y = side a.y: dtoe = (y dx - x dy) / (x^2 + y^2).
  const double x = a.x(), y = m.side * a.y();
  return deg((y * da.x() - x * m.side * da.y()) / (x * x + y * y));
}

double average_steer_deg(double toe_left, double toe_right) {
  // Road-wheel angle, positive left: -toe on the left wheel, +toe on the right one.
  return 0.5 * (toe_right - toe_left);
}

CornerChannels corner_channels(const Model& model, const CornerModel& m, const CornerGeometry& g,
                               double toe) {
  CornerChannels c;
  const Vec3& a = g.spin_axis;
  c.camber = -deg(std::asin(a.z()));
  c.camber_body = -deg(std::asin(a.dot(g.body_up)));
  c.toe = toe;

  if (m.type->has_steering_axis()) {  // else its channels are absent (Needs::SteeringAxis)
    const auto [low, k] = steering_axis(*m.type, g.point);
    c.caster = deg(std::atan2(-k.x(), k.z()));
    c.kpi = deg(std::atan2(-m.side * k.y(), k.z()));
    // Wheel-heading axes in the ground plane: l outward, h forward.
    const Vec3 l = Vec3(a.x(), a.y(), 0).normalized();
    const Vec3 h = m.side * l.cross(Vec3::UnitZ());
    auto kingpin_at_height = [&](double z) -> Vec3 { return low + k * ((z - low.z()) / k.z()); };
    const Vec3 ground_point = kingpin_at_height(0);
    c.scrub_radius = (g.contact - ground_point).dot(l);
    c.mechanical_trail = (ground_point - g.contact).dot(h);
    c.spindle_length = (g.wheel_centre - kingpin_at_height(g.wheel_centre.z())).dot(l);
  }

  c.wheel_centre_x = g.wheel_centre.x();
  c.wheel_centre_y = g.wheel_centre.y();
  c.wheel_centre_z = g.wheel_centre.z();
  c.contact_patch_x = g.contact.x();
  c.contact_patch_y = g.contact.y();
  const AxleLayout& layout = m.layout;
  c.coilover_length = (g[layout.spring.first] - g[layout.spring.second]).norm();
  c.motion_ratio = -g.coil_rate / g.centre_rise_rate;
  // Mirror-image motions give equal angles: the right rocker's axis is the mirrored left's.
  c.rocker_angle = m.side * deg(g.rocker_angle);
  c.rocker_angle_rate = m.side * deg(g.rocker_rate / g.centre_rise_rate);
  const Point rod = mount_point(layout.actuation.rod_on, true).point;
  c.rod_length = layout.actuation.rocker() ? (g[rod] - g[Point::ROCK_RodPnt]).norm() : 0;
  c.damper_length = (g[layout.damper.first] - g[layout.damper.second]).norm();
  c.damper_motion_ratio = -g.damper_rate / g.centre_rise_rate;
  // Both sides' arms turn about the one bar axis, as bar_twist takes them: unsigned by side.
  c.bar_arm_angle = deg(g.bar_angle);
  // The spring's force k x on its own travel x = MR z acts at the wheel as MR k x (virtual
  // work), so the wheel rate is k MR^2 (at the current motion ratio, without its change).
  const AxleSpec& axle = model.spec.axle(axle_of(m.corner));
  c.wheel_rate_heave = axle.spring_rate ? *axle.spring_rate * c.motion_ratio * c.motion_ratio : 0;
  // A torsion bar twists by the rocker angle: its rate k_t (N m/deg) is 1000 k_t rad(1) N mm per
  // deg^2 of twist, so by the same virtual work the wheel rate is that times (dtheta/dz)^2.
  c.torsion_bar_twist = c.rocker_angle;
  c.torsion_bar_twist_rate = c.rocker_angle_rate;
  if (axle.torsion_bar_rate)
    c.wheel_rate_heave = 1000 * *axle.torsion_bar_rate * rad(1) * c.rocker_angle_rate * c.rocker_angle_rate;
  c.wheel_rate_roll = c.wheel_rate_heave;  // plus the anti-roll bar's share (add_bar_roll_rates)

  // Side-view swing arm: the line from the point to the instant centre is normal to the
  // point's bump velocity, so tan(theta) = vx / vz (rear: the instant centre lies ahead).
  const bool front = axle_of(m.corner) == Axle::Front;
  const double sign = front ? 1.0 : -1.0;
  const VehicleSpec& veh = model.vehicle();
  const double lever = 100.0 * model.wheelbase() / veh.cg_height;
  const double brake = front ? veh.brake_front_fraction : 1 - veh.brake_front_fraction;
  const double drive = front ? veh.drive_front_fraction : 1 - veh.drive_front_fraction;
  const double anti_brake = brake * lever * sign * g.contact_rate.x() / g.contact_rate.z();
  const double anti_drive = drive * lever * sign * g.centre_rate.x() / g.centre_rate.z();
  c.anti_dive = front ? anti_brake : 0;
  c.anti_lift = front ? anti_drive : anti_brake;
  c.anti_squat = front ? 0 : anti_drive;
  return c;
}

namespace {

// Front view (y, z) lines and points in homogeneous coordinates: a line (a, b, c) holds the
// points with a y + b z + c = 0; the cross product of two lines is their intersection, and a
// point with w = 0 is one at infinity (parallel arms, for instance).
using Vec3h = Eigen::Vector3d;

Vec3h point_h(const Vec3& p) { return {p.y(), p.z(), 1.0}; }

// Line through p normal to the direction d, in the view whose horizontal axis is u (1: the
// front view, y; 0: the side view, x).
Vec3h line_normal_to(const Vec3& p, const Vec3& d, int u) {
  return {d[u], d.z(), -(d[u] * p[u] + d.z() * p.z())};
}

// Of two unit-normal lines: below this |w| they are parallel, and below this relative norm of
// their cross product they are one line.
constexpr double kParallelLines = 1e-12, kCoincidentLines = 1e-9;

// Intersection of the two wheels' lines; coincident lines (a parallelogram linkage with
// horizontal arms) put the centre midway between the contact patches.
std::pair<double, double> intersect(Vec3h l1, Vec3h l2, const Vec3& c1, const Vec3& c2, int u = 1) {
  l1 /= l1.head<2>().norm();
  l2 /= l2.head<2>().norm();
  const Vec3h p = l1.cross(l2);
  if (std::abs(p.z()) > kParallelLines) return {p.x() / p.z(), p.y() / p.z()};
  if (p.norm() < kCoincidentLines * (1 + std::abs(l1.z()) + std::abs(l2.z())))
    return {0.5 * (c1[u] + c2[u]), 0.5 * (c1.z() + c2.z())};
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {std::copysign(inf, p.x()), std::copysign(inf, p.y())};
}

// The instant plane cut by the front-view plane through the wheel centre.
Vec3h plane_line(const InstantPlane& plane, const CornerGeometry& g) {
  const Vec3& a = g[plane.a];
  const Vec3 n = plane.normal_ab ? Vec3(g[plane.b] - a) : Vec3((g[plane.b] - a).cross(g[plane.c] - a));
  return {n.y(), n.z(), n.x() * g.wheel_centre.x() - n.dot(a)};
}

// Where the front-view plane through the wheel centre meets the axis of a twist of zero pitch
// (the rotation a five-link's links allow besides the steering one, a semi-trailing arm's pivot
// axis): the point whose velocity has no y or z part, at infinity for a translation.
Vec3h instant_centre(const CornerGeometry& g, const Twist& t) {
  const Vec3 &w = t.omega, &v = t.velocity;
  const double rx = g.wheel_centre.x() - t.origin.x();
  // v + w x r = 0 in y and z, r = (rx, y - origin.y, z - origin.z).
  return {w.y() * rx - v.z() + t.origin.y() * w.x(), v.y() + w.z() * rx + t.origin.z() * w.x(), w.x()};
}

Vec3h geometric_line(const CornerGeometry& g, const SuspensionTypeInfo& type) {
  // contact patch to instant centre
  Vec3h centre;
  if (type.link_axes)
    centre = instant_centre(g, link_rotations(type, g.point).twist[1]);
  else if (const auto& pivot = type.pivot)
    centre = instant_centre(g, {g[pivot->second] - g[pivot->first], Vec3::Zero(), g[pivot->first]});
  else
    centre = plane_line(type.instant[0], g).cross(plane_line(type.instant[1], g));
  return point_h(g.contact).cross(centre);
}

}  // namespace

void add_bar_roll_rates(double stiffness, const CornerGeometry& left, const CornerGeometry& right,
                        CornerChannels& l, CornerChannels& r) {
  // Twist tau = b_l z_l - b_r z_r (b: deg of arm turn per mm of the wheel's own travel) stores
  // U = K' tau^2 / 2, K' = 1000 K pi/180 N*mm/deg^2. By virtual work the bar pushes on the left
  // wheel with dU/dz_l = K' tau b_l; in roll (z_r = -z_l) tau = (b_l + b_r) z_l, so its rate
  // there is K' b_l (b_l + b_r), and likewise on the right.
  const double b_l = deg(left.bar_rate / left.centre_rise_rate), b_r = deg(right.bar_rate / right.centre_rise_rate);
  const double k = 1000 * stiffness * rad(1);
  l.wheel_rate_roll += k * b_l * (b_l + b_r);
  r.wheel_rate_roll += k * b_r * (b_l + b_r);
}

ThirdSpringState third_spring_state(const CornerGeometry& left, const CornerGeometry& right) {
  const Vec3 d = left[Point::ROCK_3rdPnt] - right[Point::ROCK_3rdPnt];
  const Vec3 e = d.normalized();  // from the right end to the left one
  return {d.norm(), e.dot(left.third_point_rate) / left.centre_rise_rate,
          -e.dot(right.third_point_rate) / right.centre_rise_rate};
}

ThirdSpringState tbar_third_spring_state(const TBar& t, double heave, const std::array<Vec3, 2>& ends,
                                         const CornerGeometry& left, const CornerGeometry& right) {
  const Vec3 arm = Eigen::AngleAxisd(heave, t.axis).toRotationMatrix() * (ends[0] - t.pivot);
  const Vec3 d = t.pivot + arm - ends[1];
  // d(length)/d(heave) = e.(axis x arm), e the spring's unit vector from its chassis end.
  const double per_heave = d.normalized().dot(t.axis.cross(arm));
  return {d.norm(), per_heave * left.tbar_heave_rate / left.centre_rise_rate,
          per_heave * right.tbar_heave_rate / right.centre_rise_rate};
}

void add_third_spring_rates(double rate, const ThirdSpringState& s, CornerChannels& l, CornerChannels& r) {
  l.wheel_rate_heave += rate * s.left * (s.left + s.right);
  r.wheel_rate_heave += rate * s.right * (s.left + s.right);
  l.wheel_rate_roll += rate * s.left * (s.left - s.right);
  r.wheel_rate_roll += rate * s.right * (s.right - s.left);
}

double roll_stiffness(double rate_left, double rate_right, double track) {
  return (rate_left + rate_right) * 0.25 * track * track * rad(1) / 1000;  // N*mm/rad -> N*m/deg
}

std::pair<double, double> kinematic_centre(const CornerGeometry& a, const CornerGeometry& b, int u) {
  return intersect(line_normal_to(a.contact, a.contact_rate, u), line_normal_to(b.contact, b.contact_rate, u),
                   a.contact, b.contact, u);
}

AxleChannels axle_channels(const AxleLayout& layout, const CornerGeometry& left,
                           const CornerGeometry& right, double toe_left, double toe_right, bool geometric) {
  const SuspensionTypeInfo& type = *layout.type;
  AxleChannels a{};
  std::tie(a.roll_centre_y, a.roll_centre_z) = kinematic_centre(left, right, 1);
  if (geometric)
    std::tie(a.roll_centre_geometric_y, a.roll_centre_geometric_z) =
        intersect(geometric_line(left, type), geometric_line(right, type), left.contact, right.contact);
  a.track = left.contact.y() - right.contact.y();
  a.steer_angle = average_steer_deg(toe_left, toe_right);
  a.ackerman = -toe_left - toe_right;  // inner minus outer road-wheel angle, either turn
  // Both bar arms' angles are about the one bar axis (towards the left bearing).
  a.bar_twist = deg(left.bar_angle - right.bar_angle);
  // Per mm of one wheel's travel against the other's (z_left - z_right, z_left = -z_right).
  a.bar_motion_ratio = deg(0.5 * (left.bar_rate / left.centre_rise_rate + right.bar_rate / right.centre_rise_rate));
  return a;
}

namespace {

// Where each channel's value is kept in StepChannels.
double CornerChannels::*corner_field(ChannelId id) {
  using C = CornerChannels;
  using I = ChannelId;
  switch (id) {
    case I::camber: return &C::camber;
    case I::camber_body: return &C::camber_body;
    case I::toe: return &C::toe;
    case I::caster: return &C::caster;
    case I::kpi: return &C::kpi;
    case I::scrub_radius: return &C::scrub_radius;
    case I::mechanical_trail: return &C::mechanical_trail;
    case I::spindle_length: return &C::spindle_length;
    case I::wheel_centre_x: return &C::wheel_centre_x;
    case I::wheel_centre_y: return &C::wheel_centre_y;
    case I::wheel_centre_z: return &C::wheel_centre_z;
    case I::contact_patch_x: return &C::contact_patch_x;
    case I::contact_patch_y: return &C::contact_patch_y;
    case I::coilover_length: return &C::coilover_length;
    case I::motion_ratio: return &C::motion_ratio;
    case I::wheel_rate_heave: return &C::wheel_rate_heave;
    case I::wheel_rate_roll: return &C::wheel_rate_roll;
    case I::anti_dive: return &C::anti_dive;
    case I::anti_lift: return &C::anti_lift;
    case I::anti_squat: return &C::anti_squat;
    case I::rocker_angle: return &C::rocker_angle;
    case I::rocker_angle_rate: return &C::rocker_angle_rate;
    case I::rod_length: return &C::rod_length;
    case I::damper_length: return &C::damper_length;
    case I::damper_motion_ratio: return &C::damper_motion_ratio;
    case I::bar_arm_angle: return &C::bar_arm_angle;
    case I::torsion_bar_twist: return &C::torsion_bar_twist;
    case I::torsion_bar_twist_rate: return &C::torsion_bar_twist_rate;
    default: throw std::logic_error("corner_field: not a corner channel");
  }
}

double AxleChannels::*axle_field(ChannelId id) {
  using A = AxleChannels;
  using I = ChannelId;
  switch (id) {
    case I::roll_centre_y: return &A::roll_centre_y;
    case I::roll_centre_z: return &A::roll_centre_z;
    case I::roll_centre_geometric_y: return &A::roll_centre_geometric_y;
    case I::roll_centre_geometric_z: return &A::roll_centre_geometric_z;
    case I::track: return &A::track;
    case I::steer_angle: return &A::steer_angle;
    case I::ackerman: return &A::ackerman;
    case I::steering_ratio: return &A::steering_ratio;
    case I::rack_travel: return &A::rack_travel;
    case I::pitman_arm_angle: return &A::pitman_arm_angle;
    case I::bar_twist: return &A::bar_twist;
    case I::bar_motion_ratio: return &A::bar_motion_ratio;
    case I::tbar_heave_angle: return &A::tbar_heave_angle;
    case I::roll_stiffness: return &A::roll_stiffness;
    case I::third_spring_length: return &A::third_spring_length;
    case I::third_spring_travel: return &A::third_spring_travel;
    case I::third_spring_motion_ratio: return &A::third_spring_motion_ratio;
    default: throw std::logic_error("axle_field: not an axle channel");
  }
}

ColumnValue vehicle_value(ChannelId id) {
  using I = ChannelId;
  switch (id) {
    case I::wheelbase_left: return [](const StepChannels& ch, const StepGeometry&) { return ch.wheelbase_left; };
    case I::wheelbase_right: return [](const StepChannels& ch, const StepGeometry&) { return ch.wheelbase_right; };
    default: {
      const int side = int(*channel_info(id).side);
      const bool x = id == I::pitch_centre_x_left || id == I::pitch_centre_x_right;
      return [side, x](const StepChannels& ch, const StepGeometry&) {
        return x ? ch.pitch_centre[side].first : ch.pitch_centre[side].second;
      };
    }
  }
}

bool has(const ChannelLayout& layout, Axle a, Needs needs) {
  switch (needs) {
    case Needs::Steering: return layout.steering[int(a)];
    case Needs::Rack: return layout.steering[int(a)] && !layout.pitman_arm[int(a)];
    case Needs::PitmanArm: return layout.pitman_arm[int(a)];
    case Needs::Rocker: return layout.axle[int(a)].actuation.rocker();
    case Needs::Damper: return layout.axle[int(a)].actuation.separate_damper();
    case Needs::Bar: return layout.axle[int(a)].bar.type != BarSpec::Type::None;
    case Needs::UBar: return layout.axle[int(a)].bar.type == BarSpec::Type::UBar;
    case Needs::TBar: return layout.axle[int(a)].bar.type == BarSpec::Type::TBar;
    case Needs::Rate: return layout.rates[int(a)];
    case Needs::Coil: return layout.axle[int(a)].coil_spring();
    case Needs::TorsionBar: return layout.axle[int(a)].actuation.torsion_bar;
    case Needs::ThirdSpring: return layout.axle[int(a)].third_spring != ThirdSpring::None;
    case Needs::SteeringAxis: return layout.axle[int(a)].type->has_steering_axis();
    case Needs::SolidAxle: return false;  // a corner axle: a solid axle's columns are its own (below)
    default: return true;
  }
}

// The single definition of the column order: emit(column, value) once per column after the
// input, value(ch, geo) reading it off a step (a ColumnValue).
template <class Emit>
void for_each_column(const ChannelLayout& layout, Emit&& emit) {
  // A single-axle model has no columns for the missing axle nor the vehicle's.
  const auto& present = layout.present;
  for (const ChannelInfo& info : channel_registry()) {
    if (info.needs == Needs::Load || info.kc != layout.kc) continue;  // the forces' own block below
    Column col{Column::Kind::Channel};
    col.channel = info.id;
    switch (info.scope) {
      case Scope::Corner:
        for (Corner c : kCorners) {
          const Axle a = axle_of(c);
          if (!present[int(a)] || !(a == Axle::Front ? info.front : info.rear) || !has(layout, a, info.needs)) continue;
          col.corner = c;
          // The rig's gradients are no step's: the K&C rig fills them (kc_rig.hpp).
          if (info.kc) emit(col, ColumnValue{});
          else emit(col, [i = int(c), field = corner_field(info.id)](const StepChannels& ch, const StepGeometry&) {
            return ch.corner[i].*field;
          });
        }
        break;
      case Scope::Axle:
        for (Axle a : kAxles) {
          if (!present[int(a)] || !has(layout, a, info.needs)) continue;
          col.axle = a;
          if (info.kc) emit(col, ColumnValue{});
          else emit(col, [i = int(a), field = axle_field(info.id)](const StepChannels& ch, const StepGeometry&) {
            return ch.axle[i].*field;
          });
        }
        break;
      case Scope::Vehicle:
        if (present[0] && present[1]) emit(col, vehicle_value(info.id));
        break;
    }
  }
  for (Axle a : kAxles) {
    if (!layout.solid[int(a)] || layout.kc) continue;  // the K&C rig does not take a solid axle
    for (const SolidAxleColumn& s : solid_axle_columns()) {
      if (s.needs_rate && !layout.rates[int(a)]) continue;
      Column col{Column::Kind::Channel};
      col.channel = s.id;
      col.axle = a;
      if (!s.wheel) {
        emit(col, [i = int(a), f = s.axle](const StepChannels& ch, const StepGeometry&) { return ch.solid[i].*f; });
        continue;
      }
      for (Side side : {Side::Left, Side::Right}) {
        col.corner = corner_of(a, side);
        emit(col, [i = int(a), k = int(side), f = s.wheel](const StepChannels& ch, const StepGeometry&) {
          return ch.solid[i].wheel[k].*f;
        });
      }
    }
  }
  if (layout.kc) return;
  if (layout.forces)
    for (Corner c : kCorners) {
      if (!present[int(axle_of(c))]) continue;
      Column col{Column::Kind::Channel};
      col.corner = c;
      for (const ChannelLayout::MemberColumn& m : layout.members[int(axle_of(c))]) {
        col.channel = m.channel;
        emit(col, [i = int(c), k = m.index](const StepChannels& ch, const StepGeometry&) { return ch.member_force[i][k]; });
      }
      col.channel = ChannelId::link_force_max;
      emit(col, [i = int(c)](const StepChannels& ch, const StepGeometry&) { return ch.link_force_max[i]; });
    }
  if (layout.forces)
    for (Axle a : kAxles) {
      if (!layout.solid[int(a)]) continue;
      Column col{Column::Kind::Channel};
      for (const ChannelLayout::AxleMemberColumn& m : layout.solid_members[int(a)]) {
        col.channel = m.channel;
        if (m.side) col.corner = corner_of(a, *m.side);
        col.axle = a;
        emit(col, [i = int(a), k = m.index](const StepChannels& ch, const StepGeometry&) { return ch.solid_force[i][k]; });
      }
      col.channel = ChannelId::link_force_max;
      for (Side side : {Side::Left, Side::Right}) {
        col.corner = corner_of(a, side);
        emit(col, [i = int(corner_of(a, side))](const StepChannels& ch, const StepGeometry&) { return ch.link_force_max[i]; });
      }
    }
  if (!layout.positions) return;
  for (Corner c : kCorners) {
    if (!present[int(axle_of(c))]) continue;
    Column col{Column::Kind::Position};
    col.corner = c;
    auto point = [&](auto get) {
      for (col.xyz = 0; col.xyz < 3; ++col.xyz)
        emit(col, [get, i = int(c), k = col.xyz](const StepChannels&, const StepGeometry& geo) { return get(*geo[i])[k]; });
    };
    for (const TypePoint& t : layout.axle[int(axle_of(c))].points) {
      col.point = t;
      point([p = t.point](const CornerGeometry& g) -> const Vec3& { return g[p]; });
    }
    col.locus = Column::Locus::WheelCentre;
    point([](const CornerGeometry& g) -> const Vec3& { return g.wheel_centre; });
    col.locus = Column::Locus::ContactPatch;
    point([](const CornerGeometry& g) -> const Vec3& { return g.contact; });
  }
}

// What one column reads (ChannelLayout's flags): the geometry of corners (its own, both of its
// axle, or the side's two for a wheelbase or pitch centre), and which computed channels.
struct Reads {
  std::array<bool, 4> geometry{}, corner_channels{};
  std::array<Rates, 4> rates{};
  std::array<bool, 2> axle_channels{}, geometric_centre{}, pitch_centre{};
  std::array<bool, 2> forces{};  // the axle's forces, from both its corners (and its bar)
  std::array<bool, 2> solid{};   // a solid axle's channels
};

Reads reads_of(const ChannelLayout& layout, const Column& col) {
  Reads r;
  if (col.kind == Column::Kind::Position) {
    // A T-bar's points are solved from both corners of its axle.
    const Axle a = axle_of(col.corner);
    const bool tbar = col.locus == Column::Locus::Point && layout.axle[int(a)].body(col.point.point) == kTBar;
    for (Corner c : kCorners) r.geometry[int(c)] = c == col.corner || (tbar && axle_of(c) == a);
    return r;
  }
  const ChannelInfo& info = col.info();
  if (info.scope != Scope::Vehicle) {
    const Axle a = info.scope == Scope::Corner ? axle_of(col.corner) : col.axle;
    if (layout.solid[int(a)]) {
      r.solid[int(a)] = true;
      return r;
    }
  }
  for (Corner c : kCorners) {
    const bool own = info.scope == Scope::Corner && col.corner == c;
    const bool axle = info.scope == Scope::Axle && col.axle == axle_of(c);
    const bool side = info.side == side_of(c);
    // Both wheels of the corner's axle (a wheel's rate in roll has the anti-roll bar's share, in
    // heave too a third spring's).
    const bool third = col.channel == ChannelId::wheel_rate_heave && layout.axle[int(axle_of(c))].third_spring != ThirdSpring::None;
    const bool both = (info.both_wheels || third) && info.scope == Scope::Corner && axle_of(col.corner) == axle_of(c);
    // A corner's forces are solved with its axle's (both corners, and the bar between them).
    const bool force = info.needs == Needs::Load && axle_of(col.corner) == axle_of(c);
    r.geometry[int(c)] = own || axle || side || both || force;
    if (force) r.forces[int(axle_of(c))] = true;
    if (r.geometry[int(c)]) r.rates[int(c)] = info.rates;
    r.corner_channels[int(c)] = own || both || (axle && info.both_wheels);
  }
  for (Axle a : kAxles) {
    r.axle_channels[int(a)] = info.scope == Scope::Axle && col.axle == a;
    r.geometric_centre[int(a)] = r.axle_channels[int(a)] && info.geometric_centre;
  }
  for (Side s : {Side::Left, Side::Right}) r.pitch_centre[int(s)] = info.pitch_centre && info.side == s;
  return r;
}

}  // namespace

ChannelLayout ChannelLayout::make(const Model& model, Motion swept, bool positions,
                                  const std::vector<std::string>& selection, bool forces) {
  return build(model, swept, positions, selection, forces, false);
}

ChannelLayout ChannelLayout::make_kc(const Model& model, const std::vector<std::string>& selection) {
  return build(model, Motion::Heave, false, selection, false, true);
}

ChannelLayout ChannelLayout::build(const Model& model, Motion swept, bool positions,
                                   const std::vector<std::string>& selection, bool forces, bool kc) {
  if (forces) require_forces(model);
  ChannelLayout layout;
  layout.kc = kc;
  layout.positions = positions;
  layout.selection = selection;
  layout.forces = forces;
  for (Axle a : kAxles) {
    layout.present[int(a)] = model.has(a);
    layout.steering[int(a)] = model.has_steering(a);
    layout.pitman_arm[int(a)] = model.has_pitman_arm(a);
    if (model.has(a)) layout.axle[int(a)] = model.corner(corner_of(a, Side::Left)).layout;
    layout.rates[int(a)] = model.has(a) && model.spec.axle(a).has_rates();
    if (const SolidAxleModel* s = model.solid_axle(a)) {
      layout.solid[int(a)] = true;
      layout.rates[int(a)] = s->spec.spring_rate.has_value();
      if (forces) {  // its links (a three-link's central upper link has a channel of its own), its springs
        std::size_t k = 0;
        for (const AxleLink& l : s->links)
          layout.solid_members[int(a)].push_back(
              {!l.side && l.name == "upper_link" ? ChannelId::force_central_upper_link : member_channel(l.name)->id, l.side, k++});
        for (Side side : {Side::Left, Side::Right}) layout.solid_members[int(a)].push_back({ChannelId::force_spring, side, k++});
      }
    }
    if (forces && model.has(a)) {
      const CornerStatics s = corner_statics(model.corner(corner_of(a, Side::Left)));
      for (std::size_t k = 0; k < s.members.count; ++k) {
        if (int(k) == s.damper) continue;  // quasi-static: it carries nothing
        const ChannelInfo* info = member_channel(s.members.item[k].name);
        if (!info) throw std::logic_error(fmt::format("no force channel for the member {}", s.members.item[k].name));
        layout.members[int(a)].push_back({info->id, k});
      }
    }
  }
  std::vector<Column> all;
  std::vector<std::string> names;
  std::vector<ColumnValue> values;
  for_each_column(layout, [&](const Column& col, ColumnValue value) {
    all.push_back(col);
    names.push_back(column_name(col));
    values.push_back(std::move(value));
  });
  layout.kept.assign(all.size(), selection.empty());
  for (const std::string& name : selection) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end())
      throw std::invalid_argument(fmt::format("unknown channel '{}' in the selection (valid: {})", name,
                                              fmt::join(names, ", ")));
    layout.kept[std::size_t(it - names.begin())] = true;
  }
  layout.ids.push_back({Column::Kind::Input, swept});
  layout.columns.emplace_back(motion_column(swept));
  auto add = [](auto& to, const auto& from) {
    for (std::size_t k = 0; k < to.size(); ++k) to[k] = to[k] || from[k];
  };
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!layout.kept[i]) continue;
    layout.ids.push_back(all[i]);
    layout.columns.push_back(std::move(names[i]));
    layout.values.push_back(std::move(values[i]));
    const Reads reads = reads_of(layout, all[i]);
    add(layout.corner_needed, reads.geometry);
    add(layout.corner_channels, reads.corner_channels);
    for (Corner c : kCorners)
      layout.corner_rates[int(c)] = std::max(layout.corner_rates[int(c)], reads.rates[int(c)]);
    add(layout.axle_channels, reads.axle_channels);
    add(layout.geometric_centre, reads.geometric_centre);
    add(layout.pitch_centre, reads.pitch_centre);
    add(layout.axle_forces, reads.forces);
    add(layout.solid_needed, reads.solid);
    if (all[i].kind == Column::Kind::Channel && all[i].channel == ChannelId::steering_ratio)
      layout.steering_ratio[int(all[i].axle)] = true;
  }
  if (selection.empty()) {  // every column: everything the model has, whatever reads_of() says
    for (Corner c : kCorners) {
      layout.corner_needed[int(c)] = layout.corner_channels[int(c)] = model.has(axle_of(c));
      layout.corner_rates[int(c)] = Rates::All;
    }
    layout.axle_channels = layout.geometric_centre = layout.present;
    layout.solid_needed = layout.solid;
    layout.pitch_centre.fill(layout.present[0] && layout.present[1]);
    if (forces) layout.axle_forces = layout.present;
  }
  return layout;
}

std::optional<std::size_t> ChannelLayout::find(std::string_view column) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return i;
  return std::nullopt;
}

std::optional<std::size_t> ChannelLayout::find(const Column& column) const {
  const auto it = std::find(ids.begin(), ids.end(), column);
  if (it == ids.end()) return std::nullopt;
  return std::size_t(it - ids.begin());
}

void write_row(const ChannelLayout& layout, double input, const StepChannels& ch,
               const StepGeometry& geometry, double* values) {
  *values++ = input;
  for (const ColumnValue& value : layout.values) *values++ = value(ch, geometry);
}

}  // namespace hardpoint
