#include "kinematics/solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hardpoint {

VecN residual(const CornerModel& m, const CornerInput& in, const Pose& pose, MatN* jacobian) {
  VecN f;
  linkage_residual(m.linkage, in, pose, f, jacobian);
  return f;
}

Pose perturbed(const CornerModel& m, const Pose& pose, const VecN& delta) {
  return perturbed(m.linkage, pose, delta);
}

namespace {

// lu's factors transposed, for J^T x = rhs: (P^T L U)^T = U^T L^T P, and U^T = L' D with L'
// unit lower triangular and D U's diagonal. Copied out once per solve, because Eigen's
// triangular solves on a transposed view are not unrolled (three times the cost at 6 x 6), and
// with D apart no substitution divides (a chain of division latencies).
template <int bodies>
class TransposedLU {
 public:
  using Vector = VecB<bodies>;
  explicit TransposedLU(const Eigen::PartialPivLU<MatB<bodies>>& lu)
      : t_(lu.matrixLU().transpose()), inverse_diagonal_(t_.diagonal().cwiseInverse()), p_(lu.permutationP()) {
    for (int j = 0; j + 1 < t_.cols(); ++j) t_.col(j).tail(t_.rows() - 1 - j) *= inverse_diagonal_[j];
  }
  Vector solve(const Vector& rhs) const {
    Vector y = rhs;
    t_.template triangularView<Eigen::UnitLower>().solveInPlace(y);
    y.array() *= inverse_diagonal_.array();
    t_.template triangularView<Eigen::UnitUpper>().solveInPlace(y);
    return p_.transpose() * y;
  }

 private:
  MatB<bodies> t_;  // L' below the diagonal, L^T above it
  Vector inverse_diagonal_;
  const Eigen::PermutationMatrix<6 * bodies, 6 * bodies>& p_;
};

}  // namespace

template <int bodies>
typename Factors<bodies>::Vector Factors<bodies>::solve_transposed(const Vector& rhs) const {
  const TransposedLU<bodies> t(lu);
  if (exact) return t.solve(rhs);
  bool converged = false;
  const Vector x = refine(
      t.solve(rhs), [&](const Vector& y) -> Vector { return rhs - jacobian.transpose() * y; },
      [&](const Vector& r) { return t.solve(r); }, &converged);
  if (converged) return x;
  return Eigen::PartialPivLU<MatB<bodies>>(jacobian.transpose()).solve(rhs);
}
template VecB<1> Factors<1>::solve_transposed(const VecB<1>&) const;
template VecB<2> Factors<2>::solve_transposed(const VecB<2>&) const;
template VecB<3> Factors<3>::solve_transposed(const VecB<3>&) const;

namespace {
template <bool transposed>
VecN solve_with(const SolveReport& r, const VecN& rhs) {
  return std::visit(
      [&](const auto& f) -> VecN {
        if constexpr (std::is_same_v<std::decay_t<decltype(f)>, std::monostate>)
          throw std::logic_error("SolveReport::solve: no factors (the solve did not converge)");
        else {
          using Vector = typename std::decay_t<decltype(f)>::Vector;
          const Vector b = rhs.head(f.jacobian.rows());
          const Vector x = transposed ? f.solve_transposed(b) : f.solve(b);
          return x;
        }
      },
      r.factors);
}
}  // namespace

VecN SolveReport::solve(const VecN& rhs) const { return solve_with<false>(*this, rhs); }
VecN SolveReport::solve_transposed(const VecN& rhs) const { return solve_with<true>(*this, rhs); }

const VecN& SolveReport::bump_rate() const {
  if (bump.size() == 0) throw std::logic_error("SolveReport::bump_rate: no factors (the solve did not converge)");
  return bump;
}

void SolverOptions::validate() const {
  if (!(tolerance > 0)) throw std::invalid_argument("SolverOptions.tolerance must be positive");
  if (max_iterations < 1)
    throw std::invalid_argument("SolverOptions.max_iterations must be at least 1");
  if (!(max_rotation_step > 0))
    throw std::invalid_argument("SolverOptions.max_rotation_step must be positive");
  if (!(max_branch_rotation > 0))
    throw std::invalid_argument("SolverOptions.max_branch_rotation must be positive");
}

std::string_view describe(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::Singular:
      return "singular Jacobian: the linkage is locked or at a dead point";
    case SolveStatus::BranchJump:
      return "the solution jumped to another assembly of the linkage";
    case SolveStatus::Unreachable:
      return "a rocker or anti-roll-bar arm cannot be assembled: its rod or drop link cannot reach";
    default: return "did not converge: a link cannot reach, or the step is too large";
  }
}

