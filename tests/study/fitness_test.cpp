// Objective fitness (thesis eq. 30) by hand on a design whose channel is known exactly: the
// planar double wishbone has zero toe at every heave step (tests/kinematics/test_models.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "../kinematics/test_models.hpp"
#include "io/study_file.hpp"
#include "kinematics/registry.hpp"
#include "study/study.hpp"

namespace hardpoint::study {
namespace {

Study planar_study(Objective o) {
  Study s;
  s.name = "planar";
  s.baseline = test::Planar{}.spec();
  DesignVariable v;
  v.name = "UPRI_TiePnt";
  v.axle = Axle::Front;
  const Vec3 p = at(s.baseline.axle(Axle::Front).left, "UPRI_TiePnt");
  v.region = genetic::Region<3>::sphere({p.x(), p.y(), p.z()}, 5);
  s.design = {v};
  s.evaluations = {{"heave", SweepSpec{Motion::Heave, -40, 40, 10, {}, {}, {}}, {}, {}}};
  o.name = "toe";
  o.channel = "toe_fl";
  s.objectives = {o};
  return s;
}

double fitness_of_baseline(const Objective& o) {
  const StudyProblem p(planar_study(o));
  auto ws = p.make_workspace();
  double f = 0;
  const auto g = p.baseline_genome();
  p.evaluate(g, ws, std::span<double>(&f, 1));
  return f;
}

TEST(Fitness, ConstantTargetAndWeight) {
  Objective o;
  o.target.value = 0.5;
  o.weight.value = 2;
  o.scaling = 3;
  // toe = 0 at all 9 steps: sqrt(9 (0.5 * 2)^2 / 9) * 3 = 3.
  EXPECT_NEAR(fitness_of_baseline(o), 3.0, 1e-9);
}

TEST(Fitness, FalloffWeightsTheStepsByHand) {
  Objective o;
  o.target.value = 1;
  o.weight.kind = Weight::Kind::Falloff;
  o.weight.value = 20;
  double sum = 0;
  for (double x = -40; x <= 40; x += 10) sum += std::exp(-std::pow(x / 20, 2));  // (1 * w)^2
  EXPECT_NEAR(fitness_of_baseline(o), std::sqrt(sum / 9), 1e-9);
}

TEST(Fitness, OneSidedPenaltiesCountOnlyTheirSide) {
  Objective o;
  o.target.value = 0.5;  // toe (0) is below the target
  o.penalty = Objective::Penalty::Above;
  EXPECT_EQ(fitness_of_baseline(o), 0.0);
  o.penalty = Objective::Penalty::Below;
  EXPECT_NEAR(fitness_of_baseline(o), 0.5, 1e-9);
}

TEST(Fitness, TableTargetIsInterpolatedAndStaticTargetRemovesTheOffset) {
  Objective o;
  o.target.kind = Target::Kind::Table;
  o.target.table = {{-40, -4}, {40, 4}};  // target = x / 10 at x = -40..40
  double sum = 0;
  for (double x = -40; x <= 40; x += 10) sum += (x / 10) * (x / 10);
  EXPECT_NEAR(fitness_of_baseline(o), std::sqrt(sum / 9), 1e-9);
  o.target.kind = Target::Kind::Static;  // own static toe (0) + 0: nothing to pay
  o.target.value = 0;
  EXPECT_NEAR(fitness_of_baseline(o), 0.0, 1e-9);
}

TEST(StudyErrors, UnknownChannelAndUncoveredTablesAreNamed) {
  Objective o;
  o.channel = "toe_fx";
  Study s = planar_study(o);
  s.objectives[0].channel = "toe_fx";
  try {
    StudyProblem p(s);
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("objective toe: unknown channel 'toe_fx' in evaluation heave"), std::string::npos)
        << e.what();
  }
  s.objectives[0].channel = "toe_fl";
  s.objectives[0].weight.kind = Weight::Kind::Table;
  s.objectives[0].weight.table = {{-20, 1}, {40, 1}};
  try {
    StudyProblem p(s);
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("the weight table covers -20 to 40 but evaluation heave runs from -40 to 40"),
              std::string::npos)
        << e.what();
  }
}

TEST(StudyErrors, RegionWithoutTheBaselinePointIsAWarning) {
  Study s = planar_study({});
  s.design[0].region = genetic::Region<3>::box({0, 0, 0}, {1, 1, 1});
  const StudyProblem p(s);
  ASSERT_EQ(p.warnings().size(), 1u);
  EXPECT_NE(p.warnings()[0].find("UPRI_TiePnt_front: the region does not contain the baseline point"), std::string::npos);
}

TEST(Infeasible, ADesignThatCannotBeAssembledThrowsTheGeneticLibrarysError) {
  const StudyProblem p(planar_study({}));
  auto ws = p.make_workspace();
  auto g = p.baseline_genome();
  g[0] = {0, 675, 300};  // on the kingpin axis, midway between the ball joints: no steering arm
  double f = 0;
  EXPECT_THROW(p.evaluate(g, ws, std::span<double>(&f, 1)), Infeasible);
}

}  // namespace
}  // namespace hardpoint::study

