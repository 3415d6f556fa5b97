#pragma once
// Member forces of a solid axle at a solved pose (docs/forces.md, "Solid axles"). The springs
// hold the axle's two free motions (each wheel's rise): by virtual work the loads' power along
// each wheel's rate equals the springs' tensions times their length rates, a 2 x 2 solve. The
// links and the Watt's bar's pivot then balance the rest with the solve's own Jacobian,
// J^T lambda = Q; redundant links (a parallel four-link with a lateral locator) share the load
// as equally compliant links would: the least-norm tensions, through the same KKT matrix as the
// solver's step. Nothing is allocated.
#include <optional>
#include <string>
#include <string_view>

#include "kinematics/sweep.hpp"

namespace hardpoint {

// Where a solid axle's member or point is: its side's corner (rl, rr) when it is given per side,
// the axle (rear) when it is one across the car.
std::string_view axle_place(Axle a, std::optional<Side> side);

struct AxleMemberForce {
  std::string_view name;   // lower_link, upper_link, panhard_rod, watt_upper_link, watt_lower_link, spring
  std::string_view where;  // axle_place()
  AxlePoint a = AxlePoint::AXLE_LowLnk, b = AxlePoint::CHAS_LowLnk;  // the axle (or Watt's bar) end, the chassis end
  double force = 0;        // N, tension positive
};
struct AxlePickupForce {
  AxlePoint point = AxlePoint::CHAS_LowLnk;
  std::string_view where;
  Vec3 force = Vec3::Zero();  // N on the chassis, ground frame
};

struct SolidAxleForces {
  // The links in SolidAxleModel::links order, then the springs (left, right).
  FixedList<AxleMemberForce, kMaxAxleMembers> members;
  FixedList<AxlePickupForce, 8> pickups;  // each link's and spring's chassis end
  Vec3 watt_pivot = Vec3::Zero();  // N: the Watt's centre bar's force on the axle at AXLE_WatPiv, ground frame
  // N: the ground rows' multipliers (left, right), the part of the loads the springs do not
  // carry along the wheels' rates; rounding only (tests read it).
  std::array<double, 2> unbalanced{};
  VecN row;             // every row's multiplier (links, Watt's pivot, ground), N
  std::string problem;  // empty, or why the pose cannot carry the loads
  const AxleMemberForce* member(std::string_view name, std::string_view where) const;
};

// The forces of the axle at its solved `pose` (`in` the ground the body sees, `body` its pose)
// under the loads on its wheels (left, right; ground frame, as a corner's).
SolidAxleForces solid_axle_forces(const SolidAxleModel& m, const CornerInput& in, const Pose& pose,
                                  const BodyPose& body, const std::array<WheelLoad, 2>& loads);
// The same on a solved car (SolvedCar::solid_pose), the loads by corner.
SolidAxleForces solid_axle_forces(const Model& model, Axle a, const SolvedCar& car, const std::array<WheelLoad, 4>& loads);

// The rows' multipliers of J^T lambda = q at a pose whose Jacobian is j: exact with no redundant
// row, else the links' least-norm tensions with the hard rows exact (solid_axle.cpp, beside the
// step that factors the same matrix).
VecN solid_axle_multipliers(const SolidAxleModel& m, const MatN& j, const VecN& q);

}  // namespace hardpoint
