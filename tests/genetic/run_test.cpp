#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "genetic/ga.hpp"
#include "genetic/problems/benchmarks.hpp"
#include "genetic/problems/setups.hpp"
#include "tests/genetic/region_targets.hpp"
#include "tests/genetic/same_run.hpp"
#include "tests/genetic/solids.hpp"

namespace {

using genetic::Gene;
using genetic::Options;
using test::expect_same_run;

// The shape of the suspension study: 3-D genes keyed by name in boxes and spheres, a
// per-thread workspace, an exception for designs that cannot be evaluated. Objective i is
// the distance of gene i from a target; designs with gene 0 above z = 0.5 "cannot assemble".
struct PointsProblem {
  static constexpr std::size_t dimension = 3;
  struct Workspace {
    std::size_t calls = 0;
  };
  struct EvaluationError : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  std::vector<genetic::Locus<3>> loci_{
      {"lower", genetic::Region<3>::box({0, 0, 0}, {1, 1, 1})},
      {"upper", genetic::Region<3>::sphere({0, 0, 0}, 1)},
  };
  std::vector<Gene<3>> targets{{0.2, 0.2, 0.2}, {0.5, 0, 0}};
  bool fail_high = true;

  std::size_t objective_count() const { return 2; }
  const std::vector<genetic::Locus<3>>& loci() const { return loci_; }
  Workspace make_workspace() const { return {}; }
  void evaluate(std::span<const Gene<3>> genome, Workspace& w, std::span<double> f) const {
    ++w.calls;
    if (fail_high && genome[0][2] > 0.5) throw EvaluationError("cannot assemble");
    for (std::size_t i = 0; i < 2; ++i)
      f[i] = std::hypot(genome[i][0] - targets[i][0], genome[i][1] - targets[i][1],
                        genome[i][2] - targets[i][2]);
  }
};
static_assert(genetic::Problem<PointsProblem>);
static_assert(genetic::Problem<genetic::problems::Benchmark>);

// Genes in a hard oblique cylinder, a hard ellipsoid and a hard box less a keep-out sphere
// and cylinder (the crossover and mutation below reach well outside them all); objective i is
// the distance of gene i from a target outside its region. Every evaluated gene is checked
// against the regions' own formulas (tests/genetic/solids.hpp).
struct ShapesProblem : test::RegionTargets {
  ShapesProblem()
      : RegionTargets{{{"cylinder", genetic::Region<3>::cylinder({0, 0, 0}, {1, 2, 1}, 0.3)},
                       {"ellipsoid", genetic::Region<3>::ellipsoid({0, 0, 0}, {1, 0.5, 0.25})},
                       {"packaged", genetic::Region<3>::box({0, 0, 0}, {1, 1, 1}).excluding(
                                        {genetic::Shape<3>::sphere({0.5, 0.5, 0.5}, 0.3),
                                         genetic::Shape<3>::cylinder({0, 0, 0.9}, {1, 1, 0.9}, 0.2)})}},
                      {{2, 0, 0}, {0, 2, 2}, {0.5, 0.5, 0.5}}} {}
  mutable std::atomic<int> outside{0};

