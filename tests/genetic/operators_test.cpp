#include "genetic/operators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using genetic::Gene;
using genetic::Options;
using genetic::Random;
using genetic::Region;

Random stream(std::uint64_t i) { return Random(11, 1, i, genetic::Stream::variation); }

const auto wide = Region<3>::box({-100, -100, -100}, {100, 100, 100});

TEST(Crossover, VoluminalBlxStaysInTheAlphaExtendedBoxAndFillsIt) {
  const genetic::Crossover o = genetic::BlxVoluminal{.alpha = 2.0};
  const Gene<3> a{0, 0, 0}, b{2, 4, -6};
  // Eq. 28 per axis: midpoint (1, 2, -3) +/- alpha * |v| / 2 = +/- (2, 4, 6).
  const Gene<3> lo{-1, -2, -9}, hi{3, 6, 3};
  Gene<3> seen_lo = b, seen_hi = a;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    Random r = stream(i);
    const Gene<3> c = genetic::cross(a, b, wide, o, r);
    for (int k = 0; k < 3; ++k) {
      ASSERT_GE(c[k], lo[k]);
      ASSERT_LE(c[k], hi[k]);
      seen_lo[k] = std::min(seen_lo[k], c[k]);
      seen_hi[k] = std::max(seen_hi[k], c[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {  // the whole box is reached, not only the parents' segment
    EXPECT_LT(seen_lo[k], lo[k] + 0.02 * (hi[k] - lo[k]));
    EXPECT_GT(seen_hi[k], hi[k] - 0.02 * (hi[k] - lo[k]));
  }
}

TEST(Crossover, LinearBlxStaysOnTheParentsLine) {
  const genetic::Crossover o = genetic::BlxLinear{.alpha = 1.0};  // exactly the segment between the parents
  const Gene<3> a{1, 1, 1}, b{3, 5, -1};
  for (std::uint64_t i = 0; i < 1000; ++i) {
    Random r = stream(i);
    const Gene<3> c = genetic::cross(a, b, wide, o, r);
    const double t = (c[0] - a[0]) / (b[0] - a[0]);
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 1.0);
    EXPECT_NEAR(c[1], a[1] + t * (b[1] - a[1]), 1e-12);
    EXPECT_NEAR(c[2], a[2] + t * (b[2] - a[2]), 1e-12);
  }
}

TEST(Crossover, UniformTakesEachGeneFromAParent) {
  const genetic::Crossover o = genetic::UniformCrossover{};
  const Gene<3> a{1, 2, 3}, b{4, 5, 6};
  int from_a = 0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    Random r = stream(i);
    const Gene<3> c = genetic::cross(a, b, wide, o, r);
    ASSERT_TRUE(c == a || c == b);
    from_a += c == a;
  }
  EXPECT_NEAR(from_a, 500, 5 * std::sqrt(250.0));
}

TEST(Crossover, SbxIsSymmetricAboutTheParentsAndBounded) {
  const genetic::Crossover o = genetic::Sbx{};
  const auto region = Region<1>::box({0}, {1});
  const Gene<1> a{0.45}, b{0.55};
  double sum = 0;
  int changed = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Random r = stream(std::uint64_t(i));
    const double c = genetic::cross(a, b, region, o, r)[0];
    ASSERT_GE(c, 0.0);
    ASSERT_LE(c, 1.0);
    sum += c;
    changed += c != a[0];
  }
  // Half the variables recombine; the spread factor's density is symmetric, so the
  // recombined children average the parents' mean 0.5 (copies of a average 0.45).
  EXPECT_NEAR(changed / double(n), 0.5, 0.02);
  EXPECT_NEAR(sum / n, 0.5 * 0.45 + 0.5 * 0.5, 0.002);
}

// Two loci; the donors are small integers so that every mutant coordinate is done by hand.
const std::vector<Gene<3>> de_target{{0, 0, 0}, {0, 0, 0}}, de_best{{10, 10, 10}, {20, 20, 20}},
    de_r0{{2, 4, 6}, {8, 10, 12}}, de_r1{{3, 3, 3}, {1, 1, 1}}, de_r2{{1, 1, 1}, {1, 5, 9}};
const genetic::Donors<3> de_donors{de_best, de_r0, de_r1, de_r2};

TEST(Crossover, DifferentialEvolutionsMutantByHand) {
  // v = r0 + best (x_best - r0) + f (r1 - r2), f = 0.5, best = 0.5:
  //   locus 0: (2, 4, 6) + 0.5 (8, 6, 4) + 0.5 (2, 2, 2) = (7, 8, 9)
  //   locus 1: (8, 10, 12) + 0.5 (12, 10, 8) + 0.5 (0, -4, -8) = (14, 13, 12)
  const genetic::DifferentialEvolution de{.f = 0.5, .cr = 1.0, .best = 0.5};
  std::vector<Gene<3>> child(2);
  Random r = stream(0);
  de.vary<3>(de_target, de_donors, r, child);  // cr 1: every coordinate from the mutant
  EXPECT_EQ(child, (std::vector<Gene<3>>{{7, 8, 9}, {14, 13, 12}}));
  // best 0 (DE/rand/1), f = 1: r0 + r1 - r2 = (4, 6, 8), (8, 6, 4).
  r = stream(0);
  genetic::DifferentialEvolution{.f = 1.0, .cr = 1.0, .best = 0.0}.vary<3>(de_target, de_donors, r, child);
  EXPECT_EQ(child, (std::vector<Gene<3>>{{4, 6, 8}, {8, 6, 4}}));
}

