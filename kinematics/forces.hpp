#pragma once
// Member forces at a solved pose (docs/forces.md). A corner's one free motion, bump, is held by
// its spring: the spring's force is the loads' power along the bump rate over the spring's
// length rate (virtual work). The rocker, the bar arm and an A-arm carrying a rod or drop link
// are then balanced about their pivot axes in closed form, as the kinematics solves them
// (rocker.hpp), and what reaches the upright is balanced by the two-force members holding it
// with the solve's own Jacobian: J^T t = Q, t their tensions, one transposed solve with the
// kept factors (solver.hpp). Nothing is allocated.
#include <string_view>

#include "kinematics/solid_axle_forces.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint {

// A load case: a name and a load per corner (corners the model lacks are ignored).
struct LoadCase {
  std::string name;
  std::array<WheelLoad, 4> wheel{};
};

// A force and a moment on the upright in the corner's body frame: N at `point` (mm), N mm.
struct Wrench {
  Vec3 point = Vec3::Zero(), force = Vec3::Zero(), moment = Vec3::Zero();
};
// The wheel load on the upright at a solved pose (body: the vehicle body's pose), at the
// contact patch.
Wrench wheel_wrench(const CornerModel& m, const CornerInput& in, const Pose& pose, const BodyPose& body,
                    const WheelLoad& load);
// The same for a wheel (centre, spin axis and radius at static) on a body at pose `carrier`.
Wrench wheel_wrench(const RigidPose& carrier, const Vec3& wheel_centre, const Vec3& spin_axis, double radius,
                    const CornerInput& in, const BodyPose& body, const WheelLoad& load);

// The stage (rocker.hpp) that solves `body`, or nullptr.
const Stage* stage_of(const CornerModel& m, int body);

// The wrench's generalised force on the upright for the perturbation of perturbed(): its
// moment about the upright's reference point, then its force (the rows of J^T t).
VecN upright_load(const Linkage& l, const Pose& pose, const Wrench& w);

// What the anti-roll bar puts into a corner at the pose, from its twist (bar_loads()).
struct BarLoad {
  double torque = 0;               // U-bar: N mm from the tube on this side's arm, about its axis
  double tension = 0;              // T-bar: the drop link's tension, N
  Vec3 link_end = Vec3::Zero();    // T-bar: the drop link's upper end TBAR_LnkPnt, body frame
};

// A corner's two-force members and elements, found once from its model: which constraint row
// of the linkage each is, and the bodies a rod, drop link, spring and damper join.
struct CornerStatics {
  struct Member {
    std::string_view name;
    Point a = Point::CHAS_LowFor, b = Point::CHAS_LowFor;  // the outer (or lower) end, the inner
    BodyPoint pa, pb;
    int row = -1;  // the upright's constraint row it is, or -1 (rod, drop link, spring, damper)
  };
  FixedList<Member, kMaxMembers> members;
  int spring = -1, damper = -1, rod = -1, drop_link = -1;  // indices into members
  int top_mount_row = -1;  // MacPherson: the two rows holding the top mount on the strut axis
  // A pivot axis (semi-trailing arm): the 3 rows holding the arm at its first pivot, then the 2
  // holding its point at the second on the axis.
  int pivot_row = -1;
  std::array<bool, 2> arm_carries{};  // lower, upper A-arm carrying a rod or drop link
  bool torsion_bar = false;  // the spring is a torsion bar on the rocker axis: a torque, no member
  bool third_spring = false; // a third spring between the rockers ends at this rocker's ROCK_3rdPnt
  BodyPoint third_end;
};
// Of any layout: a sweep's failure names a linkage row by it (sweep.cpp), also where the forces
// refuse the layout.
CornerStatics corner_statics(const CornerModel& m);
// Empty if the member forces (and so the K&C rig) carry every element of the axle's layout,
// else why not, naming the axle: a third spring on a T-bar is not carried yet.
std::string forces_refusal(const AxleLayout& layout, Axle a);
// Throws ModelError with the first axle's forces_refusal, or for a third spring with a rate on an
// axle whose own springs have none (the two share the load by their rates): where the forces and
// the rig start (car_forces, a sweep's layout under a load, corner_compliance).
void require_forces(const Model& model);

