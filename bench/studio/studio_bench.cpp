// The studio server's share of a move (docs/studio.md, "Live"): studio_move_ms, one
// POST /api/evaluate of the GT3 car under its case study as the session answers it (the moved
// design built, its four sweeps with every channel, the study's objectives, the 3-D data, the
// answer encoded), UPRI_TiePnt_fl alternating between two heights 1 mm apart;
// studio_move_no_study_ms the same without --study.
#include <benchmark/benchmark.h>

#include "studio/session.hpp"

namespace hardpoint::studio {
namespace {

void move(benchmark::State& state, bool with_study) {
  SessionOptions options;
  options.model = HARDPOINT_SOURCE_DIR "/examples/gt3/gt3.yaml";
  if (with_study) options.study = HARDPOINT_SOURCE_DIR "/examples/gt3/case-study.yaml";
  Session session(options);
  const nlohmann::json start = session.state().header["points"]["UPRI_TiePnt_fl"];
  double dz = 0;
  for (auto _ : state) {
    dz = dz == 0 ? 1 : 0;
    nlohmann::json p = start;
    p[2] = p[2].get<double>() + dz;
    const nlohmann::json request = {{"base", session.revision()}, {"points", {{"UPRI_TiePnt_fl", p}}}};
    const std::string body = encode(session.evaluate(request));
    benchmark::DoNotOptimize(body.data());
  }
}

void studio_move(benchmark::State& state) { move(state, true); }
void studio_move_no_study(benchmark::State& state) { move(state, false); }
BENCHMARK(studio_move)->Unit(benchmark::kMillisecond);
BENCHMARK(studio_move_no_study)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hardpoint::studio

BENCHMARK_MAIN();
