// Constraints (Deb's feasibility rules in every selection and replacement operator), the ways
// objectives combine, the best design ever evaluated and the archive of non-dominated ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <vector>

#include "genetic/ga.hpp"

namespace {

using genetic::Gene;
using genetic::Options;
using genetic::Population;

// Hand-made: 2 objectives, 1 constraint (violation max(0, g)):
//   0 (1, 1) g = 3     infeasible, violation 3
//   1 (9, 9) g = -1    feasible, the worst objectives
//   2 (0, 0) g = 0.5   infeasible, violation 0.5: the best objectives of all
//   3 (5, 5) g = 0     feasible (on the boundary)
//   4 not evaluated    (the problem threw)
//   5 (2, 2) g = 0.5   infeasible, violation 0.5 (ties with 2)
Population<1> constrained() {
  Population<1> pop;
  pop.loci = 1, pop.objectives = 2, pop.constraints = 1;
  pop.resize(6);
  const double f[6][3] = {{1, 1, 3}, {9, 9, -1}, {0, 0, 0.5}, {5, 5, 0}, {0, 0, 0}, {2, 2, 0.5}};
  for (std::size_t i = 0; i < 6; ++i) {
    pop.objective_values[2 * i] = f[i][0];
    pop.objective_values[2 * i + 1] = f[i][1];
    pop.constraint_values[i] = f[i][2];
    pop.evaluated[i] = i != 4;
  }
  genetic::Ranker rank;
  rank(pop);
  return pop;
}

TEST(Feasibility, RanksFeasibleFirstThenInfeasibleByViolation) {
  const auto pop = constrained();
  // Feasible 3 dominates feasible 1: ranks 1 and 2. Then violation 0.5 (2 and 5 share a rank),
  // 3, and the one not evaluated last.
  EXPECT_EQ(pop.rank, (std::vector<std::size_t>{4, 2, 3, 1, 5, 3}));
  EXPECT_EQ(pop.violation, (std::vector<double>{3, 0, 0.5, 0, genetic::infinity, 0.5}));
  EXPECT_EQ(pop.feasible, (std::vector<std::uint8_t>{0, 1, 0, 1, 0, 0}));
  EXPECT_EQ(pop.fitness[2], 0.0);  // an infeasible design keeps its overall fitness
  std::vector<std::size_t> order;
  for (auto ordering : {genetic::Ordering::overall, genetic::Ordering::pareto}) {
    genetic::sort_best_first(pop, ordering, order);
    EXPECT_EQ(order, (std::vector<std::size_t>{3, 1, 2, 5, 0, 4}));
  }
}

// Rank 1 of the hand-made population is design 3 alone (2 of 6 are feasible): the fill adds the
// rest in Deb's order (order {3, 1, 2, 5, 0, 4}) until the group holds `fill`, never the design
// that was not evaluated (4), and nothing once `fill` designs are feasible or when the problem
// has no constraints.
TEST(Feasibility, RankedSelectionFillsItsGroupByTheConstrainedOrderWhileFewAreFeasible) {
  const auto pop = constrained();
  std::vector<std::size_t> order, group;
  genetic::sort_best_first(pop, genetic::Ordering::overall, order);
  genetic::Random random(1, 1, 0, genetic::Stream::selection);
  const auto select = [&](std::size_t ranks, std::size_t fill) {
    genetic::select_parents(pop, genetic::RankedSelection{.ranks = ranks, .fill = fill}, genetic::Ordering::overall,
                            order, random, group);
    return group;
  };
  EXPECT_EQ(select(1, 3), (std::vector<std::size_t>{3, 1, 2}));           // the feasible 1, then violation 0.5
  EXPECT_EQ(select(1, 4), (std::vector<std::size_t>{3, 1, 2, 5}));        // 5 ties 2 (0.5) and is worse (2, 2)
  EXPECT_EQ(select(1, 10), (std::vector<std::size_t>{3, 1, 2, 5, 0}));    // every evaluated one, 4 never
  EXPECT_EQ(select(3, 4), (std::vector<std::size_t>{1, 2, 3, 5}));        // ranks 1-3 already hold 4
  EXPECT_EQ(select(1, 2), (std::vector<std::size_t>{3}));                 // 2 feasible: no fill
  EXPECT_EQ(select(1, 0), (std::vector<std::size_t>{3}));
  // Unconstrained, (1, 1) dominates (2, 2) dominates (3, 3): rank 1 alone, whatever the fill.
  Population<1> plain;
  plain.loci = 1, plain.objectives = 2;
  plain.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    plain.objective_values[2 * i] = plain.objective_values[2 * i + 1] = 1.0 + i;
    plain.evaluated[i] = 1;
  }
  genetic::Ranker rank;
  rank(plain);
  genetic::sort_best_first(plain, genetic::Ordering::overall, order);
  genetic::select_parents(plain, genetic::RankedSelection{.ranks = 1, .fill = 10}, genetic::Ordering::overall, order,
                          random, group);
  EXPECT_EQ(group, (std::vector<std::size_t>{0}));
}

