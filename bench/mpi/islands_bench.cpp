// Islands over MPI ranks on the GT3 case study (examples/gt3/case-study.yaml), under mpirun
// (bench/mpi/figures; the model is docs/scaling.md's "Islands: the efficiency model"):
//   islands_run: 2 islands of the fast set-up (population 100, steady state 50), 20
//     generations, migration every 10, 1 thread per rank, wall time. Under -np 1 rank 0
//     evolves both, under -np 2 each rank one: the efficiency at 2 ranks is
//     time(1 rank) / (2 time(2 ranks)).
//   islands_exchange (2 ranks): one sync as such a run makes it: every island's 10 log rows and
//     2 migrants all-gathered, then taken in (immigrate) by each island; also the same
//     all-gather of 1 MiB, for the bandwidth.
//   island_projection (1 rank): one island of the fast set-up evolved for 20 generations with
//     every evaluation timed; from the measured per-design times and GA step, the efficiency of
//     P islands on P ranks with a sync every 10 generations, projected for P = 2, 16, 64, 256.
//     The times are the thread's CPU time (a cluster rank has its own core; on this shared
//     machine the wall clock would add other processes' time slices to random designs).
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "io/study_file.hpp"
#include "mpi/islands.hpp"

namespace hardpoint {
namespace {

constexpr std::size_t kInterval = 10, kMigrants = 2;

const study::StudyProblem& problem() {
  static const study::StudyProblem p(io::read_study(HARDPOINT_SOURCE_DIR "/examples/gt3/case-study.yaml"));
  return p;
}

// bench/study/time-to-fitness's fast set-up.
genetic::Options fast(std::size_t islands, std::size_t generations) {
  genetic::Options o = problem().study().ga;
  o.population_size = 100;
  o.replacement = genetic::SteadyState{.size = 50};
  o.max_generations = generations;
  o.threads = 1;
  o.islands = {.count = islands, .migration_interval = kInterval, .migrants = kMigrants};
  return o;
}

mpi::IslandNetwork* network = nullptr;

void islands_run(benchmark::State& state) {
  const genetic::Options o = fast(2, 20);
  genetic::IslandSetup<study::StudyProblem> setup;
  setup.network = network;
  for (auto _ : state) benchmark::DoNotOptimize(genetic::optimize_islands(problem(), o, {}, {}, setup));
  state.counters["ranks"] = double(network->size());
}

// Every rank's packet at a sync: its island's rows and emigrants, as islands.hpp sends them.
std::string packet(const genetic::Population<3>& pop, std::size_t island) {
  genetic::detail::Bytes b;
  b.put_string("");
  b.put(island);
  const std::vector<genetic::GenerationLog> rows(kInterval);
  b.put_span(std::span<const genetic::GenerationLog>(rows));
  genetic::detail::put_population(b, genetic::emigrants(pop, genetic::Ordering::overall, kMigrants));
  return b.text;
}

void islands_exchange(benchmark::State& state) {
  const auto initial = genetic::optimize(problem(), fast(1, 1)).population;  // a ranked population
  genetic::Ranker rank;
  std::size_t bytes = 0;
  double gathering = 0, taking = 0;  // seconds: the all-gather, the immigration
  for (auto _ : state) {
    genetic::Population<3> island = initial;
    const std::string mine = packet(island, network->rank());
    bytes = mine.size();
    const auto start = std::chrono::steady_clock::now();
    genetic::detail::Bytes all{network->all_gather(mine)};
    const auto gathered = std::chrono::steady_clock::now();
    gathering += std::chrono::duration<double>(gathered - start).count();
    std::vector<genetic::Population<3>> arrivals;
    for (std::size_t r = 0; r < network->size(); ++r) {
      all.get_string();
      all.get<std::size_t>();
      std::vector<genetic::GenerationLog> rows;
      all.get_vector(rows);
      arrivals.push_back(genetic::detail::get_population<3>(all));
    }
    benchmark::DoNotOptimize(genetic::immigrate(island, std::span<const genetic::Population<3>>(arrivals),
                                                genetic::Ordering::overall, rank));
    taking += std::chrono::duration<double>(std::chrono::steady_clock::now() - gathered).count();
  }
  state.counters["bytes_per_rank"] = double(bytes);
  state.counters["all_gather_us"] = gathering / double(state.iterations()) * 1e6;
  state.counters["immigrate_us"] = taking / double(state.iterations()) * 1e6;
}

void islands_bandwidth(benchmark::State& state) {
  const std::string mine(std::size_t(1) << 20, 'x');
  for (auto _ : state) benchmark::DoNotOptimize(network->all_gather(mine));
  state.counters["bytes_per_rank"] = double(mine.size());
}

// This thread's CPU time, seconds.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Times every evaluation of the batch, one thread.
class Timing final : public genetic::Evaluator<study::StudyProblem> {
 public:
  void evaluate(const genetic::Batch<3>& batch) override {
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const double start = cpu_seconds();
      batch.feasible[i] = genetic::evaluate_one(problem(), batch.genome(i), workspace_, batch.objectives_of(i)) ==
                          genetic::failure::none;
      seconds.push_back(cpu_seconds() - start);
    }
  }
  std::vector<double> seconds;

