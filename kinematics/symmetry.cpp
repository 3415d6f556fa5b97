#include "kinematics/symmetry.hpp"

namespace hardpoint {

namespace {

bool is_mirror(const Vec3& left, const Vec3& right) { return mirror(left) == right; }

// A direction that only spans a line (a strut axis, a spin axis, the rack) may be flipped.
bool is_mirror_line(const Vec3& left, const Vec3& right) {
  return is_mirror(left, right) || is_mirror(left, -right);
}

bool mirrors(const BodyPoint& left, const BodyPoint& right) {
  return left.body == right.body && is_mirror(left.p, right.p);
}

bool mirrors(const Constraint& left, const Constraint& right) {
  // The normals of a PointOnLine are any two normals of its line: they need not mirror.
  return left.kind == right.kind && mirrors(left.a, right.a) && mirrors(left.b, right.b) &&
         left.length == right.length && is_mirror_line(left.direction, right.direction) && left.steered == right.steered;
}

// A stage body's axis direction may be flipped (a bar axis runs the same way for both sides).
bool mirrors(const Stage& left, const Stage& right) {
  return left.kind == right.kind && left.body == right.body && is_mirror(left.pivot, right.pivot) &&
         is_mirror_line(left.axis, right.axis) && is_mirror(left.own, right.own) && mirrors(left.driver, right.driver) &&
         left.length == right.length;
}

}  // namespace

bool mirrors(const CornerModel& left, const CornerModel& right) {
  if (!left.type || left.type != right.type || left.side != -right.side) return false;
  for (std::size_t i = 0; i < kPointCount; ++i)
    if (!is_mirror(left.point[i], right.point[i])) return false;
  if (!is_mirror(left.wheel_centre, right.wheel_centre) || !is_mirror(left.spin_axis, right.spin_axis) ||
      left.wheel_radius != right.wheel_radius || left.tire_width != right.tire_width ||
      left.rim_diameter != right.rim_diameter)
    return false;
  if (!is_mirror(left.rack_direction * left.rack_per_steer_deg, -right.rack_direction * right.rack_per_steer_deg))
    return false;
  const Linkage &l = left.linkage, &r = right.linkage;
  if (l.bodies != r.bodies || l.constraints != r.constraints || l.rows != r.rows || l.ground_row != r.ground_row)
    return false;
  for (int i = 0; i < l.bodies; ++i)
    if (!is_mirror(l.reference[std::size_t(i)], r.reference[std::size_t(i)])) return false;
  for (int k = 0; k < l.constraints; ++k)
    if (!mirrors(l.constraint[std::size_t(k)], r.constraint[std::size_t(k)])) return false;
  if (left.stages != right.stages) return false;
  for (std::size_t k = 0; k < left.stages; ++k)
    if (!mirrors(left.stage[k], right.stage[k])) return false;
  return true;
}

CornerGeometry mirrored(const CornerGeometry& g) {
  CornerGeometry m = g;
  for (Vec3& p : m.point) p = mirror(p);
  for (Vec3* v : {&m.wheel_centre, &m.contact, &m.spin_axis, &m.body_up, &m.body_forward, &m.contact_rate,
                  &m.centre_rate, &m.bar_point_rate, &m.third_point_rate})
    *v = mirror(*v);
  // The rocker turns about the mirrored axis, the other way; the bar arms turn about the one
  // bar axis, which a mirror in y keeps.
  m.rocker_angle = -m.rocker_angle;
  m.rocker_rate = -m.rocker_rate;
  return m;
}

}  // namespace hardpoint