TEST(Feasibility, EverySelectionPrefersTheFeasible) {
  const auto pop = constrained();
  std::vector<std::size_t> order, group;
  genetic::sort_best_first(pop, genetic::Ordering::overall, order);
  genetic::Random random(1, 1, 0, genetic::Stream::selection);
  genetic::select_parents(pop, genetic::Truncation{.size = 3}, genetic::Ordering::overall, order, random, group);
  EXPECT_EQ(group, (std::vector<std::size_t>{3, 1, 2}));
  genetic::select_parents(pop, genetic::RankedSelection{.ranks = 1, .fill = 0}, genetic::Ordering::overall, order,
                          random, group);
  EXPECT_EQ(group, (std::vector<std::size_t>{3}));
  // Binary tournaments between the feasible (9, 9) and the infeasible (0, 0) alone: two
  // contestants drawn with replacement differ half the time, and then the feasible one wins;
  // so it wins 3/4 of 400 (by fitness alone it would win 1/4).
  Population<1> two = pop.shape();
  two.resize(2);
  two.copy_from(pop, 1, 0);
  two.copy_from(pop, 2, 1);
  group.clear();
  genetic::select_parents(two, genetic::Tournament{.size = 400, .tournament = 2}, genetic::Ordering::overall, order,
                          random, group);
  EXPECT_GT(std::count(group.begin(), group.end(), 0u), 250);
  EXPECT_TRUE(genetic::better(pop, genetic::Ordering::overall, 1, 2));  // feasible (9, 9) beats infeasible (0, 0)
  EXPECT_TRUE(genetic::better(pop, genetic::Ordering::overall, 5, 0));  // violation 0.5 beats 3
  EXPECT_TRUE(genetic::better(pop, genetic::Ordering::overall, 2, 5));  // equal violation: by fitness
  EXPECT_TRUE(genetic::better(pop, genetic::Ordering::overall, 0, 4));  // any evaluation beats a failed one
}

TEST(Feasibility, EveryReplacementDropsTheFailedAndTheMostViolatingFirst) {
  auto parents = constrained();
  for (std::size_t i = 0; i < parents.size(); ++i) parents.genome(i)[0] = {double(i)};  // ids 0..5
  // Offspring 10: feasible (3, 3); 11: the best objectives (0, 0) but violation 0.1.
  Population<1> offspring = parents.shape();
  offspring.resize(2);
  const double f[2][3] = {{3, 3, -2}, {0, 0, 0.1}};
  for (std::size_t i = 0; i < 2; ++i) {
    offspring.genome(i)[0] = {double(10 + i)};
    offspring.objectives_of(i)[0] = f[i][0], offspring.objectives_of(i)[1] = f[i][1];
    offspring.constraint_values[i] = f[i][2];
    offspring.evaluated[i] = 1;
  }
  // The parents each replacement keeps by the rules: steady state and elitist replace the
  // failed 4 and the violation-3 0; ranked keeps rank 1 (3); NSGA-II and III keep the feasible
  // 1 and 3 and three feasible offspring, and then the least violation (offspring 11).
  const std::vector<std::pair<genetic::Replacement, std::vector<double>>> cases{
      {genetic::Generational{}, {}},
      {genetic::SteadyState{.size = 2}, {1, 2, 3, 5}},
      {genetic::Elitist{.size = 4}, {1, 2, 3, 5}},
      {genetic::RankedReplacement{.size = 1}, {3}},
      {genetic::Nsga2{}, {1, 3}},
      {genetic::Nsga3{}, {1, 3}}};
  for (const auto& [replacement, kept] : cases)
    for (auto ordering : {genetic::Ordering::overall, genetic::Ordering::pareto}) {
      auto pop = parents;
      genetic::Ranker rank;
      genetic::ReplacementScratch<1> scratch;
      genetic::Random random(1, 1, 0, genetic::Stream::replacement);
      Population<1> children = parents.shape();
      children.resize(genetic::offspring_count(pop, replacement));
      for (std::size_t i = 0; i < children.size(); ++i) children.copy_from(offspring, i % 2, i);
      genetic::assess(children, {});
      genetic::replace(pop, children, replacement, ordering, rank, scratch, random);
      std::vector<double> parents_left, offspring_left;
      for (std::size_t i = 0; i < pop.size(); ++i)
        (pop.genome(i)[0][0] < 10 ? parents_left : offspring_left).push_back(pop.genome(i)[0][0]);
      std::sort(parents_left.begin(), parents_left.end());
      const std::string what = std::string(genetic::name(replacement)) + " by " + std::string(genetic::name(ordering));
      EXPECT_EQ(parents_left, kept) << what;
      EXPECT_NE(std::find(offspring_left.begin(), offspring_left.end(), 10.0), offspring_left.end()) << what;
      if (std::holds_alternative<genetic::Nsga2>(replacement) || std::holds_alternative<genetic::Nsga3>(replacement)) {
        EXPECT_EQ(std::count(offspring_left.begin(), offspring_left.end(), 11.0), 1) << what;
      }
    }
}

