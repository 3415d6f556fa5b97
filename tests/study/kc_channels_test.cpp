// K&C channels in studies (docs/study.md, "K&C channels"): examples/fsae/study-kc.yaml's rig
// evaluation against the whole K&C rig that `hardpoint kc` runs, its objective by eq. 30 by hand,
// bad channels named with file and line, a design the rig cannot hold, and 1 against 2 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <regex>
#include <unistd.h>

#include "io/study_file.hpp"
#include "study/infeasible.hpp"
#include "tests/files.hpp"

namespace hardpoint::study {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(HARDPOINT_SOURCE_DIR) / "examples" / "fsae";

// The example study with each (from, to) replaced, written beside a copy of its model.
fs::path edited(const std::vector<std::pair<std::string, std::string>>& edits) {
  const fs::path dir = fs::temp_directory_path() / ("hp_kc_channels_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(kExamples / "model.yaml", dir / "model.yaml", fs::copy_options::overwrite_existing);
  std::string text = test::slurp(kExamples / "study-kc.yaml");
  for (const auto& [from, to] : edits) {
    const std::string changed = std::regex_replace(text, std::regex(from), to);
    EXPECT_NE(changed, text) << from;
    text = changed;
  }
  test::spit(dir / "study.yaml", text);
  return dir / "study.yaml";
}
fs::path edited(const std::string& from, const std::string& to) { return edited({{from, to}}); }

// The study's value is the whole rig's summary value, bit for bit: on the baseline every event
// over its whole range (what the kc command runs), on designs drawn as the GA draws them the
// lateral event over its whole range (one of them cannot follow the rig's steering event to
// 165 deg, which the study's rig does not run). The study runs the lateral event alone, one step
// either side. What this proves is the wiring (the events a
// channel needs, the one-step ranges walked from the design position as the whole event walks
// them, the corner's column): the rig's physics is checked against the kinematic sweeps and hand
// cases in tests/kinematics/compliance_test.cpp.
TEST(KcChannels, StudyValuesAreTheWholeRigsSummary) {
  const StudyProblem p(io::read_study(kExamples / "study-kc.yaml"));
  const Column lateral_steer = *find_column("kc_lateral_steer_fl");
  std::vector<std::vector<StudyProblem::Gene>> designs{p.baseline_genome()};
  for (std::uint64_t k = 0; k < 3; ++k) {
    std::vector<StudyProblem::Gene> g(p.loci().size());
    genetic::sample_genome(p.loci(), 11, k, std::span(g));
    designs.push_back(g);
  }
  auto ws = p.make_workspace();
  for (const auto& g : designs) {
    KcOptions events;  // the kc command's with --lateral 4000:500, the study file's step
    events.lateral_step = 500;
    if (&g != &designs[0]) events.events = {false, false, true, false, false, false, false, false};
    const KcResult whole = kc_rig(build_model(p.design(g)), events);
    ASSERT_FALSE(whole.failure) << whole.failure->message();
    const double rig = whole.value(lateral_steer);
    const std::vector<ConstraintValue> v = p.constraint_values(g);
    EXPECT_EQ(v[0].value, rig);
    // min -0.15, max 0.15, scale 0.01
    const double outside = rig < -0.15 ? -0.15 - rig : rig > 0.15 ? rig - 0.15 : 0.0;
    EXPECT_DOUBLE_EQ(v[0].violation, outside / 0.01);
    // Eq. 30 over the one row: S |value - target| w, with S = 1, target 0, w = 1.
    std::vector<double> f(p.objective_count()), c(p.constraint_count());
    p.evaluate(g, ws, f, c);
    EXPECT_DOUBLE_EQ(f[1], std::abs(rig));
    EXPECT_EQ(c[0], v[0].violation);
  }
  EXPECT_LT(designs.size(), 5u);
  EXPECT_EQ(p.describe(0, p.constraint_values(designs[0])[0]).find("kc_lateral_steer_fl = -0.18"), 0u)
      << p.describe(0, p.constraint_values(designs[0])[0]);
}

TEST(KcChannels, UnknownOrMisplacedChannelsNameTheFileAndLine) {
  // (edit from, edit to, the message expected)
  const std::vector<std::array<std::string, 3>> cases{
      {"channel: kc_lateral_steer_fl, target", "channel: kc_lateral_stear_fl, target",
       R"(study\.yaml:20: objectives\[1\]\.channel: 'kc_lateral_stear_fl' is not a channel \(the channels: .*kc_lateral_steer_fl\|fr\|rl\|rr)"},
      {"evaluation: heave, channel: toe_fl", "evaluation: heave, channel: kc_bump_steer_fl",
       R"(study\.yaml:19: objectives\[0\]\.channel: 'kc_bump_steer_fl' is a K&C rig channel, but evaluation heave is a sweep)"},
      {"evaluation: rig, channel: kc_lateral_steer_fl, min", "evaluation: rig, channel: toe_fl, min",
       R"(study\.yaml:23: constraints\[0\]\.channel: 'toe_fl' is a sweep's channel, but evaluation rig is the K&C rig)"},
      {"\\{kc: \\{lateral: 500\\}\\}", "{kc: {lateral: -1000}}",
       R"(study\.yaml:16: evaluations\.rig\.kc\.lateral: expected a positive step, got -1000)"},
      {"\\{kc: \\{lateral: 500\\}\\}", "{kc: {lateral: 1000}, motion: heave}", R"(study\.yaml:16: .*motion)"},
      // A real channel, but not of this model's rig: refused when the study is prepared.
      {"channel: kc_lateral_steer_fl, target", "channel: kc_steering_ratio_rear, target",
       R"(objective lateral_steer_front: unknown channel 'kc_steering_ratio_rear' in evaluation rig \(valid: .*kc_steering_ratio_front)"}};
  for (const auto& [from, to, expected] : cases) {
    try {
      (void)StudyProblem(io::read_study(edited(from, to)));
      ADD_FAILURE() << "accepted: " << expected;
    } catch (const InputError& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(expected))) << e.what();
    }
  }
}

