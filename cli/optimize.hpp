#pragma once
// `hardpoint optimize` as a function: for the command (cli/optimize_command.cpp) and the
// Python module's hardpoint.optimize().
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "genetic/ga.hpp"

namespace hardpoint::cli {

struct OptimizeArgs {
  std::string study, out, resume;  // STUDY and --out, or --resume
  std::optional<std::size_t> threads, population, generations, evaluations;
  std::optional<std::uint64_t> seed;
  std::optional<double> time_limit;
  bool quiet = false;           // no progress line on stderr
  bool no_polish = false;       // skip the study's polish stage
  bool handle_signals = true;   // SIGINT/SIGTERM stop the run (written, resumable)
  // Called after every generation; false stops the run as a signal does.
  std::function<bool(const genetic::GenerationLog&)> on_generation;
};

struct OptimizeOutcome {
  bool leader = true;  // false on an MPI worker rank, which wrote nothing
  std::string study_name, where;  // where: "2 threads", "4 ranks x 1 threads"
  std::filesystem::path dir;
  genetic::Summary summary;
  double best_fitness = 0;
  std::size_t convergence_generation = 0;
  bool complete = false;  // false when stopped early: --resume continues it
  bool feasible = false;  // false when no design of the final population is feasible (no best.yaml)
  struct Resumed {
    std::size_t generation = 0, evaluations = 0;  // where the resumed run began; evaluations in it
  };
  std::optional<Resumed> resumed;
  struct Polish {
    std::size_t evaluations = 0, failed = 0;
    double wall_seconds = 0, before = 0, after = 0;  // best overall fitness before and after
  };
  std::optional<Polish> polish;  // when the study's polish stage ran
  std::string violated_most;     // without a feasible design: what the least infeasible breaks most
};

// Runs (or resumes) the study and writes its run directory; throws std::invalid_argument
// for bad input, naming the file.
OptimizeOutcome run_optimize(const OptimizeArgs& args);

}  // namespace hardpoint::cli
