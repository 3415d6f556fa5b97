// The polish stage (study/polish.hpp) on a hand-made quadratic whose optimum is known.
#include "study/polish.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "tests/genetic/region_targets.hpp"
#include "tests/genetic/solids.hpp"

namespace hardpoint::study {
namespace {

using genetic::Gene;
using genetic::Region;

// Three points, one objective each:
//   f1 = (a0 - 2)^2 + (a1 - 0.5)^2 + (a2 - 0.5)^2, a in the hard box [0, 1]^3: the unconstrained
//        optimum (2, 0.5, 0.5) lies outside, the constrained one is (1, 0.5, 0.5), f1 = 1;
//   f2 = (b0 - 3)^2 + b1^2 + b2^2, b in the hard unit sphere: optimum (1, 0, 0), f2 = 4;
//   f3 = (c0 - c1 - 1)^2 + (c1 - 2)^2 + (c2 + 1)^2, c in a soft box [0, 1]^3 (only seeds):
//        optimum c = (3, 2, -1), f3 = 0 (coupled coordinates).
// Overall fitness at the optimum: (1 + 4 + 0) / 3 = 5 / 3.
struct Quadratic {
  static constexpr std::size_t dimension = 3;
  struct Workspace {};
  struct EvaluationError : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  std::vector<genetic::Locus<3>> loci_{{"a", Region<3>::box({0, 0, 0}, {1, 1, 1})},
                                       {"b", Region<3>::sphere({0, 0, 0}, 1)},
                                       {"c", Region<3>::box({0, 0, 0}, {1, 1, 1}, genetic::Boundary::soft)}};
  mutable double worst_box_violation = 0, worst_sphere_radius = 0;
  mutable std::size_t calls = 0;

  std::size_t objective_count() const { return 3; }
  const std::vector<genetic::Locus<3>>& loci() const { return loci_; }
  Workspace make_workspace() const { return {}; }
  void evaluate(std::span<const Gene<3>> g, Workspace&, std::span<double> f) const {
    ++calls;
    const auto& [a, b, c] = std::tie(g[0], g[1], g[2]);
    for (double x : a) worst_box_violation = std::max({worst_box_violation, -x, x - 1});
    worst_sphere_radius = std::max(worst_sphere_radius, std::hypot(b[0], b[1], b[2]));
    f[0] = std::pow(a[0] - 2, 2) + std::pow(a[1] - 0.5, 2) + std::pow(a[2] - 0.5, 2);
    f[1] = std::pow(b[0] - 3, 2) + b[1] * b[1] + b[2] * b[2];
    f[2] = std::pow(c[0] - c[1] - 1, 2) + std::pow(c[1] - 2, 2) + std::pow(c[2] + 1, 2);
  }
};

TEST(Polish, ReachesTheOptimumOfAQuadraticInsideTheHardRegions) {
  const Quadratic problem;
  PolishOptions o;
  o.enabled = true;
  o.evaluations = 2000;
  o.initial_step = 0.2;
  o.tolerance = 1e-7;
  const std::vector<std::vector<Gene<3>>> starts{{{0.2, 0.9, 0.1}, {0, 0.6, -0.3}, {0.5, 0.5, 0.5}}};
  const auto r = polish(problem, starts, o);
  ASSERT_EQ(r.starts.size(), 1u);
  const auto& s = r.starts[0];
  EXPECT_LT(s.after, s.before);
  EXPECT_NEAR(s.after, 5.0 / 3.0, 1e-6);
  const Gene<3> a{1, 0.5, 0.5}, b{1, 0, 0}, c{3, 2, -1};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.genome[0][k], a[k], 1e-4);
    EXPECT_NEAR(s.genome[1][k], b[k], 1e-3);
    EXPECT_NEAR(s.genome[2][k], c[k], 1e-3);
  }
  // No evaluated design ever left a hard region (the soft box was left: c0 = 3).
  EXPECT_LE(problem.worst_box_violation, 0.0);
  EXPECT_LE(problem.worst_sphere_radius, 1 + 1e-12);
  EXPECT_EQ(problem.calls, s.evaluations);
  EXPECT_EQ(r.rows.size(), s.evaluations);
  EXPECT_LE(s.evaluations, o.evaluations);
  for (std::size_t i = 1; i < r.rows.size(); ++i) EXPECT_LE(r.rows[i].best, r.rows[i - 1].best);
}

TEST(Polish, StartsOutsideAHardRegionAreProjectedFirstAndTheBudgetHolds) {
  const Quadratic problem;
  PolishOptions o;
  o.evaluations = 30;
  const std::vector<std::vector<Gene<3>>> starts{{{5, 5, 5}, {0, 4, 0}, {0, 0, 0}}, {{1, 0.5, 0.5}, {1, 0, 0}, {3, 2, -1}}};
  const auto r = polish(problem, starts, o);
  EXPECT_LE(problem.worst_box_violation, 0.0);
  EXPECT_LE(problem.worst_sphere_radius, 1 + 1e-12);
  ASSERT_EQ(r.starts.size(), 2u);
  for (const auto& s : r.starts) EXPECT_LE(s.evaluations, 30u);
  EXPECT_EQ(r.best, 1u);  // the second start is the optimum itself
  EXPECT_DOUBLE_EQ(r.starts[1].before, 5.0 / 3.0);
  int stops = 0;
  const auto stopped = polish(problem, starts, o, [&] { return ++stops > 5; });
  EXPECT_TRUE(stopped.stopped);
  EXPECT_EQ(stopped.starts.size(), 1u);
}

