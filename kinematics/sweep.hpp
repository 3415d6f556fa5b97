#pragma once
// Sweeps: one motion stepped over a range, the others held, every step solved from the
// previous one outward from the static position, every channel recorded.
#include <string>
#include <vector>

#include "kinematics/channels.hpp"

namespace hardpoint {

struct SweepSpec {
  Motion swept = Motion::Heave;
  double from = 0, to = 0, step = 1;  // inclusive range in the motion's unit
  MotionState held;                   // the other motions during the sweep (swept entry ignored)
  std::optional<Axis> roll_axis, pitch_axis;  // fixed axes; default: MotionAxes::defaults
  // Roll (pitch) about the instantaneous axis instead, recomputed at every step: the axis
  // through the front and rear kinematic roll centres (the left and right side-view pitch
  // centres), docs/conventions.md. Needs both axles; excludes a fixed axis for that motion.
  bool instant_roll = false, instant_pitch = false;
  void validate() const;              // throws std::invalid_argument naming the bad field
  std::size_t count() const;          // how many values
  double value(std::size_t i) const { return from + double(i) * step; }
  std::vector<double> values() const; // from, from + step, ..., up to to
  std::size_t static_step() const;    // index of the value nearest the static position
};

// A load on a wheel in the ground frame (ISO 8855), from the road on the tyre: a force and a
// moment at the contact patch, where the wheel is held to the upright about its spin axis (an
// outboard brake, every lateral and vertical load), and a force at the wheel centre, where it is
// not (traction through a driveshaft, an inboard brake). What it does: forces.hpp.
struct WheelLoad {
  Vec3 force = Vec3::Zero();         // N, at the contact patch
  Vec3 moment = Vec3::Zero();        // N m, about the contact patch
  Vec3 centre_force = Vec3::Zero();  // N, at the wheel centre
};

struct SweepOptions {
  SolverOptions solver;
  SolidAxleOptions solid_axle;  // a solid axle's solve (solid_axle.hpp)
  bool positions = false;        // add <POINT>_<corner>_x|y|z columns
  // Only these columns (CSV header names, e.g. "camber_fl", "roll_centre_z_front"); empty:
  // every column. Corners no selected column reads are not solved, and the toe rates of the
  // steering ratio are computed only for a selected steering_ratio_<axle>. An unknown name
  // throws std::invalid_argument from run_sweep.
  std::vector<std::string> columns;
  // Largest change of each motion that one solve is asked to make; bigger ones are split.
  MotionState max_increment{{10.0, 1.0, 1.0, 45.0}};
  int max_bisections = 8;        // halvings of a step that fails before giving up
  // Left/right symmetry (kinematics/symmetry.hpp): on an axle whose right corner mirrors its
  // left one exactly, solve only the left corner and mirror it, when the motion axes and held
  // motions are symmetric and, for roll and steer, the range is symmetric about the static
  // step, and no axis is instantaneous. The channels then equal the solved ones to the solver's
  // tolerance.
  bool mirror = true;
  // Instantaneous axes: a step is solved again about the axis through its own centres until
  // the axis moves less than this (mm, at the centres), at most instant_axis_iterations times.
  double instant_axis_tolerance = 1e-6;
  int instant_axis_iterations = 20;
  // A load per corner on the wheels at every step: with it the sweep also has the member-force
  // columns (force_<member>_<corner>, link_force_max_<corner>: docs/channels.md, "Forces"), and
  // no axle is mirrored (a load need not be symmetric).
  std::optional<std::array<WheelLoad, 4>> load;
  void validate() const;
};

struct SweepFailure {
  Motion motion{};
  double value = 0;     // the step that could not be assembled
  Corner corner{};
  SolveStatus status{};
  double residual = 0;  // mm, at the last iterate; for an axis, its last move
  // Unreachable: the body that could not follow (kRocker, kBarArm, kTBar: suspension.hpp) and
  // by how much its rod or drop link misses (mm, positive: too long; SolveReport::misfit), for
  // a T-bar the drop link of side `link` (zero at a dead point).
  int body = -1;
  double misfit = 0;
  Side link = Side::Left;
  // Roll or Pitch: the corners assembled, but that motion's instantaneous axis did not settle
  // (or a centre is at infinity); corner and status do not apply.
  std::optional<Motion> axis;
  // NotConverged: what holds the upright at the row furthest off at the last iterate (a link
  // "lower_front_link UPRI_LowFor-CHAS_LowFor", "the strut's top mount", "the tyre on the ground").
  std::string worst;
  // An axis that did not settle, in halved steps too: the input of the last (sub-)step at which
  // it settled, and that step's two centres' offsets (mm): the roll centres' y (front, rear),
  // the pitch centres' x (left, right). Where a centre runs off, the axis ends there.
  double settled = 0;
  std::array<double, 2> centres{};
  // The corner assembled but its members cannot carry the load (CornerForces::problem).
  std::string_view forces;
  // A solid axle that could not be moved there (solid_axle_problem: it binds, or cannot assemble).
  std::string solid_axle;
  std::string message() const;
};

struct SweepResult {
  ChannelLayout layout;
  std::size_t rows = 0;
  std::vector<double> values;         // rows x layout.columns.size(), row-major, by input
  std::vector<SweepFailure> failures; // at most one per direction from the start
  std::array<bool, 2> mirrored{};     // axles whose right corner was the left one mirrored
  bool complete() const { return failures.empty(); }
  double at(std::size_t row, std::size_t column) const {
    return values[row * layout.columns.size() + column];
  }
};

// Fills `out`, reusing its storage: an optimizer thread that keeps one SweepResult per
// evaluation allocates nothing once warmed up.
void run_sweep(const Model& model, const SweepSpec& spec, const SweepOptions& opt,
               SweepResult& out);
SweepResult run_sweep(const Model& model, const SweepSpec& spec, const SweepOptions& opt = {});

// The static position alone (all motions zero), in the layout of a heave sweep.
SweepResult static_position(const Model& model, const SweepOptions& opt = {});

// The car at one motion state, every corner solved from the static position as a sweep steps
// there (about the default axes): the poses in the body frame of `body`, each with its
// report (the solve's factors) and input, and each solid axle's (by axle; its input is
// ground_input(body)). What the forces read (forces.hpp, solid_axle_forces.hpp).
struct SolvedCar {
  MotionState state;
  BodyPose body;
  std::array<Pose, 4> pose;
  std::array<SolveReport, 4> report;
  std::array<CornerInput, 4> input;
  std::array<Pose, 2> solid_pose{};
  std::array<SolidAxleReport, 2> solid_report{};
  std::optional<SweepFailure> failure;  // the first corner that cannot be assembled (no motion, value)
};
SolvedCar solve_car(const Model& model, const MotionState& state, const SweepOptions& opt = {});

// The ground z = 0 seen from the body (`body` its pose), without steering.
CornerInput ground_input(const BodyPose& body);

}  // namespace hardpoint