 private:
  study::StudyProblem::Workspace workspace_ = problem().make_workspace();
};

void island_projection(benchmark::State& state) {
  const std::size_t generations = 20, offspring = 50;
  for (auto _ : state) {
    Timing timing;
    const genetic::Options o = fast(1, generations);
    const double start = cpu_seconds();
    genetic::optimize(problem(), o, {}, {}, &timing);
    const double wall = cpu_seconds() - start;  // the whole run's CPU time, on this thread
    const auto& t = timing.seconds;
    const double evaluating = std::accumulate(t.begin(), t.end(), 0.0);
    const double step = (wall - evaluating) / double(generations + 1);  // the GA's own work a generation
    const double mean = evaluating / double(t.size());
    double squares = 0;
    for (double x : t) squares += (x - mean) * (x - mean);
    state.counters["eval_mean_us"] = mean * 1e6;
    state.counters["eval_std_us"] = std::sqrt(squares / double(t.size())) * 1e6;
    state.counters["eval_max_us"] = *std::max_element(t.begin(), t.end()) * 1e6;
    state.counters["ga_step_us"] = step * 1e6;
    // An epoch of one rank: kInterval generations, each the GA step and `offspring` evaluations
    // drawn from the measured ones (with replacement); the ranks wait for the slowest of P.
    const double epoch = double(kInterval) * (step + double(offspring) * mean);
    for (const std::size_t ranks : {2u, 16u, 64u, 256u}) {
      genetic::Random random(7, ranks, 0, genetic::Stream::variation);
      const std::size_t trials = 100;
      double slowest = 0;
      for (std::size_t trial = 0; trial < trials; ++trial) {
        double worst = 0;
        for (std::size_t r = 0; r < ranks; ++r) {
          double sum = double(kInterval) * step;
          for (std::size_t j = 0; j < kInterval * offspring; ++j) sum += t[random.below(t.size())];
          worst = std::max(worst, sum);
        }
        slowest += worst / double(trials);
      }
      state.counters["epoch_ms"] = epoch * 1e3;
      state.counters["wait_" + std::to_string(ranks) + "_ms"] = (slowest - epoch) * 1e3;
      state.counters["compute_efficiency_" + std::to_string(ranks)] = epoch / slowest;
    }
  }
}

}  // namespace
}  // namespace hardpoint

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  {
    hardpoint::mpi::IslandNetwork network;
    hardpoint::network = &network;
    if (network.size() == 1) {
      benchmark::RegisterBenchmark("island_projection", hardpoint::island_projection)
          ->Unit(benchmark::kMillisecond)->Iterations(1);
    } else {
      benchmark::RegisterBenchmark("islands_exchange", hardpoint::islands_exchange)
          ->Unit(benchmark::kMicrosecond)->Iterations(2000);
      benchmark::RegisterBenchmark("islands_bandwidth", hardpoint::islands_bandwidth)
          ->Unit(benchmark::kMicrosecond)->Iterations(200);
    }
    benchmark::RegisterBenchmark("islands_run", hardpoint::islands_run)
        ->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
    // Every rank runs the same benchmarks (they are collective); rank 0 reports.
    benchmark::Initialize(&argc, argv);
    if (network.rank() == 0) {
      benchmark::RunSpecifiedBenchmarks();
    } else {
      struct Quiet : benchmark::BenchmarkReporter {
        bool ReportContext(const Context&) override { return true; }
        void ReportRuns(const std::vector<Run>&) override {}
      } quiet;
      benchmark::RunSpecifiedBenchmarks(&quiet);
    }
    benchmark::Shutdown();
  }
  MPI_Finalize();
  return 0;
}