// A step the rig cannot solve: on the baseline the study is refused when it is prepared, naming the
// rig's event, input and corner; on a design it makes that design infeasible by the rig's reason
// (the K&C evaluation, the corner and the solver's status; no sweep step), and the run goes on.
// The rig steers 60 deg in one step: the baseline follows, some drawn designs jump branch.
TEST(KcChannels, AStepTheRigCannotSolveIsInfeasibleByItsReason) {
  try {
    (void)StudyProblem(io::read_study(edited("\\{kc: \\{lateral: 500\\}\\}", "{kc: {lateral: 400000}}")));
    ADD_FAILURE() << "accepted";
  } catch (const StudyError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(R"(evaluation rig: the baseline design cannot be run on the K&C rig: rig: lateral_in_phase fy_N -?400000: corner f[lr]: )")))
        << e.what();
  }
  const StudyProblem p(io::read_study(edited({{"\\{kc: \\{lateral: 500\\}\\}", "{kc: {steer: 60}}"},
                                              {"channel: kc_lateral_steer_fl, target: 0", "channel: kc_steering_ratio_front, target: 4"}})));
  auto ws = p.make_workspace();
  std::vector<StudyProblem::Gene> g(p.loci().size());
  std::size_t failed = 0;
  for (std::uint64_t k = 0; k < 24; ++k) {
    genetic::sample_genome(p.loci(), 1, k, std::span(g));
    const std::optional<FailureReason> why = p.failure(g, ws);
    if (!why) continue;
    ++failed;
    EXPECT_EQ(why->kind, FailureReason::Kind::Sweep);
    EXPECT_EQ(p.study().evaluations.at(why->evaluation).name, "rig");
    EXPECT_EQ(axle_of(why->corner), Axle::Front);
    EXPECT_NE(why->status, SolveStatus::Converged);
    EXPECT_FALSE(why->step);
    EXPECT_EQ(step_name(p.study(), *why), "");
  }
  EXPECT_GE(failed, 1u);
  EXPECT_LT(failed, 24u);
  genetic::Options o = p.study().ga;
  o.max_generations = 2;
  const auto run = genetic::optimize(p, o);
  EXPECT_GE(run.summary.failed_evaluations, 1u);
  EXPECT_TRUE(std::find(run.population.feasible.begin(), run.population.feasible.end(), true) != run.population.feasible.end());
}

TEST(KcChannels, OneAndTwoThreadsAreBitIdentical) {
  const StudyProblem p(io::read_study(kExamples / "study-kc.yaml"));
  genetic::Options o = p.study().ga;
  o.population_size = 10, o.max_generations = 3;
  std::vector<genetic::Result<3>> runs;
  for (std::size_t threads : {1u, 2u}) {
    o.threads = threads;
    runs.push_back(genetic::optimize(p, o));
  }
  EXPECT_EQ(runs[0].population.genes, runs[1].population.genes);
  EXPECT_EQ(runs[0].population.objective_values, runs[1].population.objective_values);
  EXPECT_EQ(runs[0].population.feasible, runs[1].population.feasible);
  EXPECT_EQ(runs[0].summary.evaluations, runs[1].summary.evaluations);
}

}  // namespace
}  // namespace hardpoint::study
