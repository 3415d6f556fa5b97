#pragma once
// The vehicle as the engineer describes it (ModelSpec) and the immutable, solver-ready model
// derived from it once (Model). A Model is shared read-only by every thread; all per-solve
// state lives in the caller's workspace (see sweep.hpp).
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/errors.hpp"
#include "kinematics/packaging.hpp"
#include "kinematics/pitman_arm.hpp"
#include "kinematics/rocker.hpp"
#include "kinematics/suspension.hpp"
#include "kinematics/tbar.hpp"

namespace hardpoint {

// Wheel placement from the parameters engineers use (thesis 3.5); lengths in mm, angles deg.
struct WheelSpec {
  double half_track = 0;           // centreline to the static contact patch, along y
  double longitudinal_offset = 0;  // x of the static contact patch
  double lateral_offset = 0;       // added to half_track (hardpoints not measured from y = 0)
  double vertical_offset = 0;      // z of the static contact patch in hardpoint coordinates
  double static_camber = 0;        // positive: top of the wheel leans outward
  double static_toe = 0;           // positive: toe-in
  double rim_diameter = 0;
  double tire_diameter = 0;
  double tire_width = 0;
  double rim_width = 0;   // packaging only (kinematics/packaging.hpp); 0: not given
  double rim_offset = 0;  // the mounting face outboard of the rim's centre plane (ET), packaging only
};

struct SteeringSpec {
  enum class Type { Fixed, Rack, PitmanArm };
  Type type = Type::Fixed;  // Fixed: the tie rod is a toe link to a fixed chassis point
  double c_factor = 0;      // Rack: mm of rack travel per pinion (steering-wheel) revolution
  // PitmanArm: steering-wheel deg per Pitman-arm deg (the box's ratio; 1: the steering input is
  // the arm's angle), and the linkage's points (pitman_arm.hpp), hardpoint coordinates.
  double box_ratio = 1;
  PitmanPoints points{};
};

// Compliance of an axle (docs/model.md, "Compliance"; kinematics/compliance.hpp). Without it
// every link and the tyre are rigid, as the kinematics takes them.
struct BushingSpec {
  std::string point;  // a link's end, by name (kinematics/compliance.hpp bushing_points)
  // N/mm along the bushing's own x, y, z; infinite: rigid along that axis.
  Vec3 stiffness = Vec3::Constant(std::numeric_limits<double>::infinity());
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: its x, y, z in hardpoint coordinates
  // N m/deg about them (0: free); an A-arm's pivot bushing resists the arm's turn about its axis.
  Vec3 rotational = Vec3::Zero();
};
struct TireStiffness {
  double vertical = std::numeric_limits<double>::infinity();  // N/mm, at the contact patch
  double lateral = std::numeric_limits<double>::infinity();   // N/mm, the patch against the wheel
};

struct SolidAxleSpec;   // solid_axle.hpp
struct SolidAxleModel;

struct AxleSpec {
  SuspensionType type = SuspensionType::DoubleWishbone;  // which points and constraints
  ActuationSpec actuation;                // direct (the type's coil-over) or a rod and rocker
  BarSpec bar;                            // anti-roll bar, if any
  ThirdSpringSpec third_spring;           // between the rockers, if any
  Hardpoints left;                        // the left side (the layout's points, by name); the right mirrors it...
  std::optional<Hardpoints> right;        // ...unless given explicitly (asymmetric car)
  WheelSpec wheel_left;
  std::optional<WheelSpec> wheel_right;
  SteeringSpec steering;
  // Rate of the spring element (its force per mm of its own travel), N/mm, positive; without
  // it the axle has no wheel-rate and roll-stiffness channels (docs/channels.md).
  std::optional<double> spring_rate;
  // With actuation.torsion_bar: the torsion bar's rate, N m per deg of twist (for the same channels).
  std::optional<double> torsion_bar_rate;
  bool has_rates() const { return spring_rate || torsion_bar_rate || third_spring.rate; }
  std::vector<BushingSpec> bushings;  // the left side's; the right mirrors them (y -> -y)
  TireStiffness tire;
  // type: solid_axle: the axle is one body with both wheels (solid_axle.hpp), its own points and
  // wheel there; the corner fields above are not used and build_model builds no corners for it.
  std::shared_ptr<const SolidAxleSpec> solid_axle;

