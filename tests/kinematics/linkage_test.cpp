// Every constraint kind's Jacobian against central finite differences, on a made-up linkage of
// two moving bodies where each kind joins a moving body to the chassis and to the other body.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/linkage.hpp"

namespace hardpoint {
namespace {

const Vec3 kRackAxis = Vec3(0, 1, 0.1).normalized();

Linkage two_bodies() {
  Linkage l;
  l.bodies = 2;
  l.reference = {Vec3(0, 700, 300), Vec3(0, 300, 500)};
  l.add(distance({0, {50, 650, 150}}, {kChassis, {100, 300, 150}}));
  Constraint rack = distance({0, {120, 650, 200}}, {kChassis, {120, 250, 200}});
  rack.steered = true;
  l.add(rack);
  l.add(distance({0, {0, 680, 400}}, {1, {20, 320, 480}}));  // a rod between the bodies
  for (const Constraint& c : rotation_about_axis(1, {-40, 300, 500}, {60, 310, 505})) l.add(c);
  l.add(point_on_line({0, {72, 690, 628}}, {1, {0, 330, 520}}, {0.2, 1, 0.3}));  // line on body 1
  Constraint ground{Constraint::Kind::Ground, {0, {0, 700, 300}}, {}};
  ground.length = 300;
  ground.direction = Vec3(0.02, 1, -0.03).normalized();
  l.add(ground);
  return l;
}

TEST(ConstraintKinds, JacobianEqualsCentralFiniteDifferences) {
  const Linkage l = two_bodies();
  ASSERT_EQ(l.rows, 1 + 1 + 1 + 3 + 2 + 2 + 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    VecN d(l.unknowns());
    for (int k = 0; k < l.unknowns(); ++k) d[k] = k % 6 < 3 ? 0.05 * u(rng) : 20 * u(rng);
    const Pose pose = perturbed(l, Pose{}, d);
    CornerInput in{Vec3(0.02 * u(rng), 0.03 * u(rng), 1).normalized(), 10 * u(rng), 15 * u(rng)};
    in.tie_rate = kRackAxis;  // the steered tie rod's inner end moves along it with the rack
    in.tie = in.rack * in.tie_rate;
    VecN f;
    MatN J;
    linkage_residual(l, in, pose, f, &J);
    // The solver's first step after a ground move reads this row alone: it must be the same.
    EXPECT_EQ(ground_residual(l, in, pose), f[l.ground_row]);
    ASSERT_EQ(J.rows(), l.rows);
    ASSERT_EQ(J.cols(), l.unknowns());
    for (int k = 0; k < l.unknowns(); ++k) {
      const double h = k % 6 < 3 ? 1e-6 : 1e-4;
      const VecN e = VecN::Unit(l.unknowns(), k) * h;
      VecN plus, minus;
      linkage_residual(l, in, perturbed(l, pose, e), plus, static_cast<MatN*>(nullptr));
      linkage_residual(l, in, perturbed(l, pose, VecN(-e)), minus, static_cast<MatN*>(nullptr));
      const VecN fd = (plus - minus) / (2 * h);
      for (int row = 0; row < l.rows; ++row)
        EXPECT_NEAR(J(row, k), fd[row], 1e-6 * (1 + std::abs(fd[row]))) << "row " << row << " column " << k;
    }
    // And the derivative with respect to the rack travel (rack_derivative).
    const VecN rack = rack_derivative(l, in, pose);
    ASSERT_EQ(rack.size(), l.rows);
    const double h = 1e-4;
    VecN plus, minus;
    in.tie += h * in.tie_rate;
    linkage_residual(l, in, pose, plus, static_cast<MatN*>(nullptr));
    in.tie -= 2 * h * in.tie_rate;
    linkage_residual(l, in, pose, minus, static_cast<MatN*>(nullptr));
    const VecN fd = (plus - minus) / (2 * h);
    EXPECT_GT(std::abs(fd[1]), 0.5);  // the rack-driven row, the only one that moves
    for (int row = 0; row < l.rows; ++row) EXPECT_NEAR(rack[row], fd[row], 1e-8) << "rack, row " << row;
  }
}

TEST(ConstraintKinds, ResidualsVanishAtTheStaticPosition) {
  const Linkage l = two_bodies();
  VecN f;
  // Ground offset chosen so the wheel touches: centre height minus r sqrt(1 - a_z^2).
  const Vec3 a = l.constraint[std::size_t(l.constraints - 1)].direction;
  const CornerInput in{Vec3::UnitZ(), 300 - 300 * std::sqrt(1 - a.z() * a.z()), 0};
  linkage_residual(l, in, Pose{}, f, static_cast<MatN*>(nullptr));
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
  // The ground 7 mm higher: the wheel is 7 mm into it.
  EXPECT_NEAR(ground_residual(l, {in.ground_normal, in.ground_offset + 7, 0}, Pose{}), -7, 1e-12);
}

}  // namespace
}  // namespace hardpoint
