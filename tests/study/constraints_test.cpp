// Constraints of a study (study/constraints.hpp, docs/study.md "Constraints"): the statistics and
// violations by hand, and on the parametric study's baseline against its own sweep; the shipped
// constrained case study's search.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>

#include "io/study_file.hpp"
#include "tests/files.hpp"

namespace hardpoint::study {
namespace {

namespace fs = std::filesystem;

TEST(Constraints, StatisticsAndViolationsByHand) {
  Constraint c;
  c.min = 1, c.max = 3, c.scale = 2;
  EXPECT_EQ(violation(c, 4), 0.5);   // (4 - 3) / 2
  EXPECT_EQ(violation(c, 0), 0.5);   // (1 - 0) / 2
  EXPECT_EQ(violation(c, 2), 0.0);
  const std::vector<double> x{-1, 0, 1, 3}, v{-4, 1, 3, 7};
  using S = Constraint::Statistic;
  EXPECT_EQ(statistic(S::value, x, v, 2), 3.0);
  EXPECT_EQ(statistic(S::max_abs, x, v, 0), 7.0);
  EXPECT_EQ(statistic(S::range, x, v, 0), 11.0);
  EXPECT_EQ(statistic(S::slope, x, v, 1), (3.0 - -4.0) / (1 - -1));  // central
  EXPECT_EQ(statistic(S::slope, x, v, 3), (7.0 - 3.0) / (3 - 1));    // one-sided at the end
  EXPECT_EQ(statistic(S::slope, x, v, 0), (1.0 - -4.0) / (0 - -1));
}

// The parametric study (run 1, toe over heave of the front left) with `constraints` added.
struct Constrained {
  fs::path path;
  explicit Constrained(const std::string& constraints, const std::string& edit_from = "", const std::string& edit_to = "") {
    const fs::path examples = fs::path(HARDPOINT_SOURCE_DIR) / "examples" / "parametric";
    std::string text = test::slurp(examples / "run01.yaml");
    if (!edit_from.empty()) text = std::regex_replace(text, std::regex(edit_from), edit_to);
    const fs::path dir = fs::temp_directory_path() / ("hp_constraints_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(examples / "model.yaml", dir / "model.yaml", fs::copy_options::overwrite_existing);
    path = dir / "study.yaml";
    std::ofstream(path) << text << "constraints:\n" << constraints;
  }
};

TEST(Constraints, ValuesAreTheBaselinesOwnSweep) {
  const Constrained file(
      "  - {name: toe_static, evaluation: heave, channel: toe_fl, at: static, max: -1}\n"
      "  - {name: toe_at_20, evaluation: heave, channel: toe_fl, at: 20, min: -10, max: 10}\n"
      "  - {name: bump_steer, evaluation: heave, channel: toe_fl, statistic: slope, min: -1e-4, max: 1e-4}\n"
      "  - {name: toe_range, evaluation: heave, channel: toe_fl, statistic: range, max: 0.01, scale: 0.5}\n"
      "  - {name: camber, evaluation: heave, channel: camber_fl, min: -1, type: soft, penalty: 3}\n");
  const StudyProblem p(io::read_study(file.path));
  EXPECT_EQ(p.constraint_count(), 4u);  // the soft one is a penalty
  const Model model = build_model(p.study().baseline);
  SweepSpec heave;
  heave.from = -50, heave.to = 50, heave.step = 5;
  const SweepResult r = run_sweep(model, heave);
  const std::size_t toe = *r.layout.find("toe_fl"), camber = *r.layout.find("camber_fl");
  const std::size_t s = 10;  // heave 0 mm: step 10 of -50:50:5
  ASSERT_EQ(r.at(s, 0), 0.0);
  std::vector<double> x, t, k;
  for (std::size_t i = 0; i < r.rows; ++i) x.push_back(r.at(i, 0)), t.push_back(r.at(i, toe)), k.push_back(r.at(i, camber));
  const auto v = p.constraint_values(p.baseline_genome());
  // The study's sweeps solve to 1e-7 mm, simulate's to 1e-10: channels agree to about 1e-6.
  EXPECT_NEAR(v[0].value, t[s], 1e-6);
  EXPECT_NEAR(v[0].violation, std::max(t[s] + 1, 0.0), 1e-6);
  EXPECT_EQ(v[0].step, s);
  EXPECT_NEAR(v[1].value, t[14], 1e-6);  // heave 20 mm
  EXPECT_NEAR(v[2].value, (t[s + 1] - t[s - 1]) / 10, 1e-6);
  const double range = *std::max_element(t.begin(), t.end()) - *std::min_element(t.begin(), t.end());
  EXPECT_NEAR(v[3].value, range, 1e-6);
  EXPECT_NEAR(v[3].violation, std::max(range - 0.01, 0.0) / 0.5, 1e-5);
  // Every step, min only: the tightest step is the least camber.
  const auto least = std::min_element(k.begin(), k.end());
  EXPECT_NEAR(v[4].value, *least, 1e-6);
  EXPECT_EQ(v[4].step, std::size_t(least - k.begin()));

  // The soft one adds 3 x its violation to the objective; the hard ones come back in order.
  std::vector<double> f(1), g(4);
  auto ws = p.make_workspace();
  p.evaluate(p.baseline_genome(), ws, f, g);
  const StudyProblem plain(io::read_study(fs::path(HARDPOINT_SOURCE_DIR) / "examples" / "parametric" / "run01.yaml"));
  std::vector<double> f0(1);
  auto ws0 = plain.make_workspace();
  plain.evaluate(plain.baseline_genome(), ws0, f0);
  EXPECT_DOUBLE_EQ(f[0], f0[0] + 3 * v[4].violation);
  for (std::size_t h = 0; h < 4; ++h) EXPECT_EQ(g[h], v[h].violation) << h;
}

TEST(Constraints, AnObjectiveBecomesAConstraintAsWritten) {
  // run01's one objective bounded, and a second objective to keep (a study needs one).
  const Constrained file("  - {objective: bump_steer, max: 0.05}\n", "objectives:.*\n.*\n",
                         "objectives:\n  - {name: camber, evaluation: heave, channel: camber_fl, target: 0}\n"
                         "  - {name: bump_steer, evaluation: heave, channel: toe_fl, target: 0}\n");
  const StudyProblem p(io::read_study(file.path));
  ASSERT_EQ(p.objective_count(), 1u);
  EXPECT_EQ(p.study().objectives[0].name, "camber");
  EXPECT_EQ(p.constraint_count(), 1u);
  const StudyProblem plain(io::read_study(fs::path(HARDPOINT_SOURCE_DIR) / "examples" / "parametric" / "run01.yaml"));
  std::vector<double> f(1);
  auto ws = plain.make_workspace();
  plain.evaluate(plain.baseline_genome(), ws, f);
  const auto v = p.constraint_values(p.baseline_genome());
  EXPECT_DOUBLE_EQ(v[0].value, f[0]);  // its fitness as the objective it was
  EXPECT_DOUBLE_EQ(v[0].violation, std::max(f[0] - 0.05, 0.0));
}

// The shipped constrained GT3 case study finds a feasible design soon on seeds 2 and 4, which
// with ranked selection (rank 1: the least infeasible design alone while none is feasible)
// found none in 30,000 evaluations (docs/study.md, "The constrained case study"). Each run
// stops at its first feasible design, which keeps every hard constraint evaluated again.
TEST(Constraints, TheConstrainedCaseStudyFindsAFeasibleDesignOnHardSeeds) {
  const StudyProblem p(io::read_study(fs::path(HARDPOINT_SOURCE_DIR) / "examples" / "gt3" / "case-study-constrained.yaml"));
  for (std::uint64_t seed : {2u, 4u}) {
    genetic::Options o = p.study().ga;
    o.seed = seed;
    o.max_evaluations = 6000;  // seed 4's first feasible design came at 4,200
    o.restarts = {};           // one start: the study's operators, not its restarts
    genetic::Start<3> start;
    start.initial_genomes.push_back(p.baseline_genome());
    const auto first = [](const genetic::GenerationLog& row) {
      return row.feasible > 0 ? genetic::Action::stop : genetic::Action::proceed;
    };
    const auto result = genetic::optimize(p, o, first, start);
    ASSERT_GT(result.best.size(), 0u) << "seed " << seed << ": no feasible design in 6,000 evaluations";
    const auto values = p.constraint_values(result.best.genome(0));
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (p.hard(k)) { EXPECT_EQ(values[k].violation, 0.0) << "seed " << seed << ": " << p.constraint_names()[k]; }
    }
  }
}

}  // namespace
}  // namespace hardpoint::study