  void evaluate(std::span<const Gene<3>> g, Workspace&, std::span<double> f) const {
    const double slack = 1e-9;
    const bool packaged = solids::in_box(g[2], {0, 0, 0}, {1, 1, 1}, slack) &&
                          solids::distance(g[2], {0.5, 0.5, 0.5}) >= 0.3 - slack &&
                          !solids::in_cylinder(g[2], {0, 0, 0.9}, {1, 1, 0.9}, 0.2, -slack);
    if (!solids::in_cylinder(g[0], {0, 0, 0}, {1, 2, 1}, 0.3, slack) ||
        !solids::in_ellipsoid(g[1], {0, 0, 0}, {1, 0.5, 0.25}, slack) || !packaged)
      ++outside;
    for (std::size_t i = 0; i < 3; ++i) f[i] = solids::distance(g[i], targets[i]);
  }
};

Options shapes_options(std::size_t threads) {
  Options o;
  o.selection = genetic::RankedSelection{};
  o.replacement = genetic::SteadyState{.size = 10};
  o.crossover = genetic::BlxVoluminal{.alpha = 2};
  o.mutation = genetic::GaussianMutation{.sigma = 0.3};
  o.mutation_rate = 0.3;
  o.max_generations = 20;
  o.population_size = 30;
  o.threads = threads;
  return o;
}

Options zdt_options(std::size_t threads) {
  genetic::problems::Benchmark zdt1("zdt1");
  Options o = genetic::problems::setup("nsga2", zdt1);
  o.seed = 42;
  o.threads = threads;
  o.max_evaluations = 0;
  o.max_generations = 15;
  return o;
}

// NSGA-III (random parents, SBX, reference-direction niching) on DTLZ2 with 5 objectives.
Options nsga3_options(const genetic::problems::Benchmark& dtlz2, std::size_t threads) {
  Options o = genetic::problems::setup("nsga3", dtlz2);
  o.population_size = 40;
  o.selection = genetic::Tournament{.size = 80, .tournament = 1};
  o.replacement = genetic::Nsga3{.divisions = 2, .inner_divisions = 1};  // 15 + 5 lines
  o.seed = 7;
  o.threads = threads;
  o.max_generations = 15;
  return o;
}

// Differential evolution's variation (its donors drawn by the engine) in the steady state.
Options de_options(std::size_t threads) {
  Options o = zdt_options(threads);
  o.crossover = genetic::DifferentialEvolution{.f = 0.6, .cr = 0.8, .best = 0.3};
  o.mutation_rate = 0.0;
  o.replacement = genetic::SteadyState{.size = 20};
  return o;
}

// Three starts of two generations each, then the kept one continued to generation 15.
Options restart_options(std::size_t threads) {
  Options o = zdt_options(threads);
  o.max_evaluations = 100 * o.population_size;
  o.restarts = {.count = 3, .evaluations = 3 * o.population_size};
  return o;
}

TEST(Run, OneAndThreeThreadsAreBitIdentical) {
  const genetic::problems::Benchmark zdt1("zdt1");
  expect_same_run(genetic::optimize(zdt1, zdt_options(1)), genetic::optimize(zdt1, zdt_options(3)));
  const genetic::problems::Benchmark dtlz2("dtlz2", 5);
  expect_same_run(genetic::optimize(dtlz2, nsga3_options(dtlz2, 1)),
                  genetic::optimize(dtlz2, nsga3_options(dtlz2, 3)));
  expect_same_run(genetic::optimize(zdt1, de_options(1)), genetic::optimize(zdt1, de_options(3)));
  expect_same_run(genetic::optimize(zdt1, restart_options(1)), genetic::optimize(zdt1, restart_options(3)));
}

TEST(Run, ThesisOperatorsOnThreeDimensionalGenesAreBitIdenticalAcrossThreads) {
  PointsProblem problem;
  Options o;  // defaults: tournament, generational, voluminal BLX, Gaussian
  o.selection = genetic::RankedSelection{};
  o.replacement = genetic::SteadyState{.size = 10};
  o.mutation = genetic::GaussianMutation{.sigma = 0.05};
  o.max_generations = 20;
  o.population_size = 30;
  Options three = o;
  three.threads = 3;
  expect_same_run(genetic::optimize(problem, o), genetic::optimize(problem, three));
  // Cylinders, ellipsoids and exclusions too; and no evaluated gene ever left its hard region.
  const ShapesProblem shapes;
  expect_same_run(genetic::optimize(shapes, shapes_options(1)), genetic::optimize(shapes, shapes_options(3)));
  EXPECT_EQ(shapes.outside.load(), 0);
}

// Stopped by the callback in the second start (each start: generations 0, 1 and 2, the callback
// after 0 and 1): the run ends with that start as it is, listed as kept.
TEST(Run, RestartsStoppedDuringAStartEndWithIt) {
  const genetic::problems::Benchmark zdt1("zdt1");
  int calls = 0;
  const auto r = genetic::optimize(zdt1, restart_options(1), [&](const genetic::GenerationLog&) {
    return ++calls == 3 ? genetic::Action::stop : genetic::Action::proceed;
  });
  EXPECT_EQ(r.summary.stop_reason, genetic::StopReason::callback);
  ASSERT_EQ(r.restarts.size(), 2u);
  EXPECT_FALSE(r.restarts[0].kept);
  EXPECT_TRUE(r.restarts[1].kept);
  EXPECT_EQ(r.restarts[0].generations, 2u);
  EXPECT_EQ(r.restarts[1].generations, 0u);
  EXPECT_EQ(r.log.size(), 1u);
  EXPECT_EQ(r.restarts[1].seed, genetic::restart_seed(restart_options(1).seed, 1));
}

// A batch evaluator that splits each generation as processes would (uneven slices, the last
// first, each on its own ThreadEvaluator) changes nothing, and sees every evaluation.
TEST(Run, BatchEvaluatorSplittingTheBatchIsBitIdentical) {
  struct Sliced final : genetic::Evaluator<PointsProblem> {
    explicit Sliced(const PointsProblem& p) : a(p, 1), b(p, 2) {}
    void evaluate(const genetic::Batch<3>& batch) override {
      const std::size_t cut = batch.size() / 3;
      b.evaluate(batch.slice(cut, batch.size() - cut));
      a.evaluate(batch.slice(0, cut));
      evaluations += batch.size();
    }
    genetic::ThreadEvaluator<PointsProblem> a, b;
    std::size_t evaluations = 0;
  };
  PointsProblem problem;
  Options o;
  o.max_generations = 12;
  o.population_size = 31;
  Sliced sliced(problem);
  const auto split = genetic::optimize(problem, o, {}, {}, &sliced);
  expect_same_run(genetic::optimize(problem, o), split);
  EXPECT_EQ(sliced.evaluations, split.summary.evaluations);
  EXPECT_GT(split.summary.failed_evaluations, 0u);  // infeasible ones cross the split too
}

// Runs `options` whole, and stopped at generation 6 with a checkpoint then resumed from it.
template <class P, class MakeOptions>
void expect_resume_equals_uninterrupted(const P& problem, MakeOptions options) {
  const auto path = std::filesystem::path(HARDPOINT_BINARY_DIR) / "genetic_resume_test.checkpoint";
  const auto whole = genetic::optimize(problem, options(1));

  Options first = options(2);
  first.checkpoint_path = path.string();
  const auto stopped = genetic::optimize(problem, first, [](const genetic::GenerationLog& row) {
    return row.generation == 6 ? genetic::Action::stop : genetic::Action::proceed;  // e.g. Ctrl-C
  });
  EXPECT_EQ(stopped.summary.stop_reason, genetic::StopReason::callback);
  EXPECT_EQ(stopped.summary.generations, 6u);

  genetic::Start<P::dimension> start;
  start.resume_from = path;
  const auto resumed = genetic::optimize(problem, options(1), {}, start);
  expect_same_run(whole, resumed);
  EXPECT_EQ(resumed.summary.stop_reason, genetic::StopReason::generations);
  std::filesystem::remove(path);
}

TEST(Run, ResumedRunEqualsUninterrupted) {
  expect_resume_equals_uninterrupted(genetic::problems::Benchmark("zdt1"), zdt_options);
  const genetic::problems::Benchmark dtlz2("dtlz2", 5);
  expect_resume_equals_uninterrupted(dtlz2, [&](std::size_t threads) { return nsga3_options(dtlz2, threads); });
  expect_resume_equals_uninterrupted(ShapesProblem{}, shapes_options);
  expect_resume_equals_uninterrupted(genetic::problems::Benchmark("zdt1"), de_options);
  expect_resume_equals_uninterrupted(genetic::problems::Benchmark("zdt1"), restart_options);  // stopped in the continuation
}

TEST(Run, CheckpointErrorsNameFileLineAndExpectation) {
  const genetic::problems::Benchmark zdt1("zdt1");
  const auto path = std::filesystem::path(HARDPOINT_BINARY_DIR) / "genetic_bad.checkpoint";
  Options o = zdt_options(1);
  o.max_generations = 1;
  o.checkpoint_path = path.string();
  genetic::optimize(zdt1, o);
  genetic::Start<1> start;
  start.resume_from = path;

  Options other_seed = zdt_options(1);
  other_seed.seed = 43;
  try {
    genetic::optimize(zdt1, other_seed, {}, start);
    ADD_FAILURE() << "a checkpoint of another seed was accepted";
  } catch (const genetic::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + " line 2: expected seed 43, got 42"),
              std::string::npos)
        << e.what();
  }

  std::ofstream(path) << "hardpoint-genetic-checkpoint 3\nseed 42\nproblem 0\nshape 1 30 2 0 100\nlog 1\nrow 0 x\n";
  try {
    genetic::optimize(zdt1, zdt_options(1), {}, start);
    ADD_FAILURE() << "a truncated checkpoint was accepted";
  } catch (const genetic::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("line 6: expected 'row' and 6 integers"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Run, InfeasibleIndividualsAreCountedAndRankedLast) {
  PointsProblem problem;
  Options o;
  o.population_size = 40;
  o.max_generations = 5;
  o.mutation = genetic::GaussianMutation{.sigma = 0.05};
  const auto result = genetic::optimize(problem, o);
  const auto& pop = result.population;
  std::size_t infeasible = 0;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    // Infeasible exactly when the problem throws.
    EXPECT_EQ(!pop.feasible[i], pop.genome(i)[0][2] > 0.5);
    if (pop.feasible[i]) continue;
    ++infeasible;
    for (std::size_t j = 0; j < pop.size(); ++j)
      if (pop.feasible[j]) {
        EXPECT_GT(pop.rank[i], pop.rank[j]);
      }
  }
  // Half the initial box lies above z = 0.5: P(no failure among 40) = 2^-40.
  EXPECT_GT(result.log.front().failed_evaluations, 0u);
  EXPECT_EQ(result.log.front().feasible, 40 - result.log.front().failed_evaluations);
  EXPECT_EQ(result.log.back().feasible, pop.size() - infeasible);
  for (const auto& row : result.log) {
    EXPECT_TRUE(std::isfinite(row.best_fitness) && std::isfinite(row.mean_fitness) &&
                std::isfinite(row.fitness_std));
    EXPECT_TRUE(std::isfinite(row.selection_pressure));
  }
}

