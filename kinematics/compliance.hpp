#pragma once
// The compliant corner (docs/forces.md, "Compliance"): the quasi-static equilibrium of a corner
// whose links end in bushings, whose tyre gives way on the ground and whose spring and anti-roll
// bar (and the A-arms' pivot bushings in torsion) hold it, under a load on the wheel. Loads and deflections are increments on the design
// position, where every element sits at its own length carrying nothing more.
//
// Each constraint row of the linkage (a link's length, the strut's top mount, the tyre on the
// ground) gives way by its compliance: f(x) = C t, t the rows' forces (tensions; the ground
// row's is the tyre's, negative pressing) and C the bushings' compliance mapped onto the rows
// (C_kl = e_k . K^-1 e_l over a bushing at the ends of rows k and l, e their directions at the
// design position) and the tyre's 1/k on the ground row. The rows' forces balance the wheel
// load and the elements: J(x)^T t = Q(x) - dV/dx, V the spring's, the bar's and the arms'
// pivot bushings' elastic energy (an arm's turn about its pivot axis follows its ball joint; a
// T-bar's twist follows both drop links' lower ends, the other side's held).
// Newton on (x, t) together: J analytic, the second-order block (J's change times t, the load's
// and the elements' change with the pose) from forward differences; fixed-size matrices. With
// every C zero (no bushing, a rigid tyre) the kinematic pose is the solution, left untouched.
#include <vector>

#include "kinematics/forces.hpp"

namespace hardpoint {

// The points a bushing may sit at: the ends of the links holding the upright, a strut's top
// mount, a semi-trailing arm's two pivots (the rows of the upright's linkage).
std::vector<Point> bushing_points(const AxleLayout& layout);
// An arm's chassis pivot, whose bushing's rotational stiffness resists the arm's turn: an
// A-arm's (about its pivot axis), a semi-trailing arm's (about every axis); a five-link's links
// end in ball joints: none.
bool arm_pivot(const AxleLayout& layout, Point p);

// A corner's compliance, derived once from its model.
struct CornerCompliance {
  MatN rows;                // C, mm/N, rows x rows
  bool rigid = true;        // C is zero: the kinematic pose
  double spring = 0;        // N/mm along the spring element (with a top mount's axial give); 0: none
  double spring_length = 0; // mm, at the design position
  double torsion_bar = 0;   // N mm per rad of the rocker's turn, a torsion bar on its axis; 0: none
  double bar = 0;           // N mm per rad of the anti-roll bar's twist (0: none)
  // A third spring between the rockers (N/mm, 0: none or no rate): this rocker's end and the
  // other's (the other corner's body point), and its length at the design position.
  double third = 0, third_length = 0;
  BodyPoint third_end, third_other;
  // A T-bar (tbar.hpp; null: none, or a U-bar): this corner's side of it, and its drop links'
  // lower ends, this corner's and the other's (the other corner's body point, at its static).
  const TBar* tbar = nullptr;
  int side = 0;
  BodyPoint lower, other_lower;
  // N mm per rad of the lower and upper A-arm's turn about its pivot axis, from its bushings.
  std::array<double, 2> arm_torsion{};
  // A pivot axis's arm (semi-trailing arm), which turns in both bushings as one body: N mm per
  // rad of its turn from static (a rotation vector), about every axis, both bushings' summed.
  Eigen::Matrix3d arm_rotational = Eigen::Matrix3d::Zero();
  double tire_lateral = 0;  // N/mm (infinite: rigid), for the contact patch's lateral stiffness
};
// Throws ModelError for a bushing that is not at a row's end (io/ checks that when it reads).
CornerCompliance corner_compliance(const Model& model, Corner c);

struct CompliantOptions {
  double tolerance = 1e-10;        // mm, on every row's f - C t
  double force_tolerance = 1e-10;  // relative to the largest generalised force, on the balance
  int max_iterations = 30;
  double max_rotation_step = 0.05; // rad per iteration
  void validate() const;           // throws std::invalid_argument naming the bad field
};

struct CompliantSolve {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  // mm, max |f - C t| at the last iterate
  VecN force;           // the rows' forces, N
  std::string_view problem;  // why not converged
};

// From `pose`, solved kinematically at `in` (`solved` its converged report), to the
// equilibrium under `load`; `other` is the pose of the axle's other corner, which holds the
// anti-roll bar (a U-bar's arm angle, a T-bar's drop-link end) and the third spring's far end
// while this one is solved;
// nullptr: at its design position. `pose` (stages included) is updated.
CompliantSolve solve_compliant(const CornerModel& m, const CornerCompliance& k, const CornerInput& in,
                               const BodyPose& body, const WheelLoad& load, const Pose* other, Pose& pose,
                               const SolveReport& solved, const CompliantOptions& opt = {});

}  // namespace hardpoint
