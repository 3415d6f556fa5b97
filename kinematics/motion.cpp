#include "kinematics/motion.hpp"

#include <fmt/format.h>

namespace hardpoint {

std::string_view motion_name(Motion m) {
  constexpr std::array<std::string_view, 4> n{"heave", "roll", "pitch", "steer"};
  return n[int(m)];
}
std::string_view motion_column(Motion m) {
  constexpr std::array<std::string_view, 4> n{"heave_mm", "roll_deg", "pitch_deg", "steer_deg"};
  return n[int(m)];
}
std::optional<Motion> motion_from_name(std::string_view name) {
  for (Motion m : kMotions)
    if (motion_name(m) == name) return m;
  return std::nullopt;
}
std::string motion_step_name(Motion m, double value) {
  return fmt::format("{} {:+g} {}", motion_name(m), value, m == Motion::Heave ? "mm" : "deg");
}

MotionAxes MotionAxes::defaults(const Model& model) {
  MotionAxes a;
  a.pitch.point = Vec3(model.cg().x(), 0, 0);
  return a;
}

BodyPose operator*(const BodyPose& after, const BodyPose& before) {
  return {after.rotation * before.rotation, after.rotation * before.translation + after.translation};
}

BodyPose rotation_about(const Axis& axis, double degrees) {
  BodyPose p;
  // No turn is the identity whatever the axis: a static step's axis may not be known yet.
  if (degrees == 0) return p;
  p.rotation = Eigen::AngleAxisd(rad(degrees), axis.direction.normalized()).toRotationMatrix();
  p.translation = axis.point - p.rotation * axis.point;
  return p;
}

Axis transformed(const BodyPose& p, const Axis& axis) {
  return {p.to_ground(axis.point), p.rotation * axis.direction};
}

BodyPose MotionAxes::roll_rotation(double roll) const {
  const BodyPose r = rotation_about(this->roll, roll - roll_from);
  return roll_base ? r * *roll_base : r;
}

BodyPose MotionAxes::pitch_rotation(double pitch) const {
  const BodyPose r = rotation_about(this->pitch, pitch - pitch_from);
  return pitch_base ? r * *pitch_base : r;
}

BodyPose body_pose(const MotionState& s, const MotionAxes& axes) {
  BodyPose p = axes.pitch_rotation(s[Motion::Pitch]) * axes.roll_rotation(s[Motion::Roll]);
  p.translation += Vec3(0, 0, s[Motion::Heave]);
  return p;
}

}  // namespace hardpoint