namespace {

// a.angularDistance(b) > limit, without its atan2 for a small turn: the turn theta of
// q = a b* has sin(theta / 2) = |q.vec| / |q|, and theta / 2 <= (pi / 2) sin(theta / 2).
bool turned_more_than(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double limit) {
  const Eigen::Quaterniond q = a * b.conjugate();
  const double v2 = q.vec().squaredNorm();
  if (kPi * kPi * v2 <= limit * limit * (v2 + q.w() * q.w())) return false;
  return a.angularDistance(b) > limit;
}

// A pivot this small relative to the largest: the constraints are dependent.
constexpr double kSingularPivot = 1e-12;

// Newton on the linkage's exact size: 6 unknowns per body.
template <int bodies>
SolveReport newton(const CornerModel& m, const CornerInput& in, Pose& pose, const SolverOptions& opt,
                   const SolveReport* previous) {
  using Vec = VecB<bodies>;
  using Mat = MatB<bodies>;
  using LU = Eigen::PartialPivLU<Mat>;
  const Linkage& l = m.linkage;
  SolveReport rep;
  std::array<Eigen::Quaterniond, bodies> start;
  for (int i = 0; i < bodies; ++i) start[std::size_t(i)] = pose.body[std::size_t(i)].rotation;
  const auto* kept = previous && previous->ok() ? std::get_if<Factors<bodies>>(&previous->factors) : nullptr;
  const LU* predictor = kept ? &kept->lu : nullptr;
  Factors<bodies>& factors = rep.factors.template emplace<Factors<bodies>>();
  LU& lu = factors.lu;
  Mat& J = factors.jacobian;
  // Factors J; false, with the report saying so, when a pivot vanishes.
  auto factor = [&] {
    lu.compute(J);
    const auto pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (pivots.minCoeff() >= kSingularPivot * pivots.maxCoeff()) return true;
    rep.status = SolveStatus::Singular;
    return false;
  };
  bool factored = false;  // lu holds the factors of this solve's last Newton step
  // lu's solution for the bump rate, solved beside each Newton step (independent of it, so the
  // two overlap): at the solution it only needs its refinement.
  Vec unrefined_bump;
  Vec f;
  auto limit_and_perturb = [&](Vec step) {
    double rot = 0;
    for (int i = 0; i < bodies; ++i) rot = std::max(rot, step.template segment<3>(6 * i).norm());
    if (rot > opt.max_rotation_step) step *= opt.max_rotation_step / rot;
    perturb(l, pose, step);
  };
  rep.rack = in.rack;
  // Every row but the ground's was within the tolerance at previous's pose, and only the
  // ground has moved since.
  const bool ground_moved_only = predictor && in.rack == previous->rack;
  double ground_step = 0;  // mm, when the first step was previous's bump rate
  for (rep.iterations = 0;; ++rep.iterations) {
    if (ground_moved_only && rep.iterations == 0) {
      // The first step: previous's bump rate times t = -f_ground, plus t^2 / 2 times its
      // change along the previous step when that was a ground step too.
      ground_step = -ground_residual(l, in, pose);
      if (!std::isfinite(ground_step)) return rep;
      if (!(std::abs(ground_step) < opt.tolerance)) {
        Vec step = ground_step * previous->bump;
        if (previous->bend.size() != 0) step += (0.5 * ground_step * ground_step) * previous->bend;
        predictor = nullptr;
        limit_and_perturb(step);
        continue;
      }
      ground_step = 0;
    }
    linkage_residual(l, in, pose, f, predictor ? nullptr : &J);
    // maxCoeff() may pass over a NaN row: a non-finite input must not look converged.
    if (!f.allFinite()) {
      rep.residual = std::numeric_limits<double>::quiet_NaN();
      return rep;
    }
    rep.residual = f.cwiseAbs().maxCoeff(&rep.worst_row);
    if (rep.residual < opt.tolerance) {
      if (predictor) linkage_residual(l, in, pose, f, &J);
      // The last step's factors serve here, refined against J (one LU fewer per solve), when
      // that step was short enough for the refinement to reach rounding; else J's own.
      if (factored) rep.bump = factors.refined(Vec::Unit(l.ground_row), unrefined_bump, &factored);
      if (!factored) {
        if (!factor()) return rep;
        factors.exact = true;
        rep.bump = lu.solve(Vec::Unit(l.ground_row));
      }
      // Reached from previous's pose by a ground step t: the bump rate's change per mm of it.
      if (ground_step != 0) rep.bend = (rep.bump - previous->bump) / ground_step;
      rep.status = SolveStatus::Converged;
      for (int i = 0; i < bodies; ++i)
        if (turned_more_than(start[std::size_t(i)], pose.body[std::size_t(i)].rotation, opt.max_branch_rotation))
          rep.status = SolveStatus::BranchJump;
      return rep;
    }
    if (rep.iterations == opt.max_iterations) return rep;
    if (!predictor) {
      if (!factor()) return rep;
      factored = true;
      unrefined_bump = lu.solve(Vec::Unit(l.ground_row));
    }
    limit_and_perturb(predictor ? Vec(-predictor->solve(f)) : Vec(-lu.solve(f)));
    predictor = nullptr;
  }
}

SolveReport solve_newton(const CornerModel& m, const CornerInput& in, Pose& pose,
                         const SolverOptions& opt, const SolveReport* previous) {
  switch (m.linkage.bodies) {
    case 1: return newton<1>(m, in, pose, opt, previous);
    case 2: return newton<2>(m, in, pose, opt, previous);
    case 3: return newton<3>(m, in, pose, opt, previous);
    default: throw std::logic_error("solve_corner: a linkage has 1 to kMaxBodies moving bodies");
  }
}

}  // namespace

SolveReport solve_corner(const CornerModel& m, const CornerInput& in, Pose& pose,
                         const SolverOptions& opt, const SolveReport* previous) {
  if (!in.steered()) {  // the steering linkage cannot be assembled at this input
    SolveReport r;
    r.status = SolveStatus::Unreachable;
    r.unreachable_body = kSteeringLink;
    r.misfit = in.steering_misfit;
    return r;
  }
  SolveReport r = solve_newton(m, in, pose, opt, previous);
  // The bodies turned about chassis axes follow the upright in closed form (rocker.hpp).
  if (!r.ok()) return r;
  if (const std::optional<StageFailure> f = solve_stages(m.stage_list(), pose)) {
    r.status = SolveStatus::Unreachable;
    r.unreachable_body = m.stage[f->stage].body;
    r.misfit = f->misfit;
  }
  return r;
}

}  // namespace hardpoint
