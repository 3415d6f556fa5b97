// hardpoint-mpi's evaluations: MPI starts with the first optimization (so --help and bad input
// behave as in hardpoint), rank 0 runs it, the other ranks serve evaluations until it ends.
#include <fmt/format.h>
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

#include "cli/evaluation.hpp"
#include "mpi/evaluator.hpp"

namespace hardpoint::cli {

study::RunEvaluation start_evaluation(const study::StudyProblem& problem, std::size_t threads) {
  int started = 0;
  MPI_Initialized(&started);
  if (!started) {
    int provided = 0;  // only the main thread calls MPI; evaluation threads never do
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("hardpoint-mpi: MPI_Init_thread failed");
    std::atexit([] { MPI_Finalize(); });
  }
  const int ranks = mpi::world_size();
  if (mpi::world_rank() != 0) {
    mpi::serve(problem, threads);
    return {nullptr, false, {}};
  }
  return {std::make_unique<mpi::Evaluator<study::StudyProblem>>(problem, threads), true,
          fmt::format("{} ranks x {} threads", ranks, threads)};
}

}  // namespace hardpoint::cli
