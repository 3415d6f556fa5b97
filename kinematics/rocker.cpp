#include "kinematics/rocker.hpp"

#include <algorithm>
#include <cmath>

namespace hardpoint {

namespace {

// The value of t + 2 pi k nearest `previous`.
double nearest_turn(double t, double previous) {
  return t + 2 * kPi * std::round((previous - t) / (2 * kPi));
}

// A body turned by `angle` about the axis through `pivot`.
RigidPose turned(const Vec3& pivot, const Vec3& axis, double angle) {
  RigidPose p;
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
  p.translation = pivot - p.rotation * pivot;
  return p;
}

// Relative slack allowed in |c| <= hypot(a, b): rounding at a link's static (exact) length.
constexpr double kReachSlack = 1e-12;

// a cos t + b sin t = c of link_angle, r = hypot(a, b), and |d|^2 + |e1|^2 (= length^2 - c).
struct LinkCircle {
  double a, b, c, r, mean;
  LinkCircle(const Vec3& pivot, const Vec3& axis, const Vec3& own, const Vec3& target, double length) {
    const Vec3 q = own - pivot;
    const Vec3 axial = q.dot(axis) * axis;
    const Vec3 e1 = q - axial, e2 = axis.cross(e1);
    const Vec3 d = pivot + axial - target;
    a = 2 * d.dot(e1), b = 2 * d.dot(e2);
    mean = d.squaredNorm() + e1.squaredNorm();
    c = length * length - d.squaredNorm() - e1.squaredNorm();  // not length^2 - mean: link_angle's rounding as it was
    r = std::sqrt(a * a + b * b);  // mm^2-sized: std::hypot's overflow care costs, buys nothing
  }
  bool reaches() const { return r > 0 && std::abs(c) <= r * (1 + kReachSlack); }
};

}  // namespace

std::optional<double> link_angle(const Vec3& pivot, const Vec3& axis, const Vec3& own,
                                 const Vec3& target, double length, double previous) {
  const LinkCircle k(pivot, axis, own, target, length);
  if (!k.reaches()) return std::nullopt;
  const double a = k.a, b = k.b, c = k.c, r = k.r;
  const double base = std::atan2(b, a), half = std::acos(std::clamp(c / r, -1.0, 1.0));
  const double t1 = nearest_turn(base + half, previous), t2 = nearest_turn(base - half, previous);
  return std::abs(t1 - previous) <= std::abs(t2 - previous) ? t1 : t2;
}

double link_misfit(const Vec3& pivot, const Vec3& axis, const Vec3& own, const Vec3& target, double length) {
  const LinkCircle k(pivot, axis, own, target, length);
  if (k.reaches()) return 0;
  return length - std::sqrt(std::max(0.0, k.c > 0 ? k.mean + k.r : k.mean - k.r));
}

std::optional<StageFailure> solve_stages(std::span<const Stage> stages, Pose& pose) {
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const Stage& s = stages[i];
    const std::size_t slot = std::size_t(s.body - kMaxBodies);
    const Vec3 target = pose.apply(s.driver);
    double angle = 0;
    if (s.kind == Stage::Kind::Follow) {
      // The angle between the static and the current point, both seen along the axis.
      const Vec3 r0 = s.own - s.pivot, r = target - s.pivot;
      const Vec3 p0 = r0 - r0.dot(s.axis) * s.axis, p = r - r.dot(s.axis) * s.axis;
      angle = nearest_turn(std::atan2(s.axis.dot(p0.cross(p)), p0.dot(p)), pose.angle[slot]);
    } else {
      const std::optional<double> t = link_angle(s.pivot, s.axis, s.own, target, s.length, pose.angle[slot]);
      if (!t) return StageFailure{i, link_misfit(s.pivot, s.axis, s.own, target, s.length)};
      angle = *t;
    }
    pose.angle[slot] = angle;
    pose.stage[slot] = turned(s.pivot, s.axis, angle);
  }
  return std::nullopt;
}

PointVelocities::PointVelocities(const Linkage& l, std::span<const Stage> stages, const Pose& pose,
                                 const VecN& rate)
    : l_(l), pose_(pose), rate_(rate) {
  for (const Stage& s : stages) {
    const std::size_t slot = std::size_t(s.body - kMaxBodies);
    const Vec3 target = pose.apply(s.driver), v = (*this)(s.driver);
    if (s.kind == Stage::Kind::Follow) {
      // The driver moves on the circle about the axis: v = w (axis x r).
      const Vec3 t = s.axis.cross(target - s.pivot);
      angle_rate_[slot] = t.dot(v) / t.squaredNorm();
    } else {
      // The link's length is kept: (Q - R).(w axis x (Q - pivot) - v) = 0.
      const Vec3 q = pose.apply({s.body, s.own});
      const Vec3 d = q - target;
      angle_rate_[slot] = d.dot(v) / d.dot(s.axis.cross(q - s.pivot));
    }
    stage_[slot] = &s;
  }
}

Vec3 PointVelocities::operator()(const BodyPoint& p) const {
  if (p.body < kMaxBodies) return point_velocity(l_, pose_, rate_, p);
  const std::size_t slot = std::size_t(p.body - kMaxBodies);
  const Stage& s = *stage_[slot];
  return angle_rate_[slot] * s.axis.cross(pose_.apply(p) - s.pivot);
}

}  // namespace hardpoint