// Hard cylinder, ellipsoid and box less a keep-out sphere, each with its target outside:
//   g0 in the cylinder of radius 0.5 about (0, 0, 0)-(2, 0, 0), target (1, 3, 0): optimum (1, 0.5, 0);
//   g1 in the ellipsoid of semi-axes (1, 0.5, 0.25) about the origin, target (0, 0, 3) on its
//      short axis: optimum the vertex (0, 0, 0.25);
//   g2 in [0, 1]^3 less the sphere of radius 0.3 about (0.5, 0.5, 0.5), target (0.5, 0.5, 0.6)
//      inside the sphere: optimum its nearest surface point (0.5, 0.5, 0.8).
// Each objective is the squared distance to the target. Every evaluated design is checked.
struct Shapes : test::RegionTargets {
  Shapes()
      : RegionTargets{{{"cylinder", Region<3>::cylinder({0, 0, 0}, {2, 0, 0}, 0.5)},
                       {"ellipsoid", Region<3>::ellipsoid({0, 0, 0}, {1, 0.5, 0.25})},
                       {"packaged", Region<3>::box({0, 0, 0}, {1, 1, 1}).excluding(
                                        {genetic::Shape<3>::sphere({0.5, 0.5, 0.5}, 0.3)})}},
                      {{1, 3, 0}, {0, 0, 3}, {0.5, 0.5, 0.6}}} {}
  mutable std::size_t outside = 0;

  void evaluate(std::span<const Gene<3>> g, Workspace&, std::span<double> f) const {
    const double slack = 1e-9;
    outside += !solids::in_cylinder(g[0], {0, 0, 0}, {2, 0, 0}, 0.5, slack) ||
               !solids::in_ellipsoid(g[1], {0, 0, 0}, {1, 0.5, 0.25}, slack) ||
               !solids::in_box(g[2], {0, 0, 0}, {1, 1, 1}, slack) || solids::distance(g[2], {0.5, 0.5, 0.5}) < 0.3 - slack;
    for (std::size_t i = 0; i < 3; ++i) f[i] = std::pow(solids::distance(g[i], targets[i]), 2);
  }
};

TEST(Polish, KeepsCylindersEllipsoidsAndExclusionsAndReachesTheirOptima) {
  const Shapes problem;
  PolishOptions o;
  o.evaluations = 1500;
  o.initial_step = 0.1;
  o.tolerance = 1e-7;
  const std::vector<std::vector<Gene<3>>> starts{{{1.5, 0, 0.2}, {0.2, 0.1, 0}, {0.1, 0.9, 0.1}}};
  const auto r = polish(problem, starts, o);
  EXPECT_EQ(problem.outside, 0u);
  const auto& s = r.starts.at(0);
  const std::vector<Gene<3>> optima{{1, 0.5, 0}, {0, 0, 0.25}, {0.5, 0.5, 0.8}};
  for (std::size_t l = 0; l < 3; ++l)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.genome[l][k], optima[l][k], 2e-3) << l << " " << k;
  EXPECT_NEAR(s.after, (2.5 * 2.5 + 2.75 * 2.75 + 0.2 * 0.2) / 3, 1e-3);
}

// One point, one objective and one hard constraint: f = (a0 - 2)^2 + (a1 - 2)^2 + (a2 - 0.5)^2
// with a0 + a1 <= 2 (g = a0 + a1 - 2), a in the hard box [-3, 3]^3. The unconstrained optimum
// (2, 2, 0.5) breaks it; the constrained one lies on the boundary at (1, 1, 0.5), f = 2 (the
// nearest point of the line a0 + a1 = 2 to (2, 2)).
struct ConstrainedQuadratic {
  static constexpr std::size_t dimension = 3;
  struct Workspace {};
  struct EvaluationError : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  std::vector<genetic::Locus<3>> loci_{{"a", Region<3>::box({-3, -3, -3}, {3, 3, 3})}};
  std::size_t objective_count() const { return 1; }
  std::size_t constraint_count() const { return 1; }
  const std::vector<genetic::Locus<3>>& loci() const { return loci_; }
  Workspace make_workspace() const { return {}; }
  void evaluate(std::span<const Gene<3>> g, Workspace&, std::span<double> f, std::span<double> c) const {
    const Gene<3>& a = g[0];
    f[0] = std::pow(a[0] - 2, 2) + std::pow(a[1] - 2, 2) + std::pow(a[2] - 0.5, 2);
    c[0] = a[0] + a[1] - 2;
  }
};

TEST(Polish, ReachesAConstrainedOptimumOnTheBoundaryAndNeverReturnsAnInfeasibleDesign) {
  const ConstrainedQuadratic problem;
  PolishOptions o;
  o.enabled = true;
  o.evaluations = 3000;
  o.initial_step = 0.5;
  o.tolerance = 1e-9;
  const std::vector<std::vector<Gene<3>>> starts{{{-1, 0, 0}}};  // feasible: g = -3
  const auto r = polish(problem, starts, o);
  const auto& s = r.starts.at(0);
  EXPECT_NEAR(s.after, 2.0, 1e-6);
  EXPECT_NEAR(s.genome[0][0], 1.0, 1e-6);
  EXPECT_NEAR(s.genome[0][1], 1.0, 1e-6);
  EXPECT_NEAR(s.genome[0][2], 0.5, 1e-6);
  EXPECT_LE(s.genome[0][0] + s.genome[0][1] - 2, 0.0);  // the design returned keeps the constraint
  // Every best so far keeps it too: the rows mark the designs that break it, and none of them
  // ever lowered the best.
  double best = genetic::infinity;
  for (const auto& row : r.rows) {
    if (row.feasible) best = std::min(best, row.fitness);
    EXPECT_EQ(row.best, best);
  }
  EXPECT_GT(s.infeasible, 0u);  // COBYLA does step outside, and is not believed there
}

}  // namespace
}  // namespace hardpoint::study