TEST(Overall, MeanMaxAndAugmentedChebyshevByHand) {
  const std::vector<double> f{1, 4, 2};
  EXPECT_DOUBLE_EQ(genetic::Overall{}(f), 7.0 / 3);
  const genetic::Overall max{.kind = genetic::Overall::Kind::max, .weights = {}};
  EXPECT_EQ(max(f), 4.0);
  // max(2 * 1, 0.5 * 4, 1 * 2) = 2, plus 0.01 * (2 + 2 + 2).
  const genetic::Overall chebyshev{.kind = genetic::Overall::Kind::chebyshev, .weights = {2, 0.5, 1}, .rho = 0.01};
  EXPECT_DOUBLE_EQ(chebyshev(f), 2.06);
  // The augmentation breaks a tie of the maximum: (2, 1) and (2, 2) share max 2.
  const genetic::Overall plain{.kind = genetic::Overall::Kind::chebyshev, .weights = {}};
  EXPECT_LT(plain(std::vector<double>{2, 1}), plain(std::vector<double>{2, 2}));
  EXPECT_THROW(chebyshev.validate(2), std::invalid_argument);  // 3 weights for 2 objectives
  EXPECT_THROW((genetic::Overall{.kind = genetic::Overall::Kind::mean, .weights = {1}}.validate()), std::invalid_argument);
  EXPECT_THROW((genetic::Overall{.kind = genetic::Overall::Kind::chebyshev, .weights = {0, 0}}.validate()),
               std::invalid_argument);
  EXPECT_THROW((genetic::Overall{.kind = genetic::Overall::Kind::chebyshev, .weights = {}, .rho = std::nan("")}.validate()),
               std::invalid_argument);
}

// Two objectives on one 2-D gene, x in [0, 4]^2: f = (x0, x1), feasible where
// x0 + x1 >= 2 (g = 2 - x0 - x1; `need` other than 2); designs with x0 > 3.5 cannot be evaluated. Every evaluation
// is recorded (a mutex: the runs below check what the archive and the best were chosen from).
struct Constrained {
  static constexpr std::size_t dimension = 2;
  struct Workspace {};
  struct EvaluationError : std::exception {};
  std::vector<genetic::Locus<2>> loci_{{"x", genetic::Region<2>::box({0, 0}, {4, 4})}};
  mutable std::mutex mutex;
  mutable std::vector<std::vector<double>> seen;  // feasible evaluations: f0, f1
  bool record = false;
  double need = 2;  // feasible where x0 + x1 >= need

  std::size_t objective_count() const { return 2; }
  std::size_t constraint_count() const { return 1; }
  const std::vector<genetic::Locus<2>>& loci() const { return loci_; }
  Workspace make_workspace() const { return {}; }
  void evaluate(std::span<const Gene<2>> g, Workspace&, std::span<double> f, std::span<double> c) const {
    if (g[0][0] > 3.5) throw EvaluationError{};
    f[0] = g[0][0], f[1] = g[0][1];
    c[0] = need - g[0][0] - g[0][1];
    if (record && c[0] <= 0) {
      std::lock_guard lock(mutex);
      seen.push_back({f[0], f[1]});
    }
  }
};
static_assert(genetic::Problem<Constrained>);

Options constrained_options(std::size_t threads) {
  Options o;
  o.population_size = 20;
  o.max_generations = 30;
  o.replacement = genetic::Generational{};
  o.mutation = genetic::UniformMutation{.half_width = 2};
  o.mutation_rate = 1;
  o.archive_size = 8;
  o.threads = threads;
  o.seed = 5;
  return o;
}

