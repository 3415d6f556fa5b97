// hardpoint-mpi's evaluations: MPI starts with the first optimization (so --help and bad input
// behave as in hardpoint) and every rank checks it runs rank 0's study. With one island rank 0
// runs the GA and the other ranks serve its evaluations until it ends; with islands every rank
// evolves its block of them (mpi/islands.hpp) and rank 0 writes the run.
#include <fmt/format.h>
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

#include "cli/evaluation.hpp"
#include "mpi/evaluator.hpp"
#include "mpi/islands.hpp"

namespace hardpoint::cli {

study::RunEvaluation start_evaluation(const study::StudyProblem& problem, std::size_t threads, std::uint64_t fingerprint) {
  int started = 0;
  MPI_Initialized(&started);
  if (!started) {
    int provided = 0;  // only the main thread calls MPI; evaluation threads never do
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw std::runtime_error("hardpoint-mpi: MPI_Init_thread failed");
    // A rank done before the others (a worker, rank 0 while it writes) waits for them without
    // spinning, before MPI_Finalize (which would).
    std::atexit([] {
      MPI_Request everyone;
      MPI_Ibarrier(MPI_COMM_WORLD, &everyone);
      mpi::wait(everyone);
      MPI_Finalize();
    });
  }
  mpi::require_same_run(fingerprint);
  const int ranks = mpi::world_size();
  const std::string where = fmt::format("{} ranks x {} threads", ranks, threads);
  if (problem.study().ga.islands.count > 1)
    return {nullptr, mpi::world_rank() == 0, where, std::make_unique<mpi::IslandNetwork>(), std::size_t(ranks)};
  if (mpi::world_rank() != 0) {
    mpi::serve(problem, threads);
    return {nullptr, false, {}, nullptr, std::size_t(ranks)};
  }
  return {std::make_unique<mpi::Evaluator<study::StudyProblem>>(problem, threads), true, where, nullptr,
          std::size_t(ranks)};
}

}  // namespace hardpoint::cli
