#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "genetic/fitness.hpp"
#include "genetic/operators.hpp"
#include "genetic/population.hpp"

namespace {

using genetic::Population;

// Hand-made 2-objective set, indices 0..6:
//   A(1,5) B(2,3) C(4,1)  non-dominated                      -> rank 1
//   D(3,4) dominated by B;  F(2,6) dominated by A and B      -> rank 2
//   E(5,5) dominated by D (and A, B)                          -> rank 3
//   G infeasible                                              -> rank 4, last
// Overall fitness (mean): A 3, B 2.5, C 2.5, D 3.5, E 5, F 4, G infinity.
Population<1> hand_made() {
  Population<1> pop;
  pop.loci = 1;
  pop.objectives = 2;
  pop.resize(7);
  const double f[7][2] = {{1, 5}, {2, 3}, {4, 1}, {3, 4}, {5, 5}, {2, 6}, {0, 0}};
  for (std::size_t i = 0; i < 7; ++i) {
    pop.objective_values[2 * i] = f[i][0];
    pop.objective_values[2 * i + 1] = f[i][1];
    pop.evaluated[i] = i != 6;
  }
  genetic::Ranker rank;
  rank(pop);
  return pop;
}
enum { A, B, C, D, E, F, G };

TEST(Ranking, NonDominatedSortingOfAHandMadeSet) {
  const auto pop = hand_made();
  EXPECT_EQ(pop.rank, (std::vector<std::size_t>{1, 1, 1, 2, 3, 2, 4}));
  EXPECT_EQ(pop.fitness[B], 2.5);
  EXPECT_EQ(pop.fitness[G], genetic::infinity);
}

TEST(Ranking, CrowdingDistanceByHand) {
  const auto pop = hand_made();
  // Rank 1 sorted by f1: A, B, C; B's neighbours span (4-1)/(4-1) in f1 and (5-1)/(5-1) in f2.
  EXPECT_EQ(pop.crowding[A], genetic::infinity);
  EXPECT_EQ(pop.crowding[C], genetic::infinity);
  EXPECT_DOUBLE_EQ(pop.crowding[B], 2.0);
  EXPECT_EQ(pop.crowding[D], genetic::infinity);  // a 2-member front: both are extremes
}

TEST(Ranking, OrderingsPutInfeasibleLast) {
  const auto pop = hand_made();
  std::vector<std::size_t> order;
  genetic::sort_best_first(pop, genetic::Ordering::overall, order);
  EXPECT_EQ(order, (std::vector<std::size_t>{B, C, A, D, F, E, G}));  // ties by index
  genetic::sort_best_first(pop, genetic::Ordering::pareto, order);
  // Rank 1 by crowding (A, C infinite first, by index), rank 2 (both infinite), rank 3, G.
  EXPECT_EQ(order, (std::vector<std::size_t>{A, C, B, D, F, E, G}));
}

TEST(Selection, TruncationReturnsExactlyTheNBest) {
  const auto pop = hand_made();
  const genetic::Selection s = genetic::Truncation{.size = 3};
  std::vector<std::size_t> order, group;
  genetic::sort_best_first(pop, genetic::Ordering::overall, order);
  genetic::Random r(1, 1, 0, genetic::Stream::selection);
  genetic::select_parents(pop, s, genetic::Ordering::overall, order, r, group);
  EXPECT_EQ(group, (std::vector<std::size_t>{B, C, A}));
}

TEST(Selection, RankedTakesTheFirstRanks) {
  const auto pop = hand_made();
  const genetic::Selection s = genetic::RankedSelection{.ranks = 2};
  std::vector<std::size_t> order, group;
  genetic::Random r(1, 1, 0, genetic::Stream::selection);
  genetic::select_parents(pop, s, genetic::Ordering::overall, order, r, group);
  EXPECT_EQ(group, (std::vector<std::size_t>{A, B, C, D, F}));
}

// Tournament winners' frequencies: with k contestants drawn uniformly with replacement from
// N, the best wins with probability 1 - (1 - 1/N)^k; k = 1 is a uniform draw.
std::vector<double> winner_frequencies(std::size_t k) {
  const auto pop = hand_made();
  const genetic::Selection s = genetic::Tournament{.size = 7000, .tournament = k};
  std::vector<std::size_t> order, group;
  genetic::Random r(5, 1, 0, genetic::Stream::selection);
  genetic::select_parents(pop, s, genetic::Ordering::overall, order, r, group);
  std::vector<double> frequency(7, 0.0);
  for (std::size_t w : group) frequency[w] += 1.0 / 7000;
  return frequency;
}

TEST(Selection, TournamentOfSizeOneIsUniform) {
  const double tolerance = 5 * std::sqrt((1.0 / 7) * (6.0 / 7) / 7000);
  for (double f : winner_frequencies(1)) EXPECT_NEAR(f, 1.0 / 7, tolerance);
}

TEST(Selection, TournamentOfSizeTwoFavoursTheBest) {
  const auto f = winner_frequencies(2);
  const double p_best = 1 - std::pow(6.0 / 7, 2);  // B, the best by overall fitness
  const double p_worst = 1.0 / 49;                 // G wins only against itself
  EXPECT_NEAR(f[B], p_best, 5 * std::sqrt(p_best * (1 - p_best) / 7000));
  EXPECT_NEAR(f[G], p_worst, 5 * std::sqrt(p_worst * (1 - p_worst) / 7000));
}

TEST(Replacement, OffspringCounts) {
  const auto pop = hand_made();  // 7 individuals, ranks 1,1,1,2,3,2,4
  using genetic::offspring_count;
  EXPECT_EQ(offspring_count(pop, genetic::Generational{}), 7u);
  EXPECT_EQ(offspring_count(pop, genetic::SteadyState{.size = 2}), 2u);
  EXPECT_EQ(offspring_count(pop, genetic::Elitist{.size = 2}), 5u);             // keeps the 2 best
  EXPECT_EQ(offspring_count(pop, genetic::RankedReplacement{.size = 2}), 2u);  // keeps ranks 1-2: A B C D F
  // All 7 in ranks 1-4: one is still replaced.
  EXPECT_EQ(offspring_count(pop, genetic::RankedReplacement{.size = 4}), 1u);
}

}  // namespace

