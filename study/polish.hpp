#pragma once
// Local refinement after the genetic algorithm: NLopt's BOBYQA (Powell's bounded quadratic
// model, derivative-free) on the same overall fitness (thesis eq. 31, the mean of the
// objectives, or the run's genetic::Overall), started from the best design or from each rank-1
// member. A problem with hard constraints is polished by COBYLA instead (Powell's linear
// approximations, which take inequality constraints): the constraint values go to NLopt as
// constraints g <= 0, and only a design that keeps every one of them can become the best, so
// the polish never returns a design the genetic library would call infeasible.
//
// Hard regions are respected exactly: a box is BOBYQA's own bound; a sphere, cylinder or
// ellipsoid is its bounding box as the bound plus Region::nearest (the exact projection onto
// the shape, and out of any exclusion by the rule of genetic/region.hpp) before every
// evaluation, so no evaluated design ever lies outside a hard region or inside a hard
// exclusion. (COBYLA with the shapes as constraints would keep them only to a tolerance, and
// a keep-out constraint is not convex; the projection keeps them exactly.) Soft regions only
// seed the GA's initial population, so their coordinates are unbounded here. Coordinates
// fixed by a region (a box of zero width on an axis) are not varied. A design the problem
// cannot evaluate counts as ten times the start's fitness, steering the model away without
// an infinity.
#include <nlopt.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "genetic/ga.hpp"

namespace hardpoint::study {

struct PolishOptions {
  bool enabled = false;
  enum class From { best, rank1 } from = From::best;  // rank1: every feasible rank-1 member, best first
  std::size_t evaluations = 3000;                     // budget per start
  double initial_step = 2.0;  // BOBYQA's initial trust radius, problem units (at most a quarter of the box)
  double tolerance = 1e-3;    // stop when a step moves every coordinate less than this (problem units)

