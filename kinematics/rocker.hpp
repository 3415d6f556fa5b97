#pragma once
// Bodies turned about a fixed chassis axis (A-arms, rockers, anti-roll-bar arms), solved in
// stages after the upright's Newton, each in closed form from one point of a body solved
// before it: the upright's Newton does not grow, nothing iterates, nothing is allocated.
#include <optional>
#include <span>

#include "kinematics/linkage.hpp"

namespace hardpoint {

struct Stage {
  enum class Kind {
    Follow,  // the body's point `own` is where `driver` is (an A-arm and its ball joint)
    Link,    // `own` stays `length` from `driver` (a rod to a rocker, a drop link to a bar arm)
  };
  Kind kind = Kind::Follow;
  int body = kMaxBodies;      // kMaxBodies + its slot in Pose::stage
  Vec3 pivot = Vec3::Zero();  // a point of the axis (chassis)
  Vec3 axis = Vec3::UnitX();  // unit; the angle is right-handed about it
  Vec3 own = Vec3::Zero();    // the body's point at static
  BodyPoint driver;           // on the upright or on a body of an earlier stage
  double length = 0;          // Link: the rod's length
};

// The angle (rad) that takes `own`, turned about the axis, to distance `length` from
// `target`. With q = own - pivot split into its axial part and e1 normal to the axis, e2 =
// axis x e1, d = pivot + axial part - target: |d + cos(t) e1 + sin(t) e2|^2 = length^2 is
// a cos t + b sin t = c with a = 2 d.e1, b = 2 d.e2, c = length^2 - |d|^2 - |e1|^2. Of its two
// roots the one nearest `previous`; nullopt if |c| > hypot(a, b) (the link cannot reach).
std::optional<double> link_angle(const Vec3& pivot, const Vec3& axis, const Vec3& own,
                                 const Vec3& target, double length, double previous);

// By how much (mm) the link misses where link_angle has no root: `length` less the largest
// distance from `target` that `own` turned about the axis comes to (positive: the link is too
// long at every angle), or less the least (negative: too short); 0 where it reaches. The
// distance squared is |d|^2 + |e1|^2 + a cos t + b sin t, between that sum -+ hypot(a, b).
double link_misfit(const Vec3& pivot, const Vec3& axis, const Vec3& own, const Vec3& target, double length);

// The first stage that could not be assembled, and its link's misfit (link_misfit).
struct StageFailure {
  std::size_t stage = 0;
  double misfit = 0;
};

// Sets every stage body's angle and pose from the bodies before it; the first stage that
// cannot be assembled (its link cannot reach), or nullopt.
std::optional<StageFailure> solve_stages(std::span<const Stage> stages, Pose& pose);

// Velocities of the corner's points per unit of the Newton bodies' generalised rate `rate`
// (6 per body, as point_velocity): each stage body turns at the rate its driver imposes.
class PointVelocities {
 public:
  PointVelocities(const Linkage& l, std::span<const Stage> stages, const Pose& pose, const VecN& rate);
  Vec3 operator()(const BodyPoint& p) const;
  double angle_rate(int body) const { return angle_rate_[std::size_t(body - kMaxBodies)]; }

 private:
  const Linkage& l_;
  const Pose& pose_;
  const VecN& rate_;
  std::array<const Stage*, kMaxStages> stage_{};
  std::array<double, kMaxStages> angle_rate_{};
};

}  // namespace hardpoint
