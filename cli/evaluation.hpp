#pragma once
// Where `optimize` sends its evaluations. The hardpoint binary links cli/thread_evaluation.cpp
// (this process's threads); hardpoint-mpi links mpi/cli_evaluation.cpp (every MPI rank, each
// on --threads threads), so the default binary stays free of MPI.
#include <cstddef>
#include <cstdint>

#include "study/run.hpp"

namespace hardpoint::cli {

// Called by every process of the run once the problem is built, before anything is written
// (study::RunCallbacks::start_evaluation); over MPI every rank must hold rank 0's fingerprint.
study::RunEvaluation start_evaluation(const study::StudyProblem& problem, std::size_t threads, std::uint64_t fingerprint);

}  // namespace hardpoint::cli