TEST(Crossover, DifferentialEvolutionsBinomialCrossover) {
  const genetic::DifferentialEvolution de{.f = 0.5, .cr = 0.0, .best = 0.5};
  const std::vector<double> mutant{7, 8, 9, 14, 13, 12};  // the hand-computed mutant above
  std::vector<int> forced(6, 0);
  for (std::uint64_t i = 0; i < 600; ++i) {
    std::vector<Gene<3>> child(2);
    Random r = stream(i);
    de.vary<3>(de_target, de_donors, r, child);  // cr 0: the forced coordinate alone from the mutant
    int from_mutant = 0;
    for (std::size_t k = 0; k < 6; ++k)
      if (child[k / 3][k % 3] != 0.0) {
        EXPECT_EQ(child[k / 3][k % 3], mutant[k]);
        ++from_mutant, ++forced[k];
      }
    EXPECT_EQ(from_mutant, 1);
  }
  for (int n : forced) EXPECT_GT(n, 60);  // each of the 6 forced about 100 times
  // For fixed draws: the forced coordinate is the first draw (below 6), then one uniform per
  // other coordinate, the mutant's where it is below cr = 0.5.
  Random draws = stream(7), r = stream(7);
  const std::size_t k_forced = draws.below(6);
  std::vector<Gene<3>> expected(2), child(2);
  for (std::size_t k = 0; k < 6; ++k)
    expected[k / 3][k % 3] = k == k_forced || draws.uniform() < 0.5 ? mutant[k] : 0.0;
  genetic::DifferentialEvolution{.f = 0.5, .cr = 0.5, .best = 0.5}.vary<3>(de_target, de_donors, r, child);
  EXPECT_EQ(child, expected);
}

TEST(Mutation, GaussianHasTheRequestedRateAndSigma) {
  Options o;
  o.mutation = genetic::GaussianMutation{.sigma = 2.0};
  o.mutation_rate = 0.3;
  const int n = 20000;
  int mutated = 0;
  double sum = 0, squares = 0;
  for (int i = 0; i < n; ++i) {
    Random r = stream(std::uint64_t(i));
    Gene<3> g{0, 0, 0};
    genetic::mutate(g, wide, o, r);
    if (g == Gene<3>{0, 0, 0}) continue;
    ++mutated;
    for (double x : g) {
      sum += x;
      squares += x * x;
    }
  }
  EXPECT_NEAR(mutated / double(n), 0.3, 5 * std::sqrt(0.3 * 0.7 / n));
  const double m = 3.0 * mutated;
  EXPECT_NEAR(sum / m, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(squares / m), 2.0, 0.05);
}

TEST(Mutation, UniformStaysInTheHyperCube) {
  Options o;
  o.mutation = genetic::UniformMutation{.half_width = 0.5};
  o.mutation_rate = 1.0;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    Random r = stream(i);
    Gene<3> g{1, 1, 1};
    genetic::mutate(g, wide, o, r);
    for (double x : g) EXPECT_LE(std::abs(x - 1), 0.5);
  }
}

TEST(Mutation, PolynomialStaysInTheBounds) {
  Options o;
  o.mutation = genetic::PolynomialMutation{.eta = 1.0};  // a wide distribution that often reaches the bounds
  o.mutation_rate = 1.0;
  const auto region = Region<1>::box({-1}, {2});
  double lo = 2, hi = -1;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    Random r = stream(i);
    Gene<1> g{1.9};
    genetic::mutate(g, region, o, r);
    lo = std::min(lo, g[0]);
    hi = std::max(hi, g[0]);
  }
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 2.0);
  EXPECT_LT(lo, 0.0);  // moves both ways
}

TEST(Variation, HardRegionsReturnOffspringToTheNearestPoint) {
  Options o;
  o.crossover = genetic::BlxVoluminal{.alpha = 10.0};
  o.mutation_rate = 1.0;
  o.mutation = genetic::GaussianMutation{.sigma = 5.0};
  const std::vector<genetic::Locus<3>> loci{
      {"box", Region<3>::box({0, 0, 0}, {1, 1, 1})},
      {"ball", Region<3>::sphere({0, 0, 0}, 1)},
      {"free", Region<3>::sphere({0, 0, 0}, 1, genetic::Boundary::soft)}};
  const std::vector<Gene<3>> a{{0, 0, 0}, {0.5, 0, 0}, {0.5, 0, 0}}, b{{1, 1, 1}, {0, 0.5, 0}, {0, 0.5, 0}};
  bool soft_left = false;
  for (std::uint64_t i = 0; i < 200; ++i) {
    Random r = stream(i);
    std::vector<Gene<3>> child(3);
    genetic::make_child<3>(a, b, loci, o, r, child);
    for (double x : child[0]) EXPECT_TRUE(x >= 0 && x <= 1);
    EXPECT_LE(std::hypot(child[1][0], child[1][1], child[1][2]), 1 + 1e-12);
    soft_left |= std::hypot(child[2][0], child[2][1], child[2][2]) > 1;
  }
  EXPECT_TRUE(soft_left);  // a soft region only seeds the population
}

}  // namespace
