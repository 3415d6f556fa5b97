// The GT3 case study (examples/gt3/case-study.yaml, 20 objectives over four motions):
// case_study_run: 10 generations of the thesis's set-up on 2 threads, evaluations per second
// counted by the run itself; case_study_evaluation: one full-car evaluation, one thread;
// constrained_evaluation: one of the constrained case study (with its packaging checks);
// kc_study_evaluation and kc_lateral_summary: a study with a K&C channel, and the rig's share.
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

// A study with a K&C channel (examples/fsae/study-kc.yaml: a heave sweep and the rig's lateral
// compliance steer): one evaluation, and the rig's share alone (its one event, a step either side).
const study::StudyProblem& kc_problem() {
  static const study::StudyProblem p(io::read_study(HARDPOINT_SOURCE_DIR "/examples/fsae/study-kc.yaml"));
  return p;
}

void kc_study_evaluation(benchmark::State& state) {
  const auto genome = kc_problem().baseline_genome();
  auto ws = kc_problem().make_workspace();
  std::vector<double> f(kc_problem().objective_count()), g(kc_problem().constraint_count());
  for (auto _ : state) {
    kc_problem().evaluate(genome, ws, f, g);
    benchmark::DoNotOptimize(g.data());
  }
}
BENCHMARK(kc_study_evaluation)->Unit(benchmark::kMicrosecond);

void kc_lateral_summary(benchmark::State& state) {
  const Model model = build_model(kc_problem().study().baseline);
  KcOptions o = kc_problem().study().evaluations[1].kc->summary_only();
  o.events.fill(false);
  o.events[std::size_t(KcEvent::LateralInPhase)] = true;
  for (auto _ : state) benchmark::DoNotOptimize(kc_rig(model, o).summary.data());
}
BENCHMARK(kc_lateral_summary)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hardpoint

BENCHMARK_MAIN();
