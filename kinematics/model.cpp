#include "kinematics/model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fmt/format.h>

namespace hardpoint {

std::optional<Point> point_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kPointCount; ++i)
    if (point_name(Point(i)) == name) return Point(i);
  return std::nullopt;
}

Hardpoints mirror(const Hardpoints& h) {
  Hardpoints m;
  for (std::size_t i = 0; i < kPointCount; ++i) m[i] = mirror(h[i]);
  return m;
}

Hardpoints AxleSpec::hardpoints(Side s) const {
  if (s == Side::Left) return left;
  return right ? *right : mirror(left);
}
const WheelSpec& AxleSpec::wheel(Side s) const {
  return s == Side::Right && wheel_right ? *wheel_right : wheel_left;
}

namespace {

std::string where(Corner c) {
  return fmt::format("{} axle, {} side", axle_name(axle_of(c)),
                     side_of(c) == Side::Left ? "left" : "right");
}

void require(bool ok, Corner c, std::string_view what) {
  if (!ok) throw ModelError(fmt::format("{}: {}", where(c), what));
}

void check_distinct(const Hardpoints& h, Point a, Point b, Corner c) {
  require((at(h, a) - at(h, b)).norm() > 1e-6, c,
          fmt::format("{} and {} coincide; they must be distinct points", point_name(a),
                      point_name(b)));
}

CornerModel build_corner(const ModelSpec& spec, Corner c, double ground_z) {
  const AxleSpec& axle = spec.axle(axle_of(c));
  const Side side = side_of(c);
  const double s = side_sign(side);
  Hardpoints h = axle.hardpoints(side);
  for (auto& p : h) p.z() -= ground_z;
  const WheelSpec& w = axle.wheel(side);

  for (auto [a, b] : {std::pair{Point::CHAS_LowFor, Point::CHAS_LowAft},
                      {Point::CHAS_UppFor, Point::CHAS_UppAft},
                      {Point::UPRI_LowPnt, Point::UPRI_UppPnt},
                      {Point::UPRI_LowPnt, Point::UPRI_TiePnt},
                      {Point::UPRI_UppPnt, Point::UPRI_TiePnt},
                      {Point::CHAS_TiePnt, Point::UPRI_TiePnt},
                      {Point::NSMA_AttPnt, Point::CHAS_AttPnt},
                      {Point::CHAS_LowFor, Point::UPRI_LowPnt},
                      {Point::CHAS_LowAft, Point::UPRI_LowPnt},
                      {Point::CHAS_UppFor, Point::UPRI_UppPnt},
                      {Point::CHAS_UppAft, Point::UPRI_UppPnt}})
    check_distinct(h, a, b, c);
  const Vec3 kingpin = at(h, Point::UPRI_UppPnt) - at(h, Point::UPRI_LowPnt);
  require(kingpin.cross(at(h, Point::UPRI_TiePnt) - at(h, Point::UPRI_LowPnt)).norm() >
              1e-6 * kingpin.squaredNorm(),
          c, "UPRI_TiePnt lies on the kingpin axis (UPRI_LowPnt-UPRI_UppPnt): steering is undefined");
  auto arm_ok = [&](Point f, Point a, Point u) {
    const Vec3 axis = at(h, a) - at(h, f);
    return axis.cross(at(h, u) - at(h, f)).norm() > 1e-6 * axis.squaredNorm();
  };
  require(arm_ok(Point::CHAS_LowFor, Point::CHAS_LowAft, Point::UPRI_LowPnt), c,
          "UPRI_LowPnt lies on the lower arm's pivot axis");
  require(arm_ok(Point::CHAS_UppFor, Point::CHAS_UppAft, Point::UPRI_UppPnt), c,
          "UPRI_UppPnt lies on the upper arm's pivot axis");
  require(w.tire_diameter > 0, c, "wheel.tire_diameter must be positive");
  require(w.rim_diameter > 0 && w.rim_diameter < w.tire_diameter, c,
          "wheel.rim_diameter must be positive and smaller than tire_diameter");
  require(w.tire_width > 0, c, "wheel.tire_width must be positive");
  require(w.half_track + w.lateral_offset > 0, c, "wheel.half_track must be positive");
  require(std::abs(w.static_camber) < 45 && std::abs(w.static_toe) < 45, c,
          "wheel.static_camber and static_toe must be within +-45 deg");

  CornerModel m;
  m.corner = c;
  m.side = s;
  m.low_for = at(h, Point::CHAS_LowFor);
  m.low_aft = at(h, Point::CHAS_LowAft);
  m.upp_for = at(h, Point::CHAS_UppFor);
  m.upp_aft = at(h, Point::CHAS_UppAft);
  m.tie_chassis = at(h, Point::CHAS_TiePnt);
  m.coil_chassis = at(h, Point::CHAS_AttPnt);
  m.low = at(h, Point::UPRI_LowPnt);
  m.upp = at(h, Point::UPRI_UppPnt);
  m.tie = at(h, Point::UPRI_TiePnt);
  m.coil_upright = at(h, Point::NSMA_AttPnt);

  // Spin axis from static camber (top out, +) and toe (toe-in, +), mirrored by the side sign;
  // the wheel centre sits one tyre radius above the contact patch inside the wheel plane.
  const double cam = rad(w.static_camber), toe = rad(w.static_toe);
  m.spin_axis = Vec3(std::sin(toe) * std::cos(cam), s * std::cos(toe) * std::cos(cam),
                     -std::sin(cam));
  const Vec3 heading(std::cos(toe), -s * std::sin(toe), 0);
  const Vec3 up = s * heading.cross(m.spin_axis);
  m.wheel_radius = w.tire_diameter / 2;
  const Vec3 contact(w.longitudinal_offset, s * (w.half_track + w.lateral_offset), 0);
  m.wheel_centre = contact + m.wheel_radius * up;
  m.tire_width = w.tire_width;
  m.rim_diameter = w.rim_diameter;
  return m;
}

// The double A-arm's linkage: the upright held by the arms' four links, the tie rod (its
// chassis end on the rack, if any) and the tyre on the ground.
Linkage double_wishbone_linkage(const CornerModel& m) {
  Linkage l;
  l.bodies = 1;
  l.reference[0] = m.wheel_centre;
  for (auto [upright, chassis] : {std::pair{m.low, m.low_for}, {m.low, m.low_aft},
                                  {m.upp, m.upp_for}, {m.upp, m.upp_aft}})
    l.add(distance({0, upright}, {kChassis, chassis}));
  Constraint tie = distance({0, m.tie}, {kChassis, m.tie_chassis});
  tie.direction = m.rack_direction;
  l.add(tie);
  Constraint ground{Constraint::Kind::Ground, {0, m.wheel_centre}, {}};
  ground.length = m.wheel_radius;
  ground.direction = m.spin_axis;
  l.add(ground);
  return l;
}

}  // namespace

