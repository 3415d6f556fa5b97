#pragma once
// Position solve of one corner: its moving bodies (linkage.hpp) held by their constraints and
// by the tyre touching the ground. Newton-Raphson with the analytic Jacobian on matrices of a
// compile-time maximum size: no heap allocation.
#include <Eigen/LU>
#include <variant>

#include "kinematics/model.hpp"

namespace hardpoint {

// Residuals in mm (the corner's constraints in the order of its Linkage; for the double A-arm
// the five link-length errors, then the height of the wheel's lowest point above the ground).
// With `jacobian`, also d(residual)/d(delta) for the perturbation of perturbed().
VecN residual(const CornerModel& m, const CornerInput& in, const Pose& pose, MatN* jacobian = nullptr);
Pose perturbed(const CornerModel& m, const Pose& pose, const VecN& delta);

struct SolverOptions {
  double tolerance = 1e-10;       // mm, on every residual
  int max_iterations = 30;
  double max_rotation_step = 0.2; // rad per iteration and body: keeps Newton on the assembled branch
  // A solution this far (rad) from the starting orientation is taken for another assembly
  // branch (a flipped upright) and reported instead of returned.
  double max_branch_rotation = 0.35;
  void validate() const;          // throws std::invalid_argument naming the bad field
};

// Unreachable: the upright converged but a rocker or bar arm cannot follow (rocker.hpp).
enum class SolveStatus { Converged, NotConverged, Singular, BranchJump, Unreachable };
std::string_view describe(SolveStatus s);

// The Jacobian at a converged pose, and LU factors of the one at the last Newton iterate (at
// the linkage's exact size). That iterate is one quadratically converging step away, so its
// Jacobian differs from the exact one by about that step, relative, and refinement against the
// exact Jacobian gives J^-1 rhs to rounding without a second LU.
template <int bodies>
struct Factors {
  using Vector = VecB<bodies>;
  static constexpr int kMaxRefinements = 3;
  static constexpr double kRefinedError = 1e-12;  // relative, estimated
  Eigen::PartialPivLU<MatB<bodies>> lu;
  MatB<bodies> jacobian;
  bool exact = false;  // lu is jacobian's own: factored at the returned pose
  Vector solve(const Vector& rhs) const { return refined(rhs, lu.solve(rhs)); }
  // J^T x = rhs (the statics of the constraint forces, forces.hpp): lu's transpose refined
  // like solve(), or the Jacobian's own LU when the refinement does not reach kRefinedError.
  Vector solve_transposed(const Vector& rhs) const;
  // x (lu's solution of rhs) refined until the error left is below kRefinedError, at most
  // kMaxRefinements times; `converged`, if given, says whether it got there. Each step shrinks
  // the error by a constant factor: after a step s (relative) the error left is about s times
  // that factor, which is s itself after the first step and s over the previous step after.
  Vector refined(const Vector& rhs, Vector x, bool* converged = nullptr) const {
    return refine(
        x, [&](const Vector& y) -> Vector { return rhs - jacobian * y; },
        [&](const Vector& r) -> Vector { return lu.solve(r); }, converged);
  }
  // The same with the residual of x and lu's solve given.
  template <class Residual, class Solve>
  static Vector refine(Vector x, const Residual& residual, const Solve& solve, bool* converged) {
    double step2 = 1;  // squared relative size of the last step
    bool done = false;
    for (int k = 0; k < kMaxRefinements && !done; ++k) {
      const Vector dx = solve(residual(x));
      x += dx;
      const double s2 = dx.squaredNorm() / x.squaredNorm();
      if (k > 0 && !(s2 < step2)) break;  // not shrinking: the factors are too far off
      done = s2 * (k == 0 ? s2 : s2 / step2) <= kRefinedError * kRefinedError;
      step2 = s2;
    }
    if (converged) *converged = done;
    return x;
  }
};

struct SolveReport {
  SolveStatus status = SolveStatus::NotConverged;
  int iterations = 0;
  double residual = 0;  // max |residual| at the returned pose, mm
  int worst_row = -1;   // NotConverged: the row of that largest residual (the link furthest off)
  // Unreachable: the stage body (suspension.hpp's kRocker, kBarArm, ...) whose rod or drop link
  // cannot reach, and by how much it misses (mm, rocker.hpp's link_misfit).
  int unreachable_body = -1;
  double misfit = 0;
  double rack = 0;      // the input's rack travel, mm
  // When converged: the steering ratio's rates and the next solve's predictor use them
  // through solve().
  std::variant<std::monostate, Factors<1>, Factors<2>, Factors<3>> factors;
  bool ok() const { return status == SolveStatus::Converged; }
  VecN solve(const VecN& rhs) const;  // J^-1 rhs at the returned pose
  VecN solve_transposed(const VecN& rhs) const;  // J^-T rhs there
  // The bump rate J^-1 e_ground: the pose's perturbation per mm of ground rise (the ground
  // row's residual has derivative -1 in the offset), solved once for the channels' rates and
  // the next solve's predictor.
  const VecN& bump_rate() const;
  VecN bump;  // empty unless converged
  // The bump rate's change per mm of ground rise, from the previous solve's when this one was a
  // ground step from it (empty otherwise): the next predictor's second-order term.
  VecN bend;
};

// Solves in place from the given pose. With `previous` (the converged report at that same
// pose, for a nearby input) the first step reuses its factors: the tangent predictor of a
// sweep, one Jacobian and one factorisation fewer; when the rack has not moved only the ground
// row can be off (a heave, roll or pitch step of t mm at the wheel), and that step is its bump
// rate times t, plus t^2 / 2 its bend: second order, from that row alone, without a solve. On failure the pose is
// left at the last iterate and must not be used.
SolveReport solve_corner(const CornerModel& m, const CornerInput& in, Pose& pose,
                         const SolverOptions& opt = {}, const SolveReport* previous = nullptr);

}  // namespace hardpoint