TEST(Run, OtherExceptionsPropagate) {
  struct Broken : PointsProblem {
    void evaluate(std::span<const Gene<3>>, Workspace&, std::span<double>) const {
      throw std::logic_error("bug in the model");
    }
  };
  Options o;
  o.threads = 2;
  EXPECT_THROW(genetic::optimize(Broken{}, o), std::logic_error);
}

TEST(Run, EvaluationBudgetIsNeverExceeded) {
  PointsProblem problem;
  problem.fail_high = false;
  Options o;
  o.population_size = 20;
  o.replacement = genetic::SteadyState{.size = 6};
  o.max_generations = 0;
  o.max_evaluations = 100;
  const auto result = genetic::optimize(problem, o);
  // 20 initial + 6 per generation: 13 generations reach 98, a 14th would make 104.
  EXPECT_EQ(result.summary.generations, 13u);
  EXPECT_EQ(result.summary.evaluations, 98u);
  EXPECT_EQ(result.summary.stop_reason, genetic::StopReason::evaluations);
}

TEST(Run, ElitistReplacementsNeverLoseTheBest) {
  PointsProblem problem;
  for (const genetic::Replacement replacement : {genetic::Replacement{genetic::SteadyState{.size = 5}},
                                                 genetic::Replacement{genetic::Elitist{.size = 5}}}) {
    Options o;
    o.population_size = 20;
    o.replacement = replacement;
    o.mutation = genetic::GaussianMutation{.sigma = 0.05};
    o.max_generations = 30;
    const auto result = genetic::optimize(problem, o);
    // Both keep the best parents by overall fitness, so the best can only improve.
    for (std::size_t g = 1; g < result.log.size(); ++g)
      EXPECT_LE(result.log[g].best_fitness, result.log[g - 1].best_fitness)
          << genetic::name(replacement) << " " << g;
  }
}