Model build_model(const ModelSpec& spec) {
  const VehicleSpec& v = spec.vehicle;
  if (!(v.mass > 0)) throw ModelError("vehicle.mass must be positive (kg)");
  if (!(v.cg_height > 0)) throw ModelError("vehicle.cg_height must be positive (mm)");
  for (auto [value, name] : {std::pair{v.front_mass_fraction, "front_mass_fraction"},
                             {v.brake_front_fraction, "brake_front_fraction"},
                             {v.drive_front_fraction, "drive_front_fraction"}})
    if (!(value >= 0 && value <= 1))
      throw ModelError(fmt::format("vehicle.{} must be between 0 and 1, got {}", name, value));

  // One ground plane for the whole car: every static contact patch at the same height.
  const double ground_z = spec.axle(Axle::Front).wheel(Side::Left).vertical_offset;
  for (Corner c : kCorners)
    if (std::abs(spec.axle(axle_of(c)).wheel(side_of(c)).vertical_offset - ground_z) > 1e-9)
      throw ModelError(fmt::format(
          "{}: wheel.vertical_offset differs from the front left's ({} mm); all static contact "
          "patches must lie on one ground plane",
          where(c), ground_z));

  Model model;
  model.spec = spec;
  for (Corner c : kCorners) model.corners[std::size_t(c)] = build_corner(spec, c, ground_z);

  for (Axle a : kAxles) {
    const SteeringSpec& st = spec.axle(a).steering;
    if (st.type != SteeringSpec::Type::Rack) continue;
    CornerModel& l = model.corners[int(corner_of(a, Side::Left))];
    CornerModel& r = model.corners[int(corner_of(a, Side::Right))];
    const Vec3 rack = l.tie_chassis - r.tie_chassis;
    if (rack.norm() < 1e-6)
      throw ModelError(fmt::format(
          "{} axle: the left and right CHAS_TiePnt coincide; the rack axis runs through them",
          axle_name(a)));
    if (!(st.c_factor > 0))
      throw ModelError(fmt::format("{} axle: steering.c_factor must be positive (mm/rev)",
                                   axle_name(a)));
    const Vec3 dir = rack.normalized();
    // Which way the rack moves for a left turn depends on whether the steering arm points
    // forward or rearward: a yaw rotation about the kingpin by +d moves UPRI_TiePnt by
    // d * k x arm, and the tie rod (length kept) then needs rack travel of the same sign as
    // (t.(k x arm)) / (t.dir), t the tie-rod vector.
    const Vec3 k = (l.upp - l.low).normalized();
    const Vec3 arm = l.tie - l.low;
    const Vec3 t = l.tie - l.tie_chassis;
    const double sign = (t.dot(k.cross(arm)) / t.dot(dir)) > 0 ? 1.0 : -1.0;
    for (CornerModel* cm : {&l, &r}) {
      cm->rack_direction = dir;
      cm->rack_per_steer_deg = sign * st.c_factor / 360.0;
    }
  }
  for (CornerModel& m : model.corners) {
    m.linkage = double_wishbone_linkage(m);
    m.coil_end = {0, m.coil_upright};
    m.coil_chassis_end = {kChassis, m.coil_chassis};
  }
  return model;
}

double Model::track(Axle a) const {
  return spec.axle(a).wheel(Side::Left).half_track + spec.axle(a).wheel(Side::Left).lateral_offset +
         spec.axle(a).wheel(Side::Right).half_track + spec.axle(a).wheel(Side::Right).lateral_offset;
}

double Model::wheelbase() const {
  auto x = [&](Axle a, Side s) { return spec.axle(a).wheel(s).longitudinal_offset; };
  return 0.5 * (x(Axle::Front, Side::Left) - x(Axle::Rear, Side::Left) +
                x(Axle::Front, Side::Right) - x(Axle::Rear, Side::Right));
}

Vec3 Model::cg() const {
  auto x = [&](Axle a) {
    return 0.5 * (spec.axle(a).wheel(Side::Left).longitudinal_offset +
                  spec.axle(a).wheel(Side::Right).longitudinal_offset);
  };
  const double f = spec.vehicle.front_mass_fraction;
  return {f * x(Axle::Front) + (1 - f) * x(Axle::Rear), 0, spec.vehicle.cg_height};
}

}  // namespace hardpoint
