#pragma once
// The T-bar anti-roll bar: a shaft turning with its lever (the T) about a chassis pivot axis,
// the lever twisting against the shaft about the shaft's axis, and a drop link from each end
// of the lever to the left and the right corner. Shared by both sides, it is solved per axle
// once both corners are: two unknowns (the T's rotation about the pivot axis, the lever's
// twist) for the two drop links' lengths, by Newton on 2x2 fixed-size matrices.
#include <Eigen/Core>
#include <optional>

#include "kinematics/types.hpp"

namespace hardpoint {

struct CornerGeometry;
struct BodyPose;

// Body frame, at static.
struct TBar {
  Vec3 pivot = Vec3::Zero();       // CHAS_TbrPiv: on the pivot axis, the shaft's base
  Vec3 axis = Vec3::UnitY();       // unit, CHAS_TbrPiv -> CHAS_TbrAxs
  Vec3 junction = Vec3::UnitX();   // TBAR_Junc, where the lever is fixed to the shaft
  Vec3 shaft = Vec3::UnitX();      // unit, CHAS_TbrPiv -> TBAR_Junc
  std::array<Vec3, 2> end{};       // TBAR_LnkPnt, by side (left, right)
  std::array<double, 2> length{};  // the drop links, by side
  Point lower = Point::ROCK_BarPnt;  // the drop links' lower ends (on the `on:` body)
};

// Angles from static, rad: the T's rotation right-handed about `axis`, the lever's twist
// right-handed about `shaft` (the bar twist).
struct TBarPose {
  double heave = 0, twist = 0;
};

// Where the T carries a point given at static (the lever twisted, then the whole T turned).
Vec3 tbar_point(const TBar& t, const TBarPose& pose, const Vec3& p);

// The drop links' length errors (mm), by side, for link lower ends `lower` (body frame);
// with `jacobian`, their derivatives by (heave, twist).
Eigen::Vector2d tbar_residual(const TBar& t, const TBarPose& pose, const std::array<Vec3, 2>& lower,
                              Eigen::Matrix2d* jacobian = nullptr);

// Newton from `start` (the previous step's pose): nullopt if it does not converge to
// kTBarTolerance (a drop link cannot reach, or the T is at a dead point); `misfit` gets each
// drop link's length less the distance of its ends (mm, by side; positive: too long) at the
// iterate whose largest error was least, the nearest to assembled Newton came.
std::optional<TBarPose> solve_tbar(const TBar& t, const std::array<Vec3, 2>& lower, TBarPose start,
                                   Eigen::Vector2d* misfit = nullptr);
inline constexpr double kTBarTolerance = 1e-10;  // mm, on each drop link's length

// Solves the axle's T-bar from its two corners (ground frame, `body` the vehicle body's pose),
// from and into `pose`; sets the T's points in both geometries and their bar_angle/bar_rate so
// that the axle's bar_twist and bar_motion_ratio read the T-bar's twist. False if it cannot be
// assembled (`pose` unchanged, `misfit` as solve_tbar's; zero at a dead point).
bool solve_axle_tbar(const TBar& t, const BodyPose& body, TBarPose& pose, CornerGeometry& left,
                     CornerGeometry& right, Eigen::Vector2d& misfit);

}  // namespace hardpoint