namespace {

TEST(Ranking, PruningRemovesTheMostCrowdedOneAtATime) {
  // One front on f2 = 3 - f1 at f1 = 0, 0.9, 2, 2.1, 3; both spans are 3, so a member's
  // distance is 2 * (gap between its neighbours) / 3: 0.9 -> 4/3, 2 -> 0.8, 2.1 -> 2/3.
  // 2.1 goes first; then 0.9 -> 4/3 and 2 -> 2 * 2.1 / 3 = 1.4, so 0.9 goes. A single crowding
  // sort would drop 2.1 and 2 and leave the gap between 0.9 and 3.
  Population<1> pop;
  pop.loci = 1;
  pop.objectives = 2;
  pop.resize(5);
  const double f1[5] = {0, 0.9, 2, 2.1, 3};
  for (std::size_t i = 0; i < 5; ++i) {
    pop.objective_values[2 * i] = f1[i];
    pop.objective_values[2 * i + 1] = 3 - f1[i];
    pop.evaluated[i] = pop.feasible[i] = 1;
  }
  genetic::Ranker ranker;
  std::vector<std::size_t> members{0, 1, 2, 3, 4};
  ranker.prune(pop, members, 3);
  EXPECT_EQ(members, (std::vector<std::size_t>{0, 2, 4}));
}

}  // namespace

namespace {

TEST(Fitness, ObjectiveFitnessIsTheScaledWeightedRms) {
  // Errors (1, -2, 2) weighted (1, 1, 0.5) -> (1, -2, 1); mean square 6 / 3 = 2; times S = 10.
  const std::vector<double> out{1, 0, 3}, target{0, 2, 1}, weight{1, 1, 0.5};
  EXPECT_DOUBLE_EQ(genetic::objective_fitness(out, target, weight, 10.0), 10.0 * std::sqrt(2.0));
  EXPECT_THROW(genetic::objective_fitness(out, target, std::vector<double>{1}, 1.0), std::invalid_argument);
}

}  // namespace
