#pragma once
// Where `optimize` sends its evaluations. The hardpoint binary links cli/thread_evaluation.cpp
// (this process's threads); hardpoint-mpi links mpi/cli_evaluation.cpp (every MPI rank, each
// on --threads threads), so the default binary stays free of MPI.
#include <cstddef>
#include <memory>
#include <string>

#include "study/study.hpp"

namespace hardpoint::cli {

struct Evaluation {
  std::unique_ptr<genetic::Evaluator<study::StudyProblem>> evaluator;  // null: the library's threads
  // False on an MPI worker rank, returned once rank 0 has ended the run: it writes nothing.
  bool leader = true;
  std::string where;  // for the summary line, e.g. "2 threads" or "4 ranks x 2 threads"
};

// Called by every process of the run once the problem is built, before anything is written.
Evaluation start_evaluation(const study::StudyProblem& problem, std::size_t threads);

}  // namespace hardpoint::cli