  Hardpoints hardpoints(Side s) const;  // the right side is the mirrored left unless given
  AxleLayout layout() const { return axle_layout(type, actuation, bar, third_spring.kind()); }  // its points, checks, links
  const WheelSpec& wheel(Side s) const;
};

struct VehicleSpec {
  double mass = 0;                   // kg
  double front_mass_fraction = 0.5;  // share of the static weight on the front axle
  double cg_height = 0;              // mm above the ground
  double brake_front_fraction = 0.6; // share of braking torque on the front axle (eq. 9, 11)
  double drive_front_fraction = 0;   // share of driving torque on the front axle (eq. 10, 12)
  double wheelbase = 0;  // mm; needed by a model with one axle only (else from the contact patches)
};

struct ModelSpec {
  std::string name;
  VehicleSpec vehicle;
  std::array<AxleSpec, 2> axles;
  std::array<bool, 2> present{true, true};  // a single-axle model has one of them only
  PackagingSpec packaging;                  // the wheel and the links as solids (packaging.hpp)
  bool has(Axle a) const { return present[int(a)]; }
  AxleSpec& axle(Axle a) { return axles[int(a)]; }
  const AxleSpec& axle(Axle a) const { return axles[int(a)]; }
};

// The range a physical car can have, for the values no geometric check bounds (docs/model.md).
struct PhysicalRange {
  double lo, hi;
  const char* unit;
};
inline constexpr PhysicalRange kMassRange{50, 50000, "kg"}, kCgHeightRange{50, 3000, "mm"},
    kCFactorRange{10, 500, "mm per steering-wheel revolution"},
    kBoxRatioRange{1, 50, "steering-wheel deg per Pitman-arm deg"},
    kPointReach{0, 5000, "mm from the corner's wheel centre"};  // every hardpoint of a corner

// A model that cannot be built; the message names the axle, side and field.
struct ModelError : InputError {
  using InputError::InputError;
};

// One corner ready for the solver. Upright points are stored at their static position: the
// upright's pose maps static coordinates to the body frame (identity at static).
struct CornerModel {
  Corner corner{};
  double side = 1;  // +1 left, -1 right
  const SuspensionTypeInfo* type = nullptr;
  AxleLayout layout;  // the axle's points (type, actuation, bar), each with its body
  // The type's points at static (chassis points in the body frame, the others at their
  // static position); a body's pose maps these to its current position.
  CornerPoints point;
  Vec3 wheel_centre, spin_axis;  // at static; spin_axis: unit, outward
  double wheel_radius = 0;
  // Rack travel (mm) moves CHAS_TiePnt along rack_direction; zero for a fixed toe link and a
  // Pitman arm, whose steering link carries CHAS_TiePnt instead (the axle's one linkage: both
  // corners hold it).
  Vec3 rack_direction = Vec3::Zero();
  std::optional<PitmanArm> pitman;
  // The steering gear's output (rack mm, Pitman-arm deg) per steering-wheel deg, signed so that
  // positive steering turns the wheels left.
  double rack_per_steer_deg = 0;
  double tire_width = 0, rim_diameter = 0;
  // The solver's bodies and constraints: body 0 is the upright, turned about the wheel centre.
  Linkage linkage;
  // Bodies solved after Newton, in this order (rocker.hpp): the A-arms a rod or drop link is
  // on, the rocker, the bar arm (turned about the bar axis through both CHAS_BarPnt).
  std::array<Stage, kMaxStages> stage{};
  std::size_t stages = 0;
  std::span<const Stage> stage_list() const { return {stage.data(), stages}; }
  const Vec3& operator[](Point p) const { return at(point, p); }
  BodyPoint body_point(Point p) const { return {layout.body(p), at(point, p)}; }
};

// Coordinates are shifted so that the ground is z = 0 (see WheelSpec::vertical_offset).
struct Model {
  ModelSpec spec;
  std::array<CornerModel, 4> corners;
  std::array<std::optional<TBar>, 2> tbars;  // per axle with a T-bar (solved after both corners)
  const CornerModel& corner(Corner c) const { return corners[int(c)]; }
  const TBar* tbar(Axle a) const { return tbars[int(a)] ? &*tbars[int(a)] : nullptr; }
  // A solid axle is no pair of corners: spec.present is false for it (has() and every corner
  // loop pass it by) and the sweep solves it as one body beside the corners.
  std::array<std::shared_ptr<const SolidAxleModel>, 2> solid_axles;
  const SolidAxleModel* solid_axle(Axle a) const { return solid_axles[int(a)].get(); }
  const VehicleSpec& vehicle() const { return spec.vehicle; }
  bool has(Axle a) const { return spec.has(a); }
  bool has_rack(Axle a) const { return has(a) && spec.axle(a).steering.type == SteeringSpec::Type::Rack; }
  bool has_pitman_arm(Axle a) const { return has(a) && spec.axle(a).steering.type == SteeringSpec::Type::PitmanArm; }
  bool has_steering(Axle a) const { return has_rack(a) || has_pitman_arm(a); }
  double track(Axle a) const;   // static, between contact patches, mm
  // Static, front to rear contact patches (mean of the sides), mm; vehicle.wheelbase for a
  // single-axle model.
  double wheelbase() const;
  Vec3 cg() const;              // static centre of gravity, on the centreline
  // Per axle with a third spring on its T-bar: TBAR_3rdPnt and CHAS_3rdPnt, body frame, static.
  std::array<std::array<Vec3, 2>, 2> tbar_third_spring{};
  double third_spring_length(Axle a) const;  // static, between its ends, mm
};

// A wheel from its spec on one side, the ground at z = 0 (thesis 3.5): its centre, its spin axis
// (unit, outward) and its radius; a spec no wheel has throws ModelError prefixed with `where`.
struct WheelPlacement {
  Vec3 centre, spin_axis;
  double radius = 0;
};
WheelPlacement place_wheel(const WheelSpec& w, Side side, std::string_view where);

// Derives the solver model; throws ModelError for an inconsistent or degenerate description.
Model build_model(const ModelSpec& spec);

// Sets the input's steering at `steer` (steering-wheel deg): the gear's output, where it puts the
// tie rod's chassis end and that end's rate; where a Pitman arm's linkage cannot be assembled
// the tie is not finite (CornerInput::steered()).
void steer(const CornerModel& m, double steer, CornerInput& in);

}  // namespace hardpoint