void expect_same(const Population<2>& a, const Population<2>& b) {
  EXPECT_EQ(a.genes, b.genes);
  EXPECT_EQ(a.objective_values, b.objective_values);
  EXPECT_EQ(a.constraint_values, b.constraint_values);
  EXPECT_EQ(a.fitness, b.fitness);
}

TEST(BestEver, AGenerationalRunReportsTheBestDesignEverEvaluated) {
  Constrained problem;
  problem.record = true;
  const auto result = genetic::optimize(problem, constrained_options(1));
  // Every design is drawn afresh by a wide mutation: the final population is worse than the
  // best one seen (this seed), and the result says so.
  ASSERT_EQ(result.best.size(), 1u);
  double least = genetic::infinity;
  for (const auto& f : problem.seen) least = std::min(least, (f[0] + f[1]) / 2);
  EXPECT_EQ(result.best.fitness[0], least);
  EXPECT_GT(result.log.back().best_fitness, least);
  EXPECT_EQ(result.log.back().best_ever_fitness, least);
  EXPECT_EQ(result.log[result.best_generation].best_ever_fitness, least);
  if (result.best_generation > 0) {
    EXPECT_GT(result.log[result.best_generation - 1].best_ever_fitness, least);
  }
  EXPECT_TRUE(result.best.feasible[0]);
  EXPECT_LE(result.best.constraint_values[0], 0.0);
}

// Restarts: each start is the plain run of its own seed and budget; the kept one is the best by
// Deb's order (a start with a feasible design before any without, those by their least
// violation, the feasible ones by their best overall fitness), and the run continues it.
TEST(Restarts, TheKeptStartIsTheBestByTheConstrainedOrder) {
  Constrained problem;
  // Feasible (x0 + x1 >= 6.5, x0 <= 3.5 evaluable) on 0.5 of the 16 of the box, with an overall
  // fitness (x0 + x1) / 2 of at least 3.25; an infeasible design may have 0.
  problem.need = 6.5;
  Options o = constrained_options(1);
  o.population_size = 8;
  o.replacement = genetic::SteadyState{.size = 4};
  o.max_generations = 0;
  o.max_evaluations = 120;
  o.restarts = {.count = 5, .evaluations = 16};
  const auto run = genetic::optimize(problem, o);
  ASSERT_EQ(run.restarts.size(), 5u);
  std::vector<genetic::Result<2>> alone;
  std::vector<std::pair<double, double>> order;  // each start's (least violation, best feasible fitness)
  std::size_t feasible = 0, least_fitness = 0;   // starts with a feasible design; the one with the lowest fitness of any design
  double lowest = genetic::infinity;
  for (std::size_t k = 0; k < 5; ++k) {
    Options one = o;
    one.restarts = {};
    one.seed = genetic::restart_seed(o.seed, k);
    one.max_evaluations = 16;
    const auto& r = alone.emplace_back(genetic::optimize(problem, one));
    const auto& v = r.population.violation;
    order.emplace_back(r.best.size() ? 0.0 : *std::min_element(v.begin(), v.end()),
                       r.best.size() ? r.best.fitness[0] : genetic::infinity);
    feasible += r.best.size();
    for (double f : r.population.fitness)
      if (f < lowest) lowest = f, least_fitness = k;
  }
  const auto kept = static_cast<std::size_t>(std::min_element(order.begin(), order.end()) - order.begin());
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(run.restarts[k].kept, k == kept) << k;
  // The order matters on this seed: some starts have a feasible design and some none, and by
  // overall fitness alone another start would be kept.
  ASSERT_GT(feasible, 0u);
  ASSERT_LT(feasible, 5u);
  ASSERT_NE(least_fitness, kept);
  // The run continues the kept start: its first rows are that start's, with the evaluations of
  // the others before them; then it goes on within the budget.
  std::size_t others = 0;
  for (std::size_t k = 0; k < 5; ++k)
    if (k != kept) others += alone[k].summary.evaluations;
  for (std::size_t g = 0; g < alone[kept].log.size(); ++g) {
    EXPECT_EQ(run.log[g].best_ever_fitness, alone[kept].log[g].best_ever_fitness) << g;
    EXPECT_EQ(run.log[g].evaluations, alone[kept].log[g].evaluations + others) << g;
  }
  EXPECT_GT(run.summary.generations, alone[kept].summary.generations);
  EXPECT_LE(run.summary.evaluations, 120u);
  EXPECT_GT(run.summary.evaluations, 120u - 4u);
}

