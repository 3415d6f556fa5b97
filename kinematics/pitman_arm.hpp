#pragma once
// Pitman-arm (recirculating-ball) steering, after Chrono's PitmanArm template: the steering box
// turns the Pitman arm about its chassis axis; the steering (centre) link hangs from the arm's
// end by a universal joint and from the idler arm's end by a ball joint, the idler arm turning
// about its own chassis axis; both tie rods' inner ends (each side's CHAS_TiePnt) are points of
// the steering link. One linkage for the axle, solved in closed form from the Pitman arm's angle
// before the corners: it moves both tie rods' inner ends, so both wheels steer through it and
// their Ackerman follows from its geometry.
#include <array>
#include <optional>
#include <string_view>

#include "kinematics/linkage.hpp"

namespace hardpoint {

// The steering block's points (docs/model.md, "Pitman-arm steering"): the axle's one linkage, in
// hardpoint coordinates, not mirrored. The axle's own points, not the corners' (kinematics/types.hpp).
enum class PitmanPoint { CHAS_PitAx1, CHAS_PitAx2, PITM_LnkPnt, CHAS_IdlAx1, CHAS_IdlAx2, IDLR_LnkPnt };
inline constexpr std::size_t kPitmanPointCount = 6;
inline constexpr std::array<std::string_view, kPitmanPointCount> kPitmanPointNames{
    "CHAS_PitAx1", "CHAS_PitAx2", "PITM_LnkPnt", "CHAS_IdlAx1", "CHAS_IdlAx2", "IDLR_LnkPnt"};
using PitmanPoints = std::array<Vec3, kPitmanPointCount>;
constexpr std::string_view pitman_point_name(PitmanPoint p) { return kPitmanPointNames[std::size_t(p)]; }

// The body a failure names when the steering linkage cannot be assembled (beside suspension.hpp's
// kRocker ... kTBar).
inline constexpr int kSteeringLink = kMaxBodies + kMaxStages + 1;

// Solver-ready (model.cpp builds and checks it).
struct PitmanArm {
  PitmanPoints point{};                            // at static
  Vec3 pitman_axis = Vec3::UnitZ(), idler_axis = Vec3::UnitZ();  // unit, ...Ax1 -> ...Ax2
  double link_length = 0;                          // PITM_LnkPnt-IDLR_LnkPnt
  // The universal joint's pin on the steering link, at static: normal to its other pin (on the
  // Pitman arm, along the arm's axis) and to the link. The two pins staying normal keeps the
  // link from spinning about its own line.
  Vec3 link_pin = Vec3::UnitX();
  const Vec3& operator[](PitmanPoint p) const { return point[std::size_t(p)]; }
};

// The linkage at one Pitman-arm angle: the steering link's pose (static coordinates to the body
// frame) and its velocity per rad of the arm's turn.
struct SteeringLink {
  RigidPose pose;
  double idler_angle = 0;                // rad from static, about idler_axis
  Vec3 joint = Vec3::Zero();             // PITM_LnkPnt, where the link is now
  Vec3 joint_rate = Vec3::Zero();        // its velocity, mm per rad
  Vec3 omega = Vec3::Zero();             // the link's angular velocity per rad of the arm
  // A link point given at static: how far it has moved, and its velocity per rad of the arm.
  Vec3 moved(const Vec3& p) const;
  Vec3 rate(const Vec3& p) const { return joint_rate + omega.cross(pose.apply(p) - joint); }
};

// The linkage at `angle` (rad from static, right-handed about pitman_axis): nullopt where the
// idler arm cannot reach the steering link, `misfit` then the link's length less the distance it
// would need (mm, rocker.hpp's link_misfit: positive too long).
std::optional<SteeringLink> solve_pitman_arm(const PitmanArm& p, double angle, double* misfit = nullptr);

}  // namespace hardpoint