  void validate() const {
    if (evaluations < 1) throw std::invalid_argument("polish.evaluations must be at least 1");
    if (!(initial_step > 0 && std::isfinite(initial_step)))
      throw std::invalid_argument("polish.initial_step must be positive");
    if (!(tolerance > 0 && tolerance < initial_step))
      throw std::invalid_argument("polish.tolerance must be positive and below polish.initial_step");
  }
};

// One evaluation of the polish stage.
struct PolishRow {
  std::size_t start = 0, evaluation = 0;  // evaluation: 1-based within its start
  double fitness = 0, best = 0;           // this design's overall fitness, and the start's best so far
  bool feasible = true;                   // evaluated, and keeping every hard constraint
  double elapsed_seconds = 0;  // since the polish stage began
};

template <std::size_t D>
struct PolishStart {
  std::vector<genetic::Gene<D>> genome;  // the best design found from this start
  std::vector<double> objectives;
  double before = 0, after = 0;  // overall fitness at the start and at the end
  std::size_t evaluations = 0, failed = 0;
  std::size_t infeasible = 0;  // evaluated but breaking a hard constraint (never the best)
  std::string stop_reason;  // NLopt's result, e.g. XTOL_REACHED, MAXEVAL_REACHED, FORCED_STOP
};

template <std::size_t D>
struct PolishResult {
  std::vector<PolishStart<D>> starts;
  std::vector<PolishRow> rows;
  std::size_t best = 0;  // index into starts of the lowest `after`
  std::size_t evaluations = 0, failed = 0;
  double wall_seconds = 0;
  bool stopped = false;  // `stop` asked for an early end
};

// Polishes each start genome; `stop` (checked before every evaluation) ends the stage early.
// `overall` combines the objectives as the run's genetic algorithm did.
template <genetic::Problem P>
PolishResult<P::dimension> polish(const P& problem, const std::vector<std::vector<genetic::Gene<P::dimension>>>& starts,
                                  const PolishOptions& options, const std::function<bool()>& stop = {},
                                  const genetic::Overall& overall = {}) {
  constexpr std::size_t D = P::dimension;
  options.validate();
  const auto& loci = problem.loci();
  // The varied coordinates: (locus, axis) with room to move.
  struct Variable {
    std::size_t locus, axis;
  };
  std::vector<Variable> variables;
  std::vector<double> lower, upper, step;
  for (std::size_t l = 0; l < loci.size(); ++l)
    for (std::size_t c = 0; c < D; ++c) {
      const auto& region = loci[l].region;
      const double width = region.upper()[c] - region.lower()[c];
      if (region.hard() && !(width > 0)) continue;
      variables.push_back({l, c});
      lower.push_back(region.hard() ? region.lower()[c] : -HUGE_VAL);
      upper.push_back(region.hard() ? region.upper()[c] : HUGE_VAL);
      step.push_back(region.hard() ? std::min(options.initial_step, 0.25 * width) : options.initial_step);
    }

  PolishResult<D> result;
  const auto began = std::chrono::steady_clock::now();
  auto workspace = problem.make_workspace();
  const std::size_t m = problem.objective_count(), constraints = genetic::constraint_count(problem);
  for (std::size_t s = 0; s < starts.size(); ++s) {
    if (starts[s].size() != loci.size())
      throw std::invalid_argument("polish: start " + std::to_string(s) + " has " + std::to_string(starts[s].size()) +
                                  " genes, the problem " + std::to_string(loci.size()) + " loci");
    PolishStart<D> out;
    std::vector<genetic::Gene<D>> genome = starts[s], trial;
    for (std::size_t l = 0; l < loci.size(); ++l)
      if (loci[l].region.hard()) genome[l] = loci[l].region.nearest(genome[l]);
    std::vector<double> objectives(m), x(variables.size()), g(constraints);
    for (std::size_t v = 0; v < variables.size(); ++v) x[v] = genome[variables[v].locus][variables[v].axis];
    // The overall fitness of the design at `at` (projected into the hard regions), infinity
    // when it cannot be evaluated, and its constraint values in g; keeps the start's best (a
    // design that keeps every constraint) and logs a row.
    const std::function<double(const double*)> fitness_at = [&](const double* at) {
      trial = genome;
      for (std::size_t v = 0; v < variables.size(); ++v) trial[variables[v].locus][variables[v].axis] = at[v];
      for (std::size_t l = 0; l < loci.size(); ++l)
        if (loci[l].region.hard()) trial[l] = loci[l].region.nearest(trial[l]);
      const std::uint32_t code =
          genetic::evaluate_one(problem, std::span<const genetic::Gene<D>>(trial), workspace, objectives, g);
      const double f = code == genetic::failure::none ? overall(objectives) : genetic::infinity;
      bool ok = std::isfinite(f) && genetic::total_violation(g) == 0.0;
      ++out.evaluations;
      out.failed += !std::isfinite(f);
      out.infeasible += std::isfinite(f) && !ok;
      if (ok && (out.genome.empty() || f < out.after)) {
        out.genome = trial;
        out.objectives = objectives;
        out.after = f;
      }
      result.rows.push_back({s, out.evaluations, f, out.genome.empty() ? genetic::infinity : out.after, ok,
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count()});
      return f;
    };
    out.before = fitness_at(x.data());
    if (!std::isfinite(out.before) || out.genome.empty())
      throw std::invalid_argument("polish: start " + std::to_string(s) +
                                  (std::isfinite(out.before) ? " breaks a hard constraint" : " cannot be evaluated"));

    // NLopt asks for the objective and the constraints at a point one after the other: the
    // last point's values serve both.
    struct Context {
      const std::function<double(const double*)>& fitness;
      const std::function<bool()>& stop;
      nlopt_opt opt;
      double penalty;
      const std::vector<double>& g;
      std::size_t n = 0;
      std::vector<double> last_x;
      double last_f = 0;
      double value(const double* at) {
        if (last_x.empty() || !std::equal(last_x.begin(), last_x.end(), at)) {
          last_x.assign(at, at + n);
          last_f = fitness(at);
        }
        return last_f;
      }
    };
    std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(
        nlopt_create(constraints > 0 ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, static_cast<unsigned>(variables.size())),
        &nlopt_destroy);
    Context context{fitness_at, stop, opt.get(), 10.0 * std::abs(out.before) + 1.0, g, variables.size(), {}, 0};
    const auto objective = [](unsigned, const double* at, double*, void* data) -> double {
      auto& c = *static_cast<Context*>(data);
      if (c.stop && c.stop()) {
        nlopt_force_stop(c.opt);
        return HUGE_VAL;
      }
      const double f = c.value(at);
      return std::isfinite(f) ? f : c.penalty;
    };
    // A design that cannot be evaluated counts as breaking every constraint by the penalty.
    const auto constraint = [](unsigned count, double* result, unsigned, const double* at, double*, void* data) {
      auto& c = *static_cast<Context*>(data);
      const bool ok = std::isfinite(c.value(at));
      for (unsigned j = 0; j < count; ++j) result[j] = ok ? c.g[j] : c.penalty;
    };
    if (constraints > 0) {
      const std::vector<double> tolerance(constraints, 0.0);
      nlopt_add_inequality_mconstraint(opt.get(), static_cast<unsigned>(constraints), constraint, &context,
                                       tolerance.data());
    }
    const std::vector<double> tolerance(variables.size(), options.tolerance);
    nlopt_set_lower_bounds(opt.get(), lower.data());
    nlopt_set_upper_bounds(opt.get(), upper.data());
    nlopt_set_initial_step(opt.get(), step.data());
    nlopt_set_xtol_abs(opt.get(), tolerance.data());
    // One evaluation was spent on the start itself.
    nlopt_set_maxeval(opt.get(), static_cast<int>(std::max<std::size_t>(options.evaluations, 2) - 1));
    nlopt_set_min_objective(opt.get(), objective, &context);
    double f = 0;
    const nlopt_result r = variables.empty() ? NLOPT_SUCCESS : nlopt_optimize(opt.get(), x.data(), &f);
    if (r == NLOPT_INVALID_ARGS || r == NLOPT_OUT_OF_MEMORY)
      throw std::runtime_error(std::string("polish: NLopt refused the problem: ") + nlopt_result_to_string(r));
    out.stop_reason = nlopt_result_to_string(r);
    result.stopped |= r == NLOPT_FORCED_STOP;
    result.evaluations += out.evaluations;
    result.failed += out.failed;
    result.starts.push_back(std::move(out));
    if (result.starts.back().after < result.starts[result.best].after) result.best = s;
    if (result.stopped) break;
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace hardpoint::study