TEST(Run, StallAndGenerationRules) {
  PointsProblem problem;
  problem.fail_high = false;
  Options o;
  o.population_size = 10;
  o.replacement = genetic::Elitist{};
  o.mutation_rate = 0.0;
  o.crossover = genetic::UniformCrossover{};  // recombines existing genes only
  o.max_generations = 1000;
  o.stall_generations = 5;
  const auto result = genetic::optimize(problem, o);
  EXPECT_EQ(result.summary.stop_reason, genetic::StopReason::stall);
  const auto& log = result.log;
  EXPECT_EQ(log.back().best_fitness, log[log.size() - 6].best_fitness);
  EXPECT_LT(log.size(), 1000u);
}

TEST(Run, GenerationAndWallTimeRules) {
  PointsProblem problem;
  Options o;
  o.max_generations = 7;
  const auto result = genetic::optimize(problem, o);
  EXPECT_EQ(result.summary.stop_reason, genetic::StopReason::generations);
  EXPECT_EQ(result.log.size(), 8u);  // generations 0..7
  EXPECT_EQ(result.summary.evaluations, 8 * o.population_size);
  o.max_generations = 0;
  o.max_seconds = 1e-9;  // already over once the initial population is evaluated
  const auto timed = genetic::optimize(problem, o);
  EXPECT_EQ(timed.summary.stop_reason, genetic::StopReason::wall_time);
  EXPECT_EQ(timed.summary.generations, 0u);
}