TEST(Archive, HoldsNonDominatedFeasibleDesignsOfAllEvaluatedAndIsReproducible) {
  // Unbounded (it never fills): exactly the non-dominated feasible designs of all evaluated.
  Constrained problem;
  problem.record = true;
  Options unbounded = constrained_options(1);
  unbounded.archive_size = 100000;
  const auto all = genetic::optimize(problem, unbounded).archive;
  std::size_t non_dominated = 0;
  for (const auto& f : problem.seen)
    non_dominated += std::none_of(problem.seen.begin(), problem.seen.end(), [&](const auto& g) { return genetic::dominates(g, f); });
  EXPECT_GT(all.size(), 8u);
  EXPECT_EQ(all.size(), non_dominated);  // (no two designs have equal objectives here)
  for (std::size_t a = 0; a < all.size(); ++a)
    for (const auto& f : problem.seen) EXPECT_FALSE(genetic::dominates(f, all.objectives_of(a)));

  // Bounded to 8: mutually non-dominated, feasible, and the least overall fitness kept.
  const auto result = genetic::optimize(Constrained{}, constrained_options(1));
  const auto& archive = result.archive;
  EXPECT_EQ(archive.size(), 8u);
  for (std::size_t a = 0; a < archive.size(); ++a) {
    EXPECT_TRUE(archive.feasible[a]);
    for (std::size_t b = 0; b < archive.size(); ++b)
      EXPECT_FALSE(genetic::dominates(archive.objectives_of(b), archive.objectives_of(a)));
  }
  EXPECT_EQ(*std::min_element(archive.fitness.begin(), archive.fitness.end()), result.best.fitness[0]);

  const auto three = genetic::optimize(Constrained{}, constrained_options(3));
  expect_same(result.archive, three.archive);
  expect_same(result.best, three.best);
  expect_same(result.population, three.population);

  // Stopped at generation 7 with a checkpoint, then resumed: the same best and archive.
  const auto path = std::filesystem::path(HARDPOINT_BINARY_DIR) / "genetic_archive_test.checkpoint";
  Options first = constrained_options(2);
  first.checkpoint_path = path.string();
  genetic::optimize(Constrained{}, first, [](const genetic::GenerationLog& row) {
    return row.generation == 7 ? genetic::Action::stop : genetic::Action::proceed;
  });
  genetic::Start<2> start;
  start.resume_from = path;
  const auto resumed = genetic::optimize(Constrained{}, constrained_options(1), {}, start);
  expect_same(result.archive, resumed.archive);
  expect_same(result.best, resumed.best);
  expect_same(result.population, resumed.population);
  EXPECT_EQ(result.best_generation, resumed.best_generation);
  std::filesystem::remove(path);
}

TEST(Archive, PruningKeepsTheCapacityAndTheLeastFitness) {
  // One front: (0, 4), (1, 3), (1.05, 2.9), (1.1, 2.88), (4, 1.5); capacity 3. Crowding (spans 4
  // and 2.5) puts (1.05, 2.9) between close neighbours: 0.1 / 4 + 0.12 / 2.5 = 0.073, the
  // least, but its mean 1.975 is the least too, so it stays; of the others (1, 3) goes
  // (0.275 + 0.448 against 0.75 + 0.6), then (1.1, 2.88); the extremes are infinite.
  Population<2> batch;
  batch.loci = 1, batch.objectives = 2;
  batch.resize(5);
  const double f[5][2] = {{0, 4}, {1, 3}, {1.05, 2.9}, {1.1, 2.88}, {4, 1.5}};
  for (std::size_t i = 0; i < 5; ++i) {
    batch.objectives_of(i)[0] = f[i][0], batch.objectives_of(i)[1] = f[i][1];
    batch.evaluated[i] = 1;
  }
  genetic::assess(batch, {});
  Population<2> archive = batch.shape(), scratch;
  genetic::Ranker rank;
  std::vector<std::size_t> members;
  genetic::update_archive(archive, batch, 3, rank, scratch, members);
  const auto first = [&] {
    std::vector<double> x;
    for (std::size_t a = 0; a < archive.size(); ++a) x.push_back(archive.objectives_of(a)[0]);
    return x;
  };
  EXPECT_EQ(first(), (std::vector<double>{0, 1.05, 4}));
  // A newcomer dominating (1.05, 2.9) takes its place; one equal to (0, 4) does not join.
  Population<2> more = batch.shape();
  more.resize(2);
  more.objectives_of(0)[0] = 1.0, more.objectives_of(0)[1] = 2.8;
  more.objectives_of(1)[0] = 0, more.objectives_of(1)[1] = 4;
  more.evaluated[0] = more.evaluated[1] = 1;
  genetic::assess(more, {});
  genetic::update_archive(archive, more, 3, rank, scratch, members);
  EXPECT_EQ(first(), (std::vector<double>{0, 4, 1.0}));
}

}  // namespace
