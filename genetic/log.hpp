#pragma once
// The per-generation log (thesis 3.6.5 KPIs) and the end-of-run summary.
#include <cmath>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace genetic {

// Statistics cover the feasible individuals only; with none feasible, best and mean are
// infinity and the spread and selection pressure 0 (never a NaN).
struct GenerationLog {
  std::size_t generation = 0;          // 0 = the initial population
  std::size_t evaluations = 0;         // cumulative, initial population included
  std::size_t failed_evaluations = 0;  // cumulative: evaluations that made an individual infeasible
  std::size_t feasible = 0;            // feasible individuals in the population
  double best_fitness = 0.0;           // lowest overall fitness (eq. 31) in the population
  double best_ever_fitness = 0.0;      // lowest of any feasible design evaluated so far
  double mean_fitness = 0.0;
  double fitness_std = 0.0;         // population standard deviation
  double selection_pressure = 0.0;  // eq. 29: best / mean (1 when the mean is 0)
  std::size_t ranks = 0;            // Pareto ranks among feasible individuals
  std::size_t rank1_size = 0;
  double elapsed_seconds = 0.0;  // since the start of the run, across resumes
};

enum class StopReason { generations, evaluations, wall_time, stall, callback };

constexpr std::string_view name(StopReason r) {
  switch (r) {
    case StopReason::generations:
      return "generations";
    case StopReason::evaluations:
      return "evaluations";
    case StopReason::wall_time:
      return "wall_time";
    case StopReason::stall:
      return "stall";
    case StopReason::callback:
      return "callback";
  }
  return "?";
}

// Thesis 3.6.5: the first logged generation whose best overall fitness ever is within 101 % of
// the final best (|best - final| <= 1 % of |final|, which also reads right for negative fitness).
inline const GenerationLog& convergence(std::span<const GenerationLog> log) {
  const double final_best = log.back().best_ever_fitness;
  for (const auto& row : log)
    if (std::abs(row.best_ever_fitness - final_best) <= 0.01 * std::abs(final_best)) return row;
  return log.back();
}

// Generations since the best overall fitness ever last improved.
inline std::size_t stalled_generations(std::span<const GenerationLog> log) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < log.size(); ++i)
    if (log[i].best_ever_fitness < log[best].best_ever_fitness) best = i;
  return log.back().generation - log[best].generation;
}

}  // namespace genetic
