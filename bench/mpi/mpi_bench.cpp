// The MPI evaluator on the GT3 case study (examples/gt3/case-study.yaml), run under mpirun
// (bench/mpi/figures): rank 0 runs the benchmarks, the other ranks serve evaluations.
//   mpi_case_study_batch: a batch of 200 designs (one generation's offspring), 1 thread per
//     rank: evaluations per second over all ranks.
//   mpi_round_trip: the same batch, shapes and messages, but the evaluation itself skipped
//     (the first gene is marked): what the evaluator costs per evaluation beyond the
//     evaluation, and the bytes it moves per evaluation.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <cmath>
#include <limits>

#include "io/study_file.hpp"
#include "mpi/evaluator.hpp"

namespace hardpoint {
namespace {

constexpr std::size_t kBatch = 200;
constexpr double kSkip = -std::numeric_limits<double>::infinity();

// The case study, except that a genome whose first coordinate is kSkip is not swept.
struct Timed {
  static constexpr std::size_t dimension = 3;
  using Workspace = study::StudyProblem::Workspace;
  using EvaluationError = study::StudyProblem::EvaluationError;
  const study::StudyProblem& p;
  std::size_t objective_count() const { return p.objective_count(); }
  const std::vector<genetic::Locus<3>>& loci() const { return p.loci(); }
  Workspace make_workspace() const { return p.make_workspace(); }
  void evaluate(std::span<const genetic::Gene<3>> g, Workspace& ws, std::span<double> f) const {
    if (g[0][0] == kSkip) return std::fill(f.begin(), f.end(), 0.0);
    p.evaluate(g, ws, f);
  }
};

const Timed& problem() {
  static const study::StudyProblem p(io::read_study(HARDPOINT_SOURCE_DIR "/examples/gt3/case-study.yaml"));
  static const Timed t{p};
  return t;
}

struct Designs {
  std::vector<genetic::Gene<3>> genes;
  std::vector<double> objectives;
  std::vector<std::uint8_t> feasible;
  genetic::Batch<3> batch() {
    return {problem().loci().size(), problem().objective_count(), genes, objectives, feasible};
  }
};
Designs designs(bool skip) {
  const auto& loci = problem().loci();
  Designs d;
  for (std::size_t i = 0; i < kBatch; ++i) {
    genetic::Random random(1, 0, i, genetic::Stream::initialization);
    for (const auto& locus : loci) d.genes.push_back(locus.region.sample(random));
    if (skip) d.genes[i * loci.size()][0] = kSkip;
  }
  d.objectives.resize(kBatch * problem().objective_count());
  d.feasible.resize(kBatch);
  return d;
}

mpi::Evaluator<Timed>* evaluator = nullptr;

void run(benchmark::State& state, bool skip) {
  Designs d = designs(skip);
  for (auto _ : state) evaluator->evaluate(d.batch());
  const int ranks = mpi::world_size();
  const double remote = double(kBatch - mpi::slice_of(kBatch, 0, ranks).count);
  // Out: an 8-byte count per worker and the genes; back: a status byte per worker, the
  // objectives, a feasibility byte and a 4-byte failure code per design.
  const double bytes = 8.0 * (ranks - 1) + remote * (problem().loci().size() * 3 * 8.0) + (ranks - 1) +
                       remote * (problem().objective_count() * 8.0 + 1 + 4);
  state.counters["ranks"] = ranks;
  state.counters["evaluations_per_second"] = benchmark::Counter(double(kBatch), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_evaluation"] = benchmark::Counter(double(kBatch) * 1e-6, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_remote_evaluation"] = remote > 0 ? bytes / remote : 0;
}
void mpi_case_study_batch(benchmark::State& state) { run(state, false); }
void mpi_round_trip(benchmark::State& state) { run(state, true); }
BENCHMARK(mpi_case_study_batch)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(mpi_round_trip)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
}  // namespace hardpoint

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  if (hardpoint::mpi::world_rank() != 0) {
    hardpoint::mpi::serve(hardpoint::problem(), 1);
  } else {
    benchmark::Initialize(&argc, argv);
    hardpoint::mpi::Evaluator<hardpoint::Timed> e(hardpoint::problem(), 1);
    hardpoint::evaluator = &e;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  MPI_Finalize();
  return 0;
}
