#pragma once
// A corner's linkage as data: moving rigid bodies (the upright first, then rockers, bar arms,
// ...) and constraints between their points and the chassis. Each constraint kind has its own
// residual rows and their Jacobian; the solver (solver.hpp) stacks them and runs Newton on
// matrices of a compile-time maximum size, so nothing is allocated per step.
#include <Eigen/Geometry>

#include "kinematics/types.hpp"

namespace hardpoint {

inline constexpr int kMaxBodies = 3;       // moving bodies of one corner
inline constexpr int kMaxUnknowns = 6 * kMaxBodies;
inline constexpr int kMaxConstraints = 12;
using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;
using MatN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;
// The same at the exact size of a linkage with `bodies` moving bodies (what Newton runs on).
template <int bodies> using VecB = Eigen::Matrix<double, 6 * bodies, 1>;
template <int bodies> using MatB = Eigen::Matrix<double, 6 * bodies, 6 * bodies>;

// Maps a body's static coordinates to the vehicle body frame: p -> R p + t.
struct RigidPose {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

// A point carried by a body, at its static position. Body kChassis is the vehicle body
// (the frame the corner is solved in); 0, 1, ... are the corner's moving bodies.
inline constexpr int kChassis = -1;
struct BodyPoint {
  int body = kChassis;
  Vec3 p = Vec3::Zero();
};

// What the vehicle body imposes on a corner, in the body frame: the ground plane n.x = offset
// and the steering: its gear's output `rack` (the rack's travel, mm, or the Pitman arm's angle,
// deg) and where that puts the steered tie rod's chassis end (model.hpp's steer()).
struct CornerInput {
  Vec3 ground_normal = Vec3::UnitZ();
  double ground_offset = 0;
  double rack = 0;
  Vec3 tie = Vec3::Zero();       // the steered tie rod's chassis end moved by this, mm
  Vec3 tie_rate = Vec3::Zero();  // d(tie)/d(rack)
  // Not finite where the steering linkage cannot be assembled at `rack`: then by how much its
  // link misses (mm, positive: too long; pitman_arm.hpp).
  double steering_misfit = 0;
  bool steered() const { return tie.allFinite(); }
};

struct Constraint {
  enum class Kind {
    Distance,     // |a - b| = length; b moves by the input's tie when `steered` (a steered tie rod)
    Coincident,   // a = b (a spherical joint; 3 rows)
    PointOnLine,  // a on the line through b along `direction`, carried by b's body (2 rows)
    Ground,       // the wheel on body a.body (centre a.p, spin axis direction, radius length)
                  // touches the ground with its lowest point
  };
  Kind kind = Kind::Distance;
  BodyPoint a, b;
  double length = 0;
  Vec3 direction = Vec3::Zero();  // unit: PointOnLine's line, Ground's spin axis
  bool steered = false;           // Distance: b is the steering's (CornerInput::tie)
  Vec3 normal1 = Vec3::Zero(), normal2 = Vec3::Zero();  // PointOnLine: unit, normal to the line
  int rows() const;
};

// Rotation about a chassis axis through p1 and p2: the body's p1 stays at p1 (3 rows) and its
// p2 stays on the axis (2 rows), leaving one degree of freedom.
std::array<Constraint, 2> rotation_about_axis(int body, const Vec3& p1, const Vec3& p2);
Constraint distance(BodyPoint a, BodyPoint b);  // length taken from the static positions
Constraint point_on_line(BodyPoint a, BodyPoint b, const Vec3& direction);

// The solver's view of a corner: bodies with the point each is turned about (its reference,
// e.g. the wheel centre), and the constraints; unknowns = 6 per body, one row per equation.
struct Linkage {
  int bodies = 0;
  std::array<Vec3, kMaxBodies> reference{};
  std::array<Constraint, kMaxConstraints> constraint{};
  int constraints = 0;
  int rows = 0;
  int ground_row = 0;  // the Ground constraint's row: d(residual)/d(ground offset) = -1 there
  int ground = -1;     // and its index in `constraint`
  void add(const Constraint& c);
  bool square() const { return rows == unknowns(); }
  int unknowns() const { return 6 * bodies; }
};

// Bodies kMaxBodies, kMaxBodies + 1, ... are not Newton's: each turns about a chassis axis and
// is solved after it, in closed form (stages, rocker.hpp).
inline constexpr int kMaxStages = 4;

// The poses of a corner's moving bodies, and each stage body's angle about its axis.
struct Pose {
  std::array<RigidPose, kMaxBodies> body{};
  std::array<RigidPose, kMaxStages> stage{};
  std::array<double, kMaxStages> angle{};  // rad from static
  const RigidPose& upright() const { return body[0]; }
  const RigidPose& of(int b) const { return b < kMaxBodies ? body[std::size_t(b)] : stage[std::size_t(b - kMaxBodies)]; }
  Vec3 apply(const BodyPoint& p) const { return p.body == kChassis ? p.p : of(p.body).apply(p.p); }
};

// Stacked residuals (mm); with `jacobian`, also d(residual)/d(delta) for the perturbation of
// perturbed(): per body a rotation about its current reference point, then a translation.
// Instantiated for VecN/MatN and for VecB/MatB of 1, 2 and 3 bodies.
template <class Vec, class Mat>
void linkage_residual(const Linkage& l, const CornerInput& in, const Pose& pose, Vec& f, Mat* jacobian);
// The Ground constraint's row of linkage_residual alone: after a move of the ground only, the
// only row that changed.
double ground_residual(const Linkage& l, const CornerInput& in, const Pose& pose);
// d(residual)/d(in.rack): the rows of the steered tie rods (the rate of a pose with the
// steering is -J^-1 of it, as the bump rate is J^-1 e_ground).
VecN rack_derivative(const Linkage& l, const CornerInput& in, const Pose& pose);
template <class Vec>  // VecN or VecB
void perturb(const Linkage& l, Pose& pose, const Vec& delta);  // in place
Pose perturbed(const Linkage& l, const Pose& pose, const VecN& delta);

// Velocity of a point per unit of the generalised rate `rate` (6 per body, as delta).
Vec3 point_velocity(const Linkage& l, const Pose& pose, const VecN& rate, const BodyPoint& p);

}  // namespace hardpoint
