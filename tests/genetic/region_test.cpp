#include "genetic/region.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/genetic/solids.hpp"

namespace {

using genetic::Gene;
using genetic::Random;
using genetic::Region;
using genetic::Shape;

double distance(const Gene<3>& a, const Gene<3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

TEST(Region, BoxAcceptsCornersInAnyOrder) {
  // Thesis GT3 front CHAS_UppFor: x printed as 82.2 then 42.2.
  const auto box = Region<3>::box({82.2, 373.2, 152.5}, {42.2, 653.2, 552.5});
  EXPECT_EQ(box.lower(), (Gene<3>{42.2, 373.2, 152.5}));
  EXPECT_EQ(box.upper(), (Gene<3>{82.2, 653.2, 552.5}));
}

TEST(Region, BoxProjectionIsTheNearestPoint) {
  const auto box = Region<3>::box({0, 0, 0}, {1, 2, 3});
  EXPECT_EQ(box.nearest({0.5, 1, 1}), (Gene<3>{0.5, 1, 1}));  // inside: unchanged
  EXPECT_EQ(box.nearest({-1, 5, 1}), (Gene<3>{0, 2, 1}));     // clamped per axis
  // No sampled point of the box is nearer to an outside point than its projection.
  const Gene<3> outside{3, -2, 1.5};
  const Gene<3> projected = box.nearest(outside);
  Random random(7, 0, 0, genetic::Stream::initialization);
  for (int i = 0; i < 2000; ++i)
    EXPECT_GE(distance(box.sample(random), outside), distance(projected, outside) - 1e-12);
}

TEST(Region, SphereProjectionIsTheNearestPoint) {
  const auto sphere = Region<3>::sphere({1, 1, 1}, 2);
  const Gene<3> projected = sphere.nearest({1, 1, 11});  // straight above the centre
  EXPECT_DOUBLE_EQ(projected[0], 1);
  EXPECT_DOUBLE_EQ(projected[1], 1);
  EXPECT_DOUBLE_EQ(projected[2], 3);
  const Gene<3> far{7, -5, 4};
  const Gene<3> p = sphere.nearest(far);
  EXPECT_NEAR(distance(p, {1, 1, 1}), 2, 1e-12);
  EXPECT_NEAR(distance(p, far), distance(far, {1, 1, 1}) - 2, 1e-12);  // on the centre ray
  EXPECT_EQ(sphere.nearest({1.5, 0.5, 1}), (Gene<3>{1.5, 0.5, 1}));
}

TEST(Region, SphereSamplesAreUniformInVolume) {
  const auto sphere = Region<3>::sphere({0, 0, 0}, 1);
  Random random(3, 0, 0, genetic::Stream::initialization);
  int inner = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double r = distance(sphere.sample(random), {0, 0, 0});
    ASSERT_LE(r, 1.0 + 1e-12);
    inner += r < 0.5;
  }
  // A uniform ball has (1/2)^3 = 1/8 of its volume inside half the radius; 5 sigma tolerance.
  EXPECT_NEAR(inner / double(n), 0.125, 5 * std::sqrt(0.125 * 0.875 / n));
}

TEST(Region, DegenerateBoxIsAllowed) {
  // GT3 front CHAS_TiePnt: both corners at y = 472.4.
  const auto box = Region<3>::box({-215.0, 472.4, 110.0}, {-105.0, 472.4, 310.0});
  Random random(1, 0, 0, genetic::Stream::initialization);
  EXPECT_EQ(box.sample(random)[1], 472.4);
}

// Points drawn uniformly in the box [lo, hi], by the test's own generator use.
std::vector<Gene<3>> uniform_points(const Gene<3>& lo, const Gene<3>& hi, int n, std::uint64_t seed) {
  Random random(seed, 0, 0, genetic::Stream::selection);
  std::vector<Gene<3>> out(n);
  for (auto& p : out)
    for (int c = 0; c < 3; ++c) p[c] = random.uniform(lo[c], hi[c]);
  return out;
}

// q is the nearest point of a closed convex set S to p exactly when (p - q) . (x - q) <= 0 for
// every x in S (the projection's variational inequality). `members` are points of S found by
// rejection from a box with the test's own membership formula.
void expect_projection(const Gene<3>& p, const Gene<3>& q, const std::vector<Gene<3>>& members) {
  const auto away = solids::minus(p, q);
  for (const auto& x : members) ASSERT_LE(solids::dot(away, solids::minus(x, q)), 1e-9) << "p " << p[0] << "," << p[1] << "," << p[2];
}

// An oblique cylinder: ends a, b, radius 1.5.
const Gene<3> ca{1, 2, 3}, cb{4, -2, 5};
constexpr double cr = 1.5;

TEST(Region, CylinderProjectionIsTheNearestPoint) {
  const auto cylinder = Region<3>::cylinder(ca, cb, cr);
  // Its bounding box, from the end discs: reach r * sqrt(1 - u_c^2), u = (3, -4, 2) / sqrt(29).
  for (int c = 0; c < 3; ++c) {
    const double u = (cb[c] - ca[c]) / std::sqrt(29.0), reach = cr * std::sqrt(1 - u * u);
    EXPECT_NEAR(cylinder.lower()[c], std::min(ca[c], cb[c]) - reach, 1e-12);
    EXPECT_NEAR(cylinder.upper()[c], std::max(ca[c], cb[c]) + reach, 1e-12);
  }
  std::vector<Gene<3>> members;
  for (const auto& x : uniform_points(cylinder.lower(), cylinder.upper(), 20000, 1))
    if (solids::in_cylinder(x, ca, cb, cr, 0)) members.push_back(x);
  // Outside points beside the side, beyond each cap and beyond the rims; inside ones stay.
  for (const auto& p : uniform_points({-6, -8, -4}, {11, 8, 12}, 300, 2)) {
    const Gene<3> q = cylinder.nearest(p);
    ASSERT_TRUE(solids::in_cylinder(q, ca, cb, cr, 1e-12));
    if (solids::in_cylinder(p, ca, cb, cr, 0)) {
      EXPECT_EQ(q, p);
      continue;
    }
    expect_projection(p, q, members);
  }
  // By hand: straight out from the middle of the side, and straight out beyond end a.
  const Gene<3> mid{2.5, 0, 4}, side{0.0, 1.0 / std::sqrt(5.0), 2.0 / std::sqrt(5.0)};  // side . (b - a) = 0
  const Gene<3> q = cylinder.nearest({mid[0] + 10 * side[0], mid[1] + 10 * side[1], mid[2] + 10 * side[2]});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(q[c], mid[c] + cr * side[c], 1e-12);
  const Gene<3> beyond = cylinder.nearest({1 - 3, 2 + 4, 3 - 2});  // a - (b - a): on the axis
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(beyond[c], ca[c], 1e-12);
}

// Ellipsoid centre (1, -1, 2), semi-axes 3, 1, 0.5.
const Gene<3> ec{1, -1, 2}, ee{3, 1, 0.5};

TEST(Region, EllipsoidProjectionIsTheNearestPoint) {
  const auto ellipsoid = Region<3>::ellipsoid(ec, ee);
  std::vector<Gene<3>> members;
  for (const auto& x : uniform_points(ellipsoid.lower(), ellipsoid.upper(), 20000, 3))
    if (solids::in_ellipsoid(x, ec, ee, 0)) members.push_back(x);
  std::vector<Gene<3>> points = uniform_points({-6, -5, -2}, {8, 3, 6}, 300, 4);
  points.push_back({1, -1, 9});       // on the short axis
  points.push_back({1e4, -1, 2});     // far along the long axis
  points.push_back({1, 5, 2.0001});   // almost in a symmetry plane
  points.push_back({4.0001, -1, 2});  // just outside a vertex
  for (const auto& p : points) {
    const Gene<3> q = ellipsoid.nearest(p);
    if (solids::in_ellipsoid(p, ec, ee, 0)) {
      EXPECT_EQ(q, p);
      continue;
    }
    // On the surface, with p - q along the outward normal (q - c) / e^2 there.
    double level = 0;
    Gene<3> normal;
    for (int c = 0; c < 3; ++c) {
      level += std::pow((q[c] - ec[c]) / ee[c], 2);
      normal[c] = (q[c] - ec[c]) / (ee[c] * ee[c]);
    }
    EXPECT_NEAR(level, 1, 1e-12);
    EXPECT_LE(level, 1 + 1e-15);  // never outside
    const auto away = solids::minus(p, q);
    const double cosine = solids::dot(away, normal) / std::sqrt(solids::dot(away, away) * solids::dot(normal, normal));
    EXPECT_NEAR(cosine, 1, 1e-9);
    expect_projection(p, q, members);
  }
  EXPECT_NEAR(ellipsoid.nearest({1, -1, 9})[2], 2.5, 1e-12);
}

TEST(Region, CylinderAndEllipsoidSamplesAreUniformInVolume) {
  const int n = 20000;
  const auto within = [&](double fraction, int count) {  // 5 binomial standard deviations
    EXPECT_NEAR(count / double(n), fraction, 5 * std::sqrt(fraction * (1 - fraction) / n));
  };
  const auto cylinder = Region<3>::cylinder(ca, cb, cr);
  Random random(5, 0, 0, genetic::Stream::initialization);
  int thin = 0, near_a = 0;
  for (int i = 0; i < n; ++i) {
    const Gene<3> p = cylinder.sample(random);
    ASSERT_TRUE(solids::in_cylinder(p, ca, cb, cr, 1e-12));
    thin += solids::in_cylinder(p, ca, cb, cr / 2, 0);                     // volume 1/4
    near_a += solids::distance(p, ca) < solids::distance(p, cb);  // the half nearer end a
  }
  within(0.25, thin);
  within(0.5, near_a);
  const auto ellipsoid = Region<3>::ellipsoid(ec, ee);
  int core = 0, cap = 0;
  for (int i = 0; i < n; ++i) {
    const Gene<3> p = ellipsoid.sample(random);
    ASSERT_TRUE(solids::in_ellipsoid(p, ec, ee, 1e-12));
    core += solids::in_ellipsoid(p, ec, {1.5, 0.5, 0.25}, 0);  // (1/2)^3 of the volume
    cap += p[0] - ec[0] > 1.5;  // a unit-ball cap of height 1/2: (pi h^2 (3 - h) / 3) / (4 pi / 3) = 5/32
  }
  within(0.125, core);
  within(5.0 / 32, cap);
}

// Box [0, 10]^3 less a sphere and a cylinder lying wholly inside it, apart.
const Gene<3> sc{3, 3, 3};
constexpr double sr = 2;
const Gene<3> ka{6, 7, 2}, kb{8, 7, 8};
constexpr double kr = 1.5;
Region<3> box_less_two() {
  return Region<3>::box({0, 0, 0}, {10, 10, 10}).excluding({Shape<3>::sphere(sc, sr), Shape<3>::cylinder(ka, kb, kr)});
}
bool allowed(const Gene<3>& p) {  // as the test's own formulas see it
  return solids::in_box(p, {0, 0, 0}, {10, 10, 10}, 1e-12) && solids::distance(p, sc) >= sr - 1e-9 &&
         !solids::in_cylinder(p, ka, kb, kr, -1e-9);
}

TEST(Region, ExcludedPointsGoToTheNearestAllowedPoint) {
  const Region<3> region = box_less_two();
  std::vector<Gene<3>> allowed_points;
  for (const auto& x : uniform_points({0, 0, 0}, {10, 10, 10}, 40000, 6))
    if (allowed(x)) allowed_points.push_back(x);
  // By hand: inside the sphere, out along the radius; on the cylinder's axis near its end b,
  // out through that cap; allowed points stay.
  const Gene<3> radial = region.nearest({3.5, 3, 3});
  EXPECT_NEAR(radial[0], 5, 1e-12);
  const Gene<3> cap = region.nearest({7.9, 7, 7.7});  // a + 0.95 (b - a): 0.05 * sqrt(40) from the cap
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(cap[c], kb[c], 1e-12);
  EXPECT_EQ(region.nearest({9, 9, 9}), (Gene<3>{9, 9, 9}));
  // Points of the box inside an exclusion: the nearest allowed point (no allowed point nearer
  // among 40000), since here the nearest point of each exclusion's surface lies in the box,
  // outside the other one.
  int moved = 0;
  for (const auto& p : uniform_points({0, 0, 0}, {10, 10, 10}, 3000, 7)) {
    const Gene<3> q = region.nearest(p);
    ASSERT_TRUE(allowed(q));
    if (allowed(p)) {
      EXPECT_EQ(q, p);
      continue;
    }
    ++moved;
    const double d = solids::distance(p, q);
    for (const auto& x : allowed_points) ASSERT_GE(solids::distance(p, x), d - 1e-9);
  }
  EXPECT_GT(moved, 100);
}

TEST(Region, WhereTheNearestSurfacePointIsNotAllowedTheRuleStillGivesAnAllowedPoint) {
  // An exclusion covering x < 4 and reaching out of the box: from (1, 5, 5) the nearest face
  // (x = -1) leaves the box and comes back inside; the next face, x = 4, gives the answer.
  const auto slab = Region<3>::box({0, 0, 0}, {10, 10, 10}).excluding({Shape<3>::box({-1, -1, -1}, {4, 11, 11})});
  EXPECT_EQ(slab.nearest({1, 5, 5}), (Gene<3>{4, 5, 5}));
  // From outside the box: (-5, 5, 5) projects to the box at (0, 5, 5), the centre of a keep-out
  // sphere; the rule takes the radial exit along +x, (3, 5, 5), allowed but not the nearest
  // allowed point ((0, 8, 5) is sqrt(34) < 8 away): the documented rule, not an exact answer.
  const auto bitten = Region<3>::box({0, 0, 0}, {10, 10, 10}).excluding({Shape<3>::sphere({0, 5, 5}, 3)});
  const Gene<3> q = bitten.nearest({-5, 5, 5});
  EXPECT_NEAR(q[0], 3, 1e-12);
  EXPECT_EQ(q[1], 5);
  EXPECT_EQ(q[2], 5);
  // Two crossing slabs through a ball: every face exit of (0.5, 0.2, 0) lands in the other slab,
  // so the answer is the nearest anchor: allowed, and the same every time.
  const auto crossed = Region<3>::sphere({0, 0, 0}, 10).excluding(
      {Shape<3>::box({-1, -20, -20}, {1, 20, 20}), Shape<3>::box({-20, -1, -20}, {20, 1, 20})});
  const Gene<3> fallback = crossed.nearest({0.5, 0.2, 0});
  EXPECT_TRUE(solids::in_sphere(fallback, {0, 0, 0}, 10, 1e-12));
  EXPECT_TRUE(std::fabs(fallback[0]) >= 1 && std::fabs(fallback[1]) >= 1);
  EXPECT_EQ(crossed.nearest({0.5, 0.2, 0}), fallback);
  // Whatever the point, the answer is allowed.
  for (const auto& p : uniform_points({-15, -15, -15}, {15, 15, 15}, 5000, 8)) {
    const Gene<3> r = crossed.nearest(p);
    ASSERT_TRUE(solids::in_sphere(r, {0, 0, 0}, 10, 1e-9));
    ASSERT_TRUE(std::fabs(r[0]) >= 1 - 1e-9 && std::fabs(r[1]) >= 1 - 1e-9) << p[0] << "," << p[1] << "," << p[2];
  }
}

TEST(Region, SamplesAvoidExclusionsAndStayUniform) {
  // [0, 1]^3 less [0, 0.5]^3: 7/8 of the box allowed, of which x < 0.5 holds 3/8: 3/7.
  const auto region = Region<3>::box({0, 0, 0}, {1, 1, 1}).excluding({Shape<3>::box({0, 0, 0}, {0.5, 0.5, 0.5})});
  Random random(9, 0, 0, genetic::Stream::initialization);
  const int n = 20000;
  int low = 0;
  for (int i = 0; i < n; ++i) {
    const Gene<3> p = region.sample(random);
    ASSERT_FALSE(solids::in_box(p, {0, 0, 0}, {0.5, 0.5, 0.5}, -1e-12));
    low += p[0] < 0.5;
  }
  EXPECT_NEAR(low / double(n), 3.0 / 7, 5 * std::sqrt(3.0 / 7 * 4.0 / 7 / n));
  // Soft regions sample the same way.
  const auto soft = Region<3>(Shape<3>::box({0, 0, 0}, {1, 1, 1}), genetic::Boundary::soft)
                        .excluding({Shape<3>::box({0, 0, 0}, {0.5, 0.5, 0.5})});
  Random again(9, 0, 0, genetic::Stream::initialization), first(9, 0, 0, genetic::Stream::initialization);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(soft.sample(again), region.sample(first));
}

TEST(Region, BadShapesAreRejected) {
  EXPECT_THROW(Region<3>::sphere({0, 0, 0}, -1), std::invalid_argument);
  EXPECT_THROW(Region<1>::box({NAN}, {1}), std::invalid_argument);
  EXPECT_THROW(Region<3>::cylinder({0, 0, 0}, {0, 0, 1}, 0), std::invalid_argument);
  EXPECT_THROW(Region<3>::cylinder({0, 0, 0}, {0, 0, 1}, -2), std::invalid_argument);
  EXPECT_THROW(Region<3>::cylinder({1, 2, 3}, {1, 2, 3}, 1), std::invalid_argument);
  EXPECT_THROW(Region<3>::cylinder({0, 0, INFINITY}, {0, 0, 1}, 1), std::invalid_argument);
  EXPECT_THROW(Region<3>::ellipsoid({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(Region<3>::ellipsoid({0, 0, 0}, {1, NAN, 1}), std::invalid_argument);
  const auto unit = Region<3>::box({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(unit.excluding({Shape<3>::box({-1, -1, -1}, {2, 2, 2})}), std::invalid_argument);   // nothing left
  // A ball about the centre leaves the corners: 0.2 % of the cube at radius 0.8, 4 % at 0.7.
  EXPECT_THROW(unit.excluding({Shape<3>::sphere({0.5, 0.5, 0.5}, 0.8)}), std::invalid_argument);
  EXPECT_THROW(unit.excluding({Shape<3>::ellipsoid({0, 0, 0}, {1, 1, 1})}), std::invalid_argument);
  EXPECT_NO_THROW(unit.excluding({Shape<3>::sphere({0.5, 0.5, 0.5}, 0.7)}));
}

}  // namespace