namespace hardpoint::study {
namespace {

TEST(Design, SymmetricVariablesMirrorAndOneSidedOnesMoveOnlyTheirSide) {
  Study s = planar_study({});
  s.design[0].symmetric = false;
  s.design[0].side = Side::Right;
  const Vec3 right0 = mirror(at(s.baseline.axle(Axle::Front).left, "UPRI_TiePnt"));
  s.design[0].region = genetic::Region<3>::sphere({right0.x(), right0.y(), right0.z()}, 5);
  const StudyProblem p(s);
  EXPECT_EQ(p.loci()[0].key, "UPRI_TiePnt_front_right");
  const genetic::Gene<3> moved{right0.x() + 1, right0.y() - 2, right0.z() + 3};
  const ModelSpec d = p.design(std::vector<genetic::Gene<3>>{moved});
  EXPECT_EQ(at(d.axle(Axle::Front).hardpoints(Side::Right), "UPRI_TiePnt"), Vec3(moved[0], moved[1], moved[2]));
  EXPECT_EQ(at(d.axle(Axle::Front).hardpoints(Side::Left), "UPRI_TiePnt"), mirror(right0));

  const StudyProblem sym(planar_study({}));
  const genetic::Gene<3> left{1, 700, 200};
  const ModelSpec e = sym.design(std::vector<genetic::Gene<3>>{left});
  EXPECT_EQ(at(e.axle(Axle::Front).hardpoints(Side::Right), "UPRI_TiePnt"), Vec3(1, -700, 200));
}

}  // namespace
}  // namespace hardpoint::study

namespace hardpoint::study {
namespace {

// Sweeps every evaluation of the GT3 case study with options `a` and with `b` on the designs
// drawn like the GA's initial population from `seed` (1 to 8, with `baseline` the baseline
// first) that assemble, and expects every finite column of b's sweep within
// allowed(column, b's value) of a's; `each` also sees both sweeps. Returns how many designs.
int expect_sweeps_agree(std::uint64_t seed, bool baseline, const SweepOptions& a, const SweepOptions& b,
                        const std::function<double(const std::string&, double)>& allowed,
                        const std::function<void(const SweepResult&, const SweepResult&)>& each = {}) {
  const StudyProblem p(io::read_study(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/case-study.yaml"));
  std::vector<StudyProblem::Gene> genome = p.baseline_genome();
  int designs = 0;
  for (std::size_t k = baseline ? 0 : 1; k <= 8; ++k) {
    if (k > 0) genetic::sample_genome(p.loci(), seed, k, std::span(genome));
    Model model;
    try {
      model = build_model(p.design(genome));
    } catch (const ModelError&) {
      continue;
    }
    ++designs;
    for (const Evaluation& e : p.study().evaluations) {
      const SweepResult ra = run_sweep(model, e.sweep, a), rb = run_sweep(model, e.sweep, b);
      if (each) each(ra, rb);
      if (ra.rows != rb.rows) {
        ADD_FAILURE() << "design " << k << " " << e.name << ": " << ra.rows << " rows against " << rb.rows;
        continue;
      }
      for (std::size_t i = 0; i < ra.rows; ++i)
        for (std::size_t c = 1; c < ra.layout.columns.size(); ++c) {
          const double exact = rb.at(i, c);
          if (!std::isfinite(exact)) continue;
          EXPECT_NEAR(ra.at(i, c), exact, allowed(ra.layout.columns[c], exact))
              << "design " << k << " " << e.name << " row " << i << " " << ra.layout.columns[c];
        }
    }
  }
  return designs;
}

// The study's looser solver tolerance against the 1e-10 mm of simulate, over every column of
// the GT3 case study's four sweeps, on the baseline and on designs drawn like the GA's initial
// population: far below what an engineer reads, 1e-6 deg, 1e-4 mm, 1e-4 % (anti-features) and
// 1e-6 relative for the ratios, on values of a car's size. Beyond that size (a centre metres
// away, where nearly parallel lines meet) the channel is as good to 1e-5 of its value.
TEST(SolverTolerance, TheStudysToleranceKeepsEveryChannelWellBelowWhatIsRead) {
  const StudyProblem p(io::read_study(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/case-study.yaml"));
  ASSERT_EQ(p.study().evaluation.solver_tolerance, EvaluationOptions{}.solver_tolerance);
  SweepOptions loose, tight;
  loose.solver.tolerance = p.study().evaluation.solver_tolerance;
  ASSERT_GT(loose.solver.tolerance, 100 * tight.solver.tolerance);
  // unit -> (what is read, a car's size)
  const std::map<std::string, std::pair<double, double>> bound{
      {"deg", {1e-6, 90}}, {"mm", {1e-4, 5000}}, {"%", {1e-4, 200}}, {"-", {1e-6, 1}}};
  const auto allowed = [&](const std::string& column, double exact) {
    const auto [read, size] = bound.at(std::string(column_unit(*find_column(column))));
    return std::abs(exact) <= size ? read * std::max(1.0, size == 1 ? std::abs(exact) : 1.0) : 1e-5 * std::abs(exact);
  };
  EXPECT_GE(expect_sweeps_agree(1, true, loose, tight, allowed), 5);
}

// The sweeps' mirror shortcut (tests/kinematics/symmetry_test.cpp) on designs drawn like the
// GA's initial population (every GT3 design variable is symmetric): taken on both axles, and
// every column equal to the full solve's to the solver tolerance times 1e4 (the derivation is
// in symmetry_test.cpp).
TEST(MirrorShortcut, DrawnSymmetricDesignsEqualTheirFullSolve) {
  SweepOptions with, without;
  without.mirror = false;
  const double tolerance = 1e4 * with.solver.tolerance;
  const auto allowed = [&](const std::string&, double exact) { return tolerance * (1 + std::abs(exact)); };
  const auto each = [](const SweepResult& a, const SweepResult& b) {
    EXPECT_EQ(a.mirrored, (std::array<bool, 2>{true, true}));
    EXPECT_EQ(a.failures.size(), b.failures.size());
  };
  EXPECT_GE(expect_sweeps_agree(2, false, with, without, allowed, each), 5);
}

}  // namespace
}  // namespace hardpoint::study
