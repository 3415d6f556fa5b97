#pragma once
// Batch evaluation (like pagmo's bfe): every generation the engine hands all its new genomes
// to an Evaluator at once. ThreadEvaluator, the default, spreads them over threads; another
// implementation may spread them over processes or machines (the MPI one lives outside this
// library, which stays free of MPI). An individual's result depends only on its genome, so
// how a batch is split never changes a run.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "genetic/population.hpp"

namespace genetic {

// Why an individual is infeasible (Batch::failure): a code per individual, so that a caller
// learns it from the evaluation itself, on whichever thread it ran.
namespace failure {
inline constexpr std::uint32_t none = 0;        // feasible, or not told (an evaluator that fills no codes)
inline constexpr std::uint32_t error = 1;       // the problem's EvaluationError, from a problem without codes
inline constexpr std::uint32_t non_finite = 2;  // an objective is not finite
// From here on the problem's own: problem + P::failure_code(error).
inline constexpr std::uint32_t problem = 3;
}  // namespace failure

// n genomes of `loci` genes in; n * objectives values, n * constraints constraint values and n
// flags "the evaluation succeeded" (`feasible`: infinite values otherwise) out, individual-major
// as in Population, and with `failure` (empty: not asked) n failure codes.
template <std::size_t D>
struct Batch {
  std::size_t loci = 0, objectives = 0;
  std::span<const Gene<D>> genes;
  std::span<double> objective_values;
  std::span<std::uint8_t> feasible;
  std::span<std::uint32_t> failure{};
  std::size_t constraints = 0;
  std::span<double> constraint_values{};

  std::size_t size() const { return feasible.size(); }
  std::span<const Gene<D>> genome(std::size_t i) const { return genes.subspan(i * loci, loci); }
  std::span<double> objectives_of(std::size_t i) const {
    return objective_values.subspan(i * objectives, objectives);
  }
  std::span<double> constraints_of(std::size_t i) const {
    return constraint_values.subspan(i * constraints, constraints);
  }
  // Individuals [first, first + count).
  Batch slice(std::size_t first, std::size_t count) const {
    return {loci,
            objectives,
            genes.subspan(first * loci, count * loci),
            objective_values.subspan(first * objectives, count * objectives),
            feasible.subspan(first, count),
            failure.empty() ? failure : failure.subspan(first, count),
            constraints,
            constraint_values.subspan(first * constraints, count * constraints)};
  }
};

template <std::size_t D>
Batch<D> batch_of(Population<D>& pop) {
  return {pop.loci, pop.objectives, pop.genes, pop.objective_values, pop.evaluated, {}, pop.constraints,
          pop.constraint_values};
}

// A problem's constraints (0 for a problem without constraint_count()).
template <class P>
std::size_t constraint_count(const P& problem) {
  if constexpr (requires { problem.constraint_count(); }) return problem.constraint_count();
  else return 0;
}

template <class P>
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Fills the objectives and feasibility of every individual of the batch; rethrows any
  // exception of the problem other than its EvaluationError.
  virtual void evaluate(const Batch<P::dimension>& batch) = 0;
};

// One individual. The problem's EvaluationError, or a non-finite objective or constraint value,
// makes it fail with infinite values; returns its failure code (failure::none: evaluated). A
// problem with `std::uint32_t failure_code(const EvaluationError&) const` names its errors; one
// with constraint_count() is called with the constraint values as a fourth argument.
template <class P>
std::uint32_t evaluate_one(const P& problem, std::span<const Gene<P::dimension>> genome,
                           typename P::Workspace& workspace, std::span<double> objectives,
                           std::span<double> constraints = {}) {
  std::uint32_t code = failure::none;
  try {
    if constexpr (requires { problem.constraint_count(); })
      problem.evaluate(genome, workspace, objectives, constraints);
    else
      problem.evaluate(genome, workspace, objectives);
  } catch (const typename P::EvaluationError& e) {
    if constexpr (requires { problem.failure_code(e); }) code = failure::problem + problem.failure_code(e);
    else code = failure::error;
  }
  const auto finite = [](std::span<const double> v) {
    return std::all_of(v.begin(), v.end(), [](double f) { return std::isfinite(f); });
  };
  if (code == failure::none && !(finite(objectives) && finite(constraints))) code = failure::non_finite;
  if (code != failure::none) {
    std::fill(objectives.begin(), objectives.end(), infinity);
    std::fill(constraints.begin(), constraints.end(), infinity);
  }
  return code;
}

// The batch over `threads` threads (the calling one included), each with its own workspace;
// individuals are handed out one at a time, so slow ones do not hold the others up.
template <class P>
class ThreadEvaluator final : public Evaluator<P> {
 public:
  ThreadEvaluator(const P& problem, std::size_t threads) : problem_(problem) {
    for (std::size_t t = 0; t < std::max<std::size_t>(threads, 1); ++t)
      workspaces_.push_back(problem.make_workspace());
  }

  void evaluate(const Batch<P::dimension>& batch) override {
    std::atomic<std::size_t> next{0};
    const std::size_t n = batch.size();
    if (batch.constraints != constraint_count(problem_) || batch.constraint_values.size() != n * batch.constraints)
      throw std::logic_error("genetic::ThreadEvaluator: a batch of " + std::to_string(batch.constraints) +
                             " constraints for a problem of " + std::to_string(constraint_count(problem_)));
    std::vector<std::exception_ptr> errors(workspaces_.size());
    const auto work = [&](std::size_t thread) {
      try {
        for (std::size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < n;) {
          const std::uint32_t code =
              evaluate_one(problem_, batch.genome(i), workspaces_[thread], batch.objectives_of(i), batch.constraints_of(i));
          batch.feasible[i] = code == failure::none;
          if (!batch.failure.empty()) batch.failure[i] = code;
        }
      } catch (...) {
        errors[thread] = std::current_exception();
        next = n;  // the others finish their current individual and stop
      }
    };
    {
      std::vector<std::jthread> helpers;
      for (std::size_t t = 1; t < std::min(workspaces_.size(), n); ++t) helpers.emplace_back(work, t);
      work(0);
    }
    for (const auto& e : errors)
      if (e) std::rethrow_exception(e);
  }

 private:
  const P& problem_;
  std::vector<typename P::Workspace> workspaces_;  // one per thread
};

}  // namespace genetic
