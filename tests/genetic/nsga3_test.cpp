#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "genetic/ga.hpp"
#include "genetic/nsga3.hpp"
#include "genetic/problems/benchmarks.hpp"
#include "genetic/problems/setups.hpp"

namespace {

using genetic::Population;

// A population of 1-locus individuals with the given objective vectors, all feasible.
Population<1> population(const std::vector<std::vector<double>>& objectives) {
  Population<1> pop;
  pop.loci = 1;
  pop.objectives = objectives.front().size();
  pop.resize(objectives.size());
  for (std::size_t i = 0; i < objectives.size(); ++i) {
    std::copy(objectives[i].begin(), objectives[i].end(), pop.objectives_of(i).begin());
    pop.evaluated[i] = pop.feasible[i] = 1;
  }
  return pop;
}

TEST(ReferenceDirections, CountsFollowTheBinomialFormula) {
  // C(p + M - 1, M - 1): the paper's 91 (M 3, p 12), 210 (M 5, p 6) and 120 + 36 (M 8, p 3 and 2).
  EXPECT_EQ(genetic::reference_direction_count(3, 12), 14u * 13 / 2);
  EXPECT_EQ(genetic::reference_direction_count(5, 6), 10u * 9 * 8 * 7 / (4 * 3 * 2));
  EXPECT_EQ(genetic::reference_direction_count(8, 3), 10u * 9 * 8 / (3 * 2));
  EXPECT_EQ(genetic::reference_direction_count(8, 2), 9u * 8 / 2);
  for (const auto& [m, p, inner, count] : {std::tuple{3u, 12u, 0u, 91u}, {5u, 6u, 0u, 210u}, {8u, 3u, 2u, 156u}}) {
    const auto w = genetic::reference_directions(m, p, inner);
    ASSERT_EQ(w.size(), count * m);
    std::set<std::vector<double>> distinct;
    for (std::size_t r = 0; r < count; ++r) {
      const std::vector<double> row(w.begin() + r * m, w.begin() + (r + 1) * m);
      double sum = 0.0;
      for (double v : row) {
        EXPECT_GE(v, 0.0);
        sum += v;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);  // on the unit simplex
      // The inner layer (after the first layer's rows) keeps 1 / (2 M) of every axis.
      if (r >= genetic::reference_direction_count(m, p)) {
        EXPECT_GE(*std::min_element(row.begin(), row.end()), 0.5 / m - 1e-15);
      }
      distinct.insert(row);
    }
    EXPECT_EQ(distinct.size(), count);
  }
  // M 2, p 2: (0, 1), (1/2, 1/2), (1, 0), first component slowest.
  EXPECT_EQ(genetic::reference_directions(2, 2), (std::vector<double>{0, 1, 0.5, 0.5, 1, 0}));
  EXPECT_THROW(genetic::reference_directions(19, 12), std::invalid_argument);  // 86 million
}

TEST(Nsga3Normalization, IdealExtremePointsAndInterceptsByHand) {
  // f: A (1, 5), B (3, 2), C (6, 1), D (4, 4). Ideal (1, 1); translated A (0, 4), B (2, 1),
  // C (5, 0), D (3, 3). ASF of axis 0, max(f'0, f'1 / 1e-6): A 4e6, B 1e6, C 5, D 3e6 -> C.
  // Axis 1, max(f'0 / 1e-6, f'1): A 4, B 2e6, C 5e6, D 3e6 -> A. The line through (5, 0) and
  // (0, 4) cuts the axes at 5 and 4.
  const auto pop = population({{1, 5}, {3, 2}, {6, 1}, {4, 4}});
  const std::vector<std::size_t> members{0, 1, 2, 3};
  const auto n = genetic::normalization(pop, members);
  EXPECT_EQ(n.ideal, (std::vector<double>{1, 1}));
  EXPECT_EQ(n.extreme, (std::vector<std::size_t>{2, 0}));
  EXPECT_TRUE(n.hyperplane);
  EXPECT_NEAR(n.intercepts[0], 5.0, 1e-12);
  EXPECT_NEAR(n.intercepts[1], 4.0, 1e-12);

  // Three objectives: E0 (4, 1, 1), E1 (1, 4, 1), E2 (1, 1, 4), G (2, 2, 2). Ideal (1, 1, 1);
  // translated E0 (3, 0, 0), E1 (0, 3, 0), E2 (0, 0, 3), G (1, 1, 1). Axis 0's ASF: E0 3, E1 and
  // E2 3e6, G 1e6 -> E0; likewise E1, E2. The plane f'0 + f'1 + f'2 = 3 cuts every axis at 3.
  const auto tilted = population({{4, 1, 1}, {1, 4, 1}, {1, 1, 4}, {2, 2, 2}});
  const auto t = genetic::normalization(tilted, std::vector<std::size_t>{0, 1, 2, 3});
  EXPECT_EQ(t.extreme, (std::vector<std::size_t>{0, 1, 2}));
  for (double a : t.intercepts) EXPECT_NEAR(a, 3.0, 1e-12);
}

TEST(Nsga3Normalization, DegenerateHyperplaneFallsBackToTheWorstValues) {
  // X (0, 0, 4), Y (3, 3, 0): ideal (0, 0, 0). Axis 0: X 4e6, Y max(3, 3e6, 0) = 3e6 -> Y;
  // axis 1 likewise Y; axis 2: X max(0, 0, 4) = 4, Y 3e6 -> X. Y twice: no plane through
  // two points in 3-D, so the intercepts are the worst values (3, 3, 4).
  const auto pop = population({{0, 0, 4}, {3, 3, 0}});
  const auto n = genetic::normalization(pop, std::vector<std::size_t>{0, 1});
  EXPECT_EQ(n.extreme, (std::vector<std::size_t>{1, 1, 0}));
  EXPECT_FALSE(n.hyperplane);
  EXPECT_EQ(n.intercepts, (std::vector<double>{3, 3, 4}));
}

TEST(Nsga3Association, NearestLineByPerpendicularDistance) {
  const auto w = genetic::reference_directions(2, 2);  // (0, 1), (1/2, 1/2), (1, 0)
  // s = (0.2, 0.9): to (0, 1) the offset is (0.2, 0); to the diagonal the projection is
  // (0.55, 0.55), offset 0.35 sqrt 2 = 0.495; to (1, 0) it is 0.9.
  auto [line, distance] = genetic::associate(std::vector<double>{0.2, 0.9}, w);
  EXPECT_EQ(line, 0u);
  EXPECT_NEAR(distance, 0.2, 1e-12);
  // s = (0.6, 0.5): projection on the diagonal (0.55, 0.55), offset 0.05 sqrt 2.
  std::tie(line, distance) = genetic::associate(std::vector<double>{0.6, 0.5}, w);
  EXPECT_EQ(line, 1u);
  EXPECT_NEAR(distance, 0.05 * std::sqrt(2.0), 1e-12);
}

TEST(Nsga3Niching, EmptyNichesFirstNearestCandidate) {
  // Niche counts (1, 0, 2); candidates on lines (0, 1, 1, 2) at distances (0.1, 0.3, 0.2, 0).
  // First place: line 1 alone has the least count (0): its nearest candidate, 2. Then lines 0
  // and 1 tie at 1: either candidate 0 or 1. Line 2 (count 2) never gets its candidate 3.
  std::set<std::size_t> second;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    genetic::Random random(seed, 1, 0, genetic::Stream::replacement);
    const auto chosen = genetic::niche({1, 0, 2}, std::vector<std::size_t>{0, 1, 1, 2},
                                       std::vector<double>{0.1, 0.3, 0.2, 0.0}, 2, random);
    ASSERT_EQ(chosen.size(), 2u);
    EXPECT_EQ(chosen[0], 2u);
    EXPECT_TRUE(chosen[1] == 0 || chosen[1] == 1) << chosen[1];
    second.insert(chosen[1]);
  }
  EXPECT_EQ(second.size(), 2u);  // the tie is broken at random, both ways over 20 seeds
  // A line without candidates is dropped: line 0 (count 0) has none, so line 1's take both.
  genetic::Random random(1, 1, 0, genetic::Stream::replacement);
  auto chosen = genetic::niche({0, 5}, std::vector<std::size_t>{1, 1}, std::vector<double>{0.5, 0.1}, 2, random);
  std::sort(chosen.begin(), chosen.end());
  EXPECT_EQ(chosen, (std::vector<std::size_t>{0, 1}));
}