// A third spring between the rockers on this corner: its other end (the other rocker's
// ROCK_3rdPnt, body frame) and its tension (N).
struct ThirdSpringLoad {
  Vec3 other_end = Vec3::Zero();
  double tension = 0;
};

struct MemberForce {
  std::string_view name;  // docs/forces.md lists them
  Point a = Point::CHAS_LowFor, b = Point::CHAS_LowFor;
  double force = 0;  // N, tension positive
  std::array<std::string_view, 2> ends{};  // a's and b's names, as the layout gives them
};
struct PickupForce {
  Point point = Point::CHAS_LowFor;
  Vec3 force = Vec3::Zero();  // N on the chassis, ground frame
  std::string_view name;      // the point's, as the layout gives it
};

struct CornerForces {
  FixedList<MemberForce, kMaxMembers> members;  // in the order of CornerStatics::members
  FixedList<PickupForce, 14> pickups;  // every chassis point that carries a load
  double bar_torque = 0;               // N m, U-bar: the tube on this side's arm
  // N m, a torsion-bar rocker: the bar's torque on the rocker about CHAS_RocAx1->CHAS_RocAx2,
  // flipped on the right as rocker_angle is (the chassis takes the opposite at the bar's anchor).
  double torsion_bar_torque = 0;
  // N, tension +: the axle's third spring between the rockers (the same in both corners).
  double third_spring = 0;
  // Along bump, the loads' power before the third spring (N per mm of bump), the spring's length
  // rate (a torsion bar's: the rocker's turn rate, rad/mm) and the third spring's length rate at
  // this corner's end: axle_forces shares the power between the springs by their rates.
  double bump_power = 0, spring_rate = 0, third_rate = 0;
  // N: the ground row's multiplier left by the solve, the part of the loads the spring does not
  // carry along bump; rounding only (tests read it).
  double unbalanced = 0;
  VecN row;  // the multiplier of each row of the upright's constraints (tensions, N)
  // Empty, or why the pose cannot carry the loads (a spring at a dead point: motion ratio 0).
  std::string_view problem;
  const MemberForce* member(std::string_view name) const;
  const PickupForce* pickup(Point p) const;
};

// `solved` is the converged report at `pose`; the load is on this corner's upright.
CornerForces corner_forces(const CornerModel& m, const CornerStatics& s, const CornerInput& in, const Pose& pose,
                           const BodyPose& body, const SolveReport& solved, const Wrench& load,
                           const BarLoad& bar = {}, const ThirdSpringLoad& third = {});

// The anti-roll bar's load on both corners of an axle (left, right) at their solved poses:
// a U-bar's tube torque from its twist, a T-bar's drop-link tensions from its twist with its
// heave free (solved from `tbar`, which it updates). nullopt: a T-bar that cannot be assembled.
std::optional<std::array<BarLoad, 2>> bar_loads(const Model& model, Axle a, const Pose& left, const Pose& right,
                                                TBarPose& tbar);

// Every corner's forces on a solved car (`car.failure` empty) under one load per corner, the
// bars' loads from their twist there, and a U-bar's bearings (CHAS_BarPnt, which corner_forces
// leaves out): the tube is one body in both, so each takes a share of both drop links' pulls.
// A corner whose pose cannot carry its load says why (CornerForces::problem), a T-bar that
// cannot be assembled on its axle's left corner.
std::array<CornerForces, 4> car_forces(const Model& model, const SolvedCar& car, const std::array<WheelLoad, 4>& loads);
// The same for one axle's corners (in `out`, by corner), from their poses, reports and inputs:
// what car_forces does per axle, and a sweep's force columns at each step.
void axle_forces(const Model& model, Axle a, const BodyPose& body, const std::array<Pose, 4>& pose,
                 const std::array<SolveReport, 4>& report, const std::array<CornerInput, 4>& input,
                 const std::array<WheelLoad, 4>& loads, std::array<CornerForces, 4>& out);

// A load case's forces at one pose (CornerForces of the corners the model has).
struct CaseForces {
  LoadCase load;
  std::array<CornerForces, 4> corner;
  std::array<std::optional<SolidAxleForces>, 2> solid;  // by axle: a solid axle's (solid_axle_forces.hpp)
};

}  // namespace hardpoint