TEST(Run, InitialGenomesJoinThePopulation) {
  PointsProblem problem;
  problem.fail_high = false;
  Options o;
  o.max_generations = 1;
  genetic::Start<3> start;
  start.initial_genomes = {problem.targets};  // the optimum: both distances 0
  const auto result = genetic::optimize(problem, o, {}, start);
  EXPECT_EQ(result.log.front().best_fitness, 0.0);
  start.initial_genomes = {{{0, 0, 0}}};
  EXPECT_THROW(genetic::optimize(problem, o, {}, start), std::invalid_argument);
}

TEST(Run, ConvergenceIsTheFirstGenerationWithinOnePercentOfTheFinalBest) {
  std::vector<genetic::GenerationLog> log(5);
  const double best[] = {10, 5, 1.011, 1.009, 1.0};
  for (std::size_t g = 0; g < 5; ++g) {
    log[g].generation = g;
    log[g].best_ever_fitness = best[g];
  }
  EXPECT_EQ(genetic::convergence(log).generation, 3u);  // 1.009 <= 1.01 * 1.0 < 1.011
  EXPECT_EQ(genetic::stalled_generations(log), 0u);
}

TEST(Options, ValidateNamesTheBadField) {
  Options o;
  o.selection = genetic::Tournament{.tournament = 0};
  try {
    o.validate();
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("selection.tournament"), std::string::npos) << e.what();
  }
  o = Options{};
  o.replacement = genetic::Elitist{.size = o.population_size};  // would keep every parent
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = Options{};
  o.crossover = genetic::Sbx{.eta = -1};
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = Options{};
  o.crossover = genetic::DifferentialEvolution{.cr = NAN};
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.crossover = genetic::DifferentialEvolution{.f = 3};
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.crossover = genetic::DifferentialEvolution{};
  o.population_size = 3;  // a target and three other members
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = Options{};
  o.max_evaluations = 1000;
  o.restarts = {.count = 4, .evaluations = 250};  // no evaluations left to continue
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.restarts.evaluations = 50;  // below the population
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = Options{};
  o.mutation_rate = NAN;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o = Options{};
  o.max_generations = 0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  EXPECT_NO_THROW(Options{}.validate());
}

TEST(Options, OperatorsByName) {
  EXPECT_TRUE(std::holds_alternative<genetic::BlxVoluminal>(
      genetic::parse<genetic::Crossover>("blx_voluminal", "crossover")));
  EXPECT_TRUE(std::holds_alternative<genetic::SteadyState>(
      genetic::parse<genetic::Replacement>("steady_state", "replacement")));
  EXPECT_TRUE(std::holds_alternative<genetic::Nsga3>(genetic::parse<genetic::Replacement>("nsga3", "replacement")));
  for (std::string_view n : genetic::operator_names<genetic::Selection>())
    EXPECT_EQ(genetic::name(genetic::parse<genetic::Selection>(n, "selection")), n);
  try {
    genetic::parse<genetic::Mutation>("gauss", "mutation");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown mutation 'gauss'; valid: uniform, gaussian, polynomial");
  }
}

}  // namespace