TEST(Nsga3Survivors, TheLastFrontFillsTheEmptyNiches) {
  // S_t = K (0, 1), whole fronts kept, then the last front M (0.9, 0.1), L (1, 0), N (0.5, 0.5);
  // 3 places. Ideal (0, 0); axis 0's ASF max(f0, f1 / 1e-6): K 1e6, M 1e5, L 1, N 5e5 -> L;
  // axis 1's: K -> intercepts 1 and 1. Lines (0, 1), (1/2, 1/2), (1, 0): K on 0; M on 2 at 0.1
  // (0.566 from the diagonal), L on 2 at 0, N on 1 at 0. Lines 1 and 2 are empty: whichever is
  // drawn first, N fills line 1 and L (nearer than M) line 2.
  const auto pop = population({{0, 1}, {1, 0}, {0.9, 0.1}, {0.5, 0.5}});  // K, L, M, N
  std::vector<std::size_t> sorted{0, 2, 1, 3};
  const auto w = genetic::reference_directions(2, 2);
  genetic::Random random(1, 1, 0, genetic::Stream::replacement);
  genetic::Nsga3Scratch scratch;
  genetic::nsga3_survivors(pop, std::span(sorted), 1, 3, w, random, scratch);
  EXPECT_EQ(sorted[0], 0u);
  EXPECT_EQ(std::set<std::size_t>(sorted.begin() + 1, sorted.begin() + 3), (std::set<std::size_t>{1, 3}));
}

// A short run of the paper's set-up on DTLZ2 (3 objectives, 92, 12 divisions: 91 lines, 60
// generations of the paper's 250): the population nears the unit sphere and every reference
// line keeps a member, the spread NSGA-III is for.
TEST(Nsga3Quality, Dtlz2PopulationCoversEveryReferenceLine) {
  const genetic::problems::Benchmark dtlz2("dtlz2");
  genetic::Options options = genetic::problems::setup("nsga3", dtlz2);
  options.max_generations = 60;
  const auto result = genetic::optimize(dtlz2, options);
  const auto w = genetic::reference_directions(3, 12);
  std::set<std::size_t> lines;
  double radius = 0.0;
  for (std::size_t i = 0; i < result.population.size(); ++i) {
    const auto f = result.population.objectives_of(i);
    radius = std::max(radius, std::hypot(f[0], f[1], f[2]));
    lines.insert(genetic::associate(f, w).first);  // the front's intercepts are 1: f is normalized
  }
  EXPECT_LT(radius, 1.1);
  EXPECT_EQ(lines.size(), 91u);
}

}  // namespace
