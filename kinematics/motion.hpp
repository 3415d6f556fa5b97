#pragma once
// Body motions (thesis 3.5) and where they put the body relative to the ground.
#include <Eigen/Geometry>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/model.hpp"

namespace hardpoint {

enum class Motion { Heave = 0, Roll = 1, Pitch = 2, Steer = 3 };
inline constexpr std::array<Motion, 4> kMotions{Motion::Heave, Motion::Roll, Motion::Pitch,
                                                Motion::Steer};
std::string_view motion_name(Motion m);       // heave roll pitch steer
std::string_view motion_column(Motion m);     // heave_mm roll_deg pitch_deg steer_deg
std::optional<Motion> motion_from_name(std::string_view name);
// A step of a sweep as messages and infeasible.csv name it: "heave -6 mm", "steer +230 deg".
std::string motion_step_name(Motion m, double value);

// heave: body up, mm (rebound). roll: deg, ISO 8855 positive = right side down. pitch: deg,
// positive = front down. steer: steering-wheel deg, positive turns the car left.
struct MotionState {
  std::array<double, 4> value{};
  double& operator[](Motion m) { return value[int(m)]; }
  double operator[](Motion m) const { return value[int(m)]; }
};

// Body frame -> ground frame: x_ground = rotation * x_body + translation.
struct BodyPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 to_ground(const Vec3& p) const { return rotation * p + translation; }
  BodyPose inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }
};
BodyPose operator*(const BodyPose& after, const BodyPose& before);  // `before`, then `after`
BodyPose rotation_about(const Axis& axis, double degrees);
Axis transformed(const BodyPose& p, const Axis& axis);  // the axis moved by p

// Axes the body rotates about. Defaults: roll about the x axis on the ground at y = 0;
// pitch about a lateral axis on the ground under the centre of gravity. A rotation at angle a
// is rotation_about(axis, a - from), made after `base` when there is one: a sweep about the
// instantaneous axes (sweep.hpp) moves on `from` and `base` step by step.
struct MotionAxes {
  Axis roll{Vec3::Zero(), Vec3::UnitX()};
  Axis pitch{Vec3::Zero(), Vec3::UnitY()};
  double roll_from = 0, pitch_from = 0;
  std::optional<BodyPose> roll_base, pitch_base;
  static MotionAxes defaults(const Model& model);
  BodyPose roll_rotation(double roll) const;
  BodyPose pitch_rotation(double pitch) const;
};

// Composed as roll first, then pitch, then heave.
BodyPose body_pose(const MotionState& s, const MotionAxes& axes);

}  // namespace hardpoint
