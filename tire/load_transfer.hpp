// Steady-state tire loads in a corner (thesis 5.3, eq. 32-39, after Milliken): downforce,
// axle loads, the total lateral transfer over the mean track, split between the axles by an
// imposed LLTD; optionally a longitudinal transfer for braking or accelerating in the corner.
// The mass term is m*g in the axle loads and in the transfer, which is what reproduces the
// thesis's Table 14 (eq. 33-36 as printed add the downforce twice; see docs/tire.md).
#pragma once

#include <array>

namespace hardpoint::tire {

struct Vehicle {
  double mass = 0;                 // kg
  double front_mass_fraction = 0;  // share of the static weight on the front axle, 0..1
  double cg_height = 0;            // mm
  double track_front = 0;          // mm, between the contact patches
  double track_rear = 0;           // mm
  double wheelbase = 0;            // mm; used only for a longitudinal acceleration
};

struct Manoeuvre {
  double speed = 0;            // km/h
  double lateral_g = 0;        // G; positive toward +Y (left): a left-hand turn
  double longitudinal_g = 0;   // G; positive accelerating, negative braking
  double cla = 0;              // m^2, downforce coefficient times reference area
  double downforce_front = 0;  // share of the downforce on the front axle, 0..1
  double air_density = 0;      // kg/m^3
  double lltd_front = 0;       // share of the lateral transfer on the front axle, 0..1
  double g = 9.81;             // m/s^2
  double vertical_g = 1;       // G on the weight (a bump: 3), not on the transfers
};

struct Loads {
  double downforce = 0;                          // N (eq. 32)
  double front_axle = 0, rear_axle = 0;          // N, weight plus downforce (eq. 34-35)
  double longitudinal_transfer = 0;              // N, from the front axle to the rear
  double lateral_transfer = 0;                   // N, total, from the left tires to the right (eq. 36)
  double front_transfer = 0, rear_transfer = 0;  // N (eq. 38-39)
  std::array<double, 4> tire{};                  // N, fl fr rl rr
};

// Throws std::invalid_argument for an input out of range (the message names it) and
// std::domain_error when a tire load comes out negative: the wheel would lift, and this
// estimate no longer applies.
Loads steady_state_loads(const Vehicle& vehicle, const Manoeuvre& manoeuvre);

// The tyres' forces from the road in the ground frame (ISO 8855), N, fl fr rl rr: Fz the loads;
// Fy the lateral acceleration's mass m a_y shared in proportion to them (every tyre at the same
// friction use); Fx the longitudinal one, m a_x, split between the axles by `front_share` (the
// braking or the driving share) and between an axle's tyres in proportion to their loads.
struct TireForces {
  std::array<double, 4> fx{}, fy{}, fz{};
};
TireForces steady_state_forces(const Vehicle& vehicle, const Manoeuvre& manoeuvre, const Loads& loads,
                               double front_share);

}  // namespace hardpoint::tire
