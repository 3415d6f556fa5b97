#pragma once
// The kinematics-and-compliance rig (docs/forces.md, "K&C rig"): the body clamped, each wheel on
// a pad that rises or pushes, the compliant corners (compliance.hpp) in equilibrium at every
// step. The standard events of a K&C machine, each as curves over its input and, at the design
// position, the gradients of the summary sheet (central differences over the first steps).
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/compliance.hpp"
#include "kinematics/registry.hpp"

namespace hardpoint {

enum class KcEvent { Bump, Roll, LateralInPhase, LateralOpposed, Braking, Traction, Aligning, Steering };
inline constexpr std::array<KcEvent, 8> kKcEvents{KcEvent::Bump,           KcEvent::Roll,    KcEvent::LateralInPhase,
                                                  KcEvent::LateralOpposed, KcEvent::Braking, KcEvent::Traction,
                                                  KcEvent::Aligning,       KcEvent::Steering};

struct KcOptions {
  double bump = 50, bump_step = 5;                      // mm of pad travel, both ways
  double roll = 3, roll_step = 0.5;                     // deg of body roll (pads in opposition)
  double lateral = 4000, lateral_step = 1000;           // N on each contact patch
  double longitudinal = 4000, longitudinal_step = 1000; // N on each contact patch or wheel centre
  double aligning = 200, aligning_step = 50;            // N m about each contact patch's vertical
  double steer = 180, steer_step = 15;                  // steering-wheel deg
  CompliantOptions compliant;
  // The events to run, by KcEvent (a study runs those its K&C channels read); the summary has
  // the gradients of these only, and an event left out has an empty curve.
  std::array<bool, kKcEvents.size()> events{true, true, true, true, true, true, true, true};
  void validate() const;  // throws std::invalid_argument naming the bad field
  // The same steps with every range one step: the summary alone (its central differences read
  // only the first step either side, solved from the design position as in the whole event).
  KcOptions summary_only() const;
};

// The event a gradient of the summary sheet (a kc_ channel of the registry) is read from.
KcEvent kc_event_of(ChannelId gradient);
std::string_view kc_event_name(KcEvent e);   // bump, roll, lateral_in_phase, ...
std::string_view kc_event_input(KcEvent e);  // its input column: pad_travel_mm, roll_deg, fy_N, ...

// One corner at one step, ground frame (= body frame: the body is clamped).
struct KcState {
  double toe = 0, camber = 0;          // deg, docs/channels.md
  Vec3 wheel_centre = Vec3::Zero();    // mm
  Vec3 contact = Vec3::Zero();         // mm, the contact patch (the tyre's lateral give not included)
  double pad_force = 0;                // N, the pad's push up on the tyre beyond the design load
};

struct KcCurve {
  KcEvent event = KcEvent::Bump;
  std::vector<double> input;                   // from -range to +range
  std::array<std::vector<KcState>, 4> corner;  // by corner, per input (empty: no such corner)
};

// A gradient of the summary sheet, per corner (scope Corner) or per axle (the first two values):
// its channel's name, unit and definition are the registry's (kc_lateral_steer, deg/kN, ...).
struct KcGradient {
  ChannelId channel{};
  std::string_view name, unit, definition;
  bool axle = false;
  std::array<double, 4> value{};
};

struct KcFailure {
  KcEvent event = KcEvent::Bump;
  double input = 0;
  Corner corner = Corner::FL;
  SolveStatus status = SolveStatus::NotConverged;  // the kinematic solve's, or NotConverged (compliant)
  std::string problem;
  std::string message() const;  // "lateral_in_phase fy_N 4000: corner fl: ..."
};

struct KcResult {
  std::vector<KcCurve> curves;      // every event, in kKcEvents order
  std::vector<KcGradient> summary;  // docs/forces.md lists them
  std::optional<KcFailure> failure; // the first step that could not be solved (the run stops)
  // A gradient column (ChannelLayout::make_kc) of a corner or an axle; throws std::logic_error
  // when its event was not run.
  double value(const Column& gradient) const;
};

// Every event on every axle of the model; an axle without spring_rate has no wheel or ride rate.
KcResult kc_rig(const Model& model, const KcOptions& opt = {});

}  // namespace hardpoint
