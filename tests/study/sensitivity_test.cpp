// Sensitivities against a derivative done by hand: the kingpin inclination of the planar
// double wishbone at its static position (tests/kinematics/test_models.hpp) is pure geometry
// of the two ball joints, kpi = atan2(-(y_u - y_l), z_u - z_l) (docs/channels.md), so its
// derivative with respect to the upper ball joint's coordinates is known in closed form.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../kinematics/test_models.hpp"
#include "study/sensitivity.hpp"

namespace hardpoint::study {
namespace {

Study kpi_study() {
  Study s;
  s.name = "planar kpi";
  s.baseline = test::Planar{}.spec();
  const Vec3 p = at(s.baseline.axle(Axle::Front).left, "UPRI_UppPnt");
  DesignVariable v{"UPRI_UppPnt", Axle::Front, true, Side::Left,
                   genetic::Region<3>::sphere({p.x(), p.y(), p.z()}, 5)};
  s.design = {v};
  s.evaluations = {{"static", SweepSpec{Motion::Heave, 0, 0, 1, {}, {}, {}}, {}, {}}};
  Objective kpi, camber;
  kpi.name = "kpi";
  kpi.channel = "kpi_fl";  // target 0, weight 1, scaling 1: one step, f = |kpi|
  camber.name = "camber";
  camber.channel = "camber_fl";  // the wheel's own static camber (0): no ball joint moves it
  s.objectives = {kpi, camber};
  return s;
}

TEST(Sensitivity, KingpinInclinationMatchesItsDerivativeByHand) {
  const StudyProblem p(kpi_study());
  const Sensitivity s = sensitivity(p, p.baseline_genome());
  ASSERT_EQ(s.rows.size(), 3u);
  // Upper ball joint (0, 650, 450), lower (0, 700, 150): a = -(650 - 700) = 50, b = 300,
  // kpi = atan2(a, b) = 9.46 deg > 0, so f = kpi. d atan2(a, b) = (b da - a db) / (a^2 + b^2):
  // d/dy_u (da = -1): -300 / 92500 rad/mm; d/dz_u (db = 1): -50 / 92500; d/dx_u: 0.
  const double deg = 180 / std::numbers::pi;
  const double expected[3] = {0, -300.0 / 92500 * deg, -50.0 / 92500 * deg};  // -0.18582, -0.03097 deg/mm
  for (std::size_t c = 0; c < 3; ++c) {
    const Sensitivity::Row& r = s.rows[c];
    EXPECT_EQ(r.coordinate, std::string("UPRI_UppPnt_front_") + "xyz"[c]);
    EXPECT_EQ(r.difference, Sensitivity::Difference::Central);
    EXPECT_NEAR(r.objectives[0], expected[c], 1e-6) << r.coordinate;
    EXPECT_NEAR(r.objectives[1], 0, 1e-9) << r.coordinate;
    EXPECT_NEAR(r.overall, expected[c] / 2, 1e-6) << r.coordinate;  // the mean of the two (eq. 31)
  }
  EXPECT_EQ(s.step, 0.01);
}

// The differences are extrapolated (Richardson) to an error of order step^4: even a 5 mm step,
// where a central difference is off by (5/300)^2-ish, stays within 1e-4 of the derivative by hand.
TEST(Sensitivity, ExtrapolatedDifferencesHold1e4RelativeAtALargeStep) {
  const StudyProblem p(kpi_study());
  const Sensitivity s = sensitivity(p, p.baseline_genome(), {5});
  const double deg = 180 / std::numbers::pi;
  const double expected[3] = {0, -300.0 / 92500 * deg, -50.0 / 92500 * deg};  // as above
  EXPECT_NEAR(s.rows[0].objectives[0], 0, 1e-9);
  for (std::size_t c = 1; c < 3; ++c)
    EXPECT_NEAR(s.rows[c].objectives[0], expected[c], 1e-4 * std::abs(expected[c])) << s.rows[c].coordinate;
}

// A step outside 1e-4..10 mm is refused with the range: 1e300 made every derivative NaN,
// 1e-300 every one 0.
TEST(Sensitivity, AStepMustBeInItsRange) {
  const StudyProblem p(kpi_study());
  for (double bad : {0.0, 1e-300, 1e-5, 11.0, 1e300, std::nan("")})
    EXPECT_THAT([&] { sensitivity(p, p.baseline_genome(), {bad}); },
                ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("sensitivity step: expected 0.0001 to 10 mm")))
        << bad;
}

}  // namespace
}  // namespace hardpoint::study
