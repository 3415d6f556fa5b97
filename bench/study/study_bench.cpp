// The GT3 case study (examples/gt3/case-study.yaml, 20 objectives over four motions):
// case_study_run: 10 generations of the thesis's set-up on 2 threads, evaluations per second
// counted by the run itself; case_study_evaluation: one full-car evaluation, one thread;
// constrained_evaluation: one of the constrained case study (with its packaging checks).
#include <benchmark/benchmark.h>

#include "io/study_file.hpp"

namespace hardpoint {
namespace {

const study::StudyProblem& problem() {
  static const study::StudyProblem p(io::read_study(HARDPOINT_SOURCE_DIR "/examples/gt3/case-study.yaml"));
  return p;
}

void case_study_run(benchmark::State& state) {
  genetic::Options o = problem().study().ga;
  o.max_generations = 10;
  o.threads = 2;
  double evaluations = 0, seconds = 0;
  for (auto _ : state) {
    const auto result = genetic::optimize(problem(), o);
    evaluations += double(result.summary.evaluations);
    seconds += result.summary.wall_seconds;
  }
  state.counters["evaluations_per_second"] = evaluations / seconds;
}
BENCHMARK(case_study_run)->Unit(benchmark::kMillisecond)->Iterations(1);

void case_study_evaluation(benchmark::State& state) {
  const auto genome = problem().baseline_genome();
  auto ws = problem().make_workspace();
  std::vector<double> f(problem().objective_count());
  for (auto _ : state) {
    problem().evaluate(genome, ws, f);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(case_study_evaluation)->Unit(benchmark::kMicrosecond);

// The constrained case study's evaluation: the same sweeps with the positions the packaging
// checks read, ten constraints and the packaging through every step.
void constrained_evaluation(benchmark::State& state) {
  static const study::StudyProblem p(io::read_study(HARDPOINT_SOURCE_DIR "/examples/gt3/case-study-constrained.yaml"));
  const auto genome = p.baseline_genome();
  auto ws = p.make_workspace();
  std::vector<double> f(p.objective_count()), g(p.constraint_count());
  for (auto _ : state) {
    p.evaluate(genome, ws, f, g);
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(constrained_evaluation)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hardpoint

BENCHMARK_MAIN();
