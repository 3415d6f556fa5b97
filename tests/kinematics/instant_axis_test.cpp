// Roll and pitch about the instantaneous axes (docs/conventions.md): a swing-axle car whose
// roll centres are found by hand, the property that every step turns the body about the axis
// through that step's own centres, mirror symmetry, and the failures.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <functional>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using test::value;

SweepResult sweep(const Model& m, Motion mo, double from, double to, double step, bool instant_roll,
                  bool instant_pitch = false) {
  SweepSpec spec{mo, from, to, step, {}, {}, {}};
  spec.instant_roll = instant_roll;
  spec.instant_pitch = instant_pitch;
  SweepOptions opt;
  opt.positions = true;
  return run_sweep(m, spec, opt);
}

// The body's rigid motion from row a to row b, from its chassis points (not the rack-driven
// tie-rod ends), as x_b = T x_a.
Eigen::Isometry3d increment(const SweepResult& r, std::size_t a, std::size_t b) {
  std::vector<Vec3> from, to;
  for (Corner c : kCorners)
    for (const TypePoint& t : r.layout.axle[int(axle_of(c))].points)
      if (t.body == kChassis && t.point != Point::CHAS_TiePnt) {
        from.push_back(test::position(r, a, t.point, c));
        to.push_back(test::position(r, b, t.point, c));
      }
  const auto matrix = [](const std::vector<Vec3>& v) {
    return Eigen::Matrix3Xd(Eigen::Map<const Eigen::Matrix3Xd>(v.data()->data(), 3, Eigen::Index(v.size())));
  };
  return Eigen::Isometry3d(Eigen::umeyama(matrix(from), matrix(to), false));
}

double angle_deg(const Eigen::Isometry3d& t) { return deg(Eigen::AngleAxisd(t.rotation()).angle()); }

// A swing axle on each axle: both A-arms pivot about one chassis axis parallel to x, so the
// wheel carrier turns about that axis, its front-view instant centre, fixed in the body at
// (y, z) = (200, p) with p = 150 front, 300 rear. The tie rod is parallel to and as long as the
// lower arm, so the motion stays planar.
Model swing_axles() {
  ModelSpec s = test::Planar{}.spec();
  for (Axle a : kAxles) {
    const double x0 = a == Axle::Front ? 0 : -2500, pivot_z = a == Axle::Front ? 150 : 300;
    Hardpoints& h = s.axle(a).left;
    at(h, "CHAS_LowFor") = {x0 + 100, 200, pivot_z};
    at(h, "CHAS_LowAft") = {x0 - 100, 200, pivot_z};
    at(h, "CHAS_UppFor") = {x0 + 50, 200, pivot_z};
    at(h, "CHAS_UppAft") = {x0 - 50, 200, pivot_z};
    at(h, "CHAS_TiePnt") = {x0 + 150, 200, pivot_z};
  }
  return build_model(s);
}

TEST(InstantRollAxis, SwingAxlesTurnAboutTheAxisThroughTheirHandComputedRollCentres) {
  // Hand calculation, at the static position. Each contact patch (half track 800, on the
  // ground) moves about its carrier's instant centre (200, p), so the line through the patch
  // normal to its velocity is the line from (800, 0) through (200, p); by symmetry the two
  // wheels' lines meet on the centreline, at z = p * 800 / (800 - 200):
  //   front: 150 * 800 / 600 = 200 mm, rear: 300 * 800 / 600 = 400 mm.
  // The roll axis runs through (0, 0, 200) and (-2500, 0, 400): points on it stay where they
  // are when the body turns about it, to first order in the step (0.01 deg here).
  const Model m = swing_axles();
  const std::array<Vec3, 2> centre{Vec3(0, 0, 200), Vec3(-2500, 0, 400)};
  const SweepResult instant = sweep(m, Motion::Roll, 0, 0.01, 0.01, true);
  ASSERT_TRUE(instant.complete());
  ASSERT_EQ(instant.rows, 2u);
  EXPECT_NEAR(value(instant, 0, "roll_centre_z_front"), 200, 1e-6);
  const Eigen::Isometry3d t = increment(instant, 0, 1);
  EXPECT_NEAR(angle_deg(t), 0.01, 1e-9);
  // Turning 0.01 deg (1.7e-4 rad) about an axis d mm away moves a point 1.7e-4 d mm: the
  // fixed ground axis (200 and 400 mm below these centres) moves them 0.035 and 0.07 mm.
  for (const Vec3& c : centre) EXPECT_LT((t * c - c).norm(), 2e-3) << c.transpose();
  const Eigen::Isometry3d fixed = increment(sweep(m, Motion::Roll, 0, 0.01, 0.01, false), 0, 1);
  for (const Vec3& c : centre) EXPECT_GT((fixed * c - c).norm(), 0.03) << c.transpose();
}

// Every step of a sweep about the instantaneous axis, walked outward from the static step,
// turns the body by the step about an axis through the centres reported at that step: those
// points are fixed points of the step's rigid motion.
void expect_turns_about_own_centres(const SweepResult& r, double step,
                                    const std::function<std::array<Vec3, 2>(std::size_t)>& centres) {
  const std::size_t s = r.rows / 2;  // the static step of a symmetric range
  for (std::size_t k = 0; k < r.rows; ++k) {
    if (k == s) continue;
    const std::size_t previous = k > s ? k - 1 : k + 1;
    const Eigen::Isometry3d t = increment(r, previous, k);
    EXPECT_NEAR(angle_deg(t), step, 1e-7) << "row " << k;
    for (const Vec3& c : centres(k)) EXPECT_LT((t * c - c).norm(), 1e-5) << "row " << k << ": " << c.transpose();
  }
}

// The front and rear roll centres of row k, at their axle's contact patches' mean x.
std::array<Vec3, 2> roll_centres(const SweepResult& r, std::size_t k) {
  std::array<Vec3, 2> c;
  for (int a = 0; a < 2; ++a) {
    const std::string axle = a == 0 ? "front" : "rear", l = a == 0 ? "fl" : "rl", rr = a == 0 ? "fr" : "rr";
    c[a] = Vec3(0.5 * (value(r, k, "contact_patch_x_" + l) + value(r, k, "contact_patch_x_" + rr)),
                value(r, k, "roll_centre_y_" + axle), value(r, k, "roll_centre_z_" + axle));
  }
  return c;
}

// The left and right pitch centres of row k, at their side's contact patches' mean y.
std::array<Vec3, 2> pitch_centres(const SweepResult& r, std::size_t k) {
  std::array<Vec3, 2> c;
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? "left" : "right", f = s == 0 ? "fl" : "fr", b = s == 0 ? "rl" : "rr";
    c[s] = Vec3(value(r, k, "pitch_centre_x_" + side),
                0.5 * (value(r, k, "contact_patch_y_" + f) + value(r, k, "contact_patch_y_" + b)),
                value(r, k, "pitch_centre_z_" + side));
  }
  return c;
}

TEST(InstantRollAxis, EveryStepTurnsAboutTheAxisThroughThatStepsOwnRollCentres) {
  const SweepResult r = sweep(test::gt3(), Motion::Roll, -3, 3, 0.5, true);
  ASSERT_TRUE(r.complete());
  expect_turns_about_own_centres(r, 0.5, [&](std::size_t k) { return roll_centres(r, k); });
}

TEST(InstantPitchAxis, EveryStepTurnsAboutTheAxisThroughThatStepsOwnPitchCentres) {
  const SweepResult r = sweep(test::gt3(), Motion::Pitch, -1, 1, 0.25, false, true);
  ASSERT_TRUE(r.complete());
  expect_turns_about_own_centres(r, 0.25, [&](std::size_t k) { return pitch_centres(r, k); });
}

// Every shipped two-axle example, about both instantaneous axes, over the range in which its
// axes exist. The FSAE car's rear roll centre is low (11 mm) and runs sideways fast in roll:
// the plain iteration (each guess the last position's centres) contracted by only 0.8 per
// iteration and stopped 0.22 mm short at the first 0.5 deg step. Along the path its rear roll
// centre then runs off sideways (232 mm at 0.5 deg, 1036 mm at 0.9 deg in 0.05 deg steps):
// past about 0.95 deg the axis no longer exists. The Chrono car's two identical axles give
// parallel side-view lines: no pitch centre even at static, so no instantaneous pitch axis.
TEST(InstantAxes, SettleOnEveryShippedExample) {
  struct Case {
    std::string example;
    double roll, pitch;  // +- range, deg; pitch 0: no pitch centre
  };
  for (const Case& c : {Case{"gt3/gt3.yaml", 3, 1.5}, {"macpherson/model.yaml", 3, 1.5}, {"fsae/model.yaml", 0.5, 1},
                        {"fsae/model-tbar.yaml", 0.5, 1}, {"chrono/chrono.yaml", 3, 0}}) {
    SCOPED_TRACE(c.example);
    const Model m = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + c.example);
    const SweepResult roll = sweep(m, Motion::Roll, -c.roll, c.roll, 0.5, true);
    ASSERT_TRUE(roll.complete()) << roll.failures[0].message();
    expect_turns_about_own_centres(roll, 0.5, [&](std::size_t k) { return roll_centres(roll, k); });
    const SweepResult pitch = sweep(m, Motion::Pitch, -std::max(c.pitch, 0.25), std::max(c.pitch, 0.25), 0.25, false, true);
    if (c.pitch == 0) {
      ASSERT_FALSE(pitch.complete());
      EXPECT_NE(pitch.failures[0].message().find("the instantaneous pitch axis is undefined (a pitch centre is at infinity)"),
                std::string::npos) << pitch.failures[0].message();
      continue;
    }
    ASSERT_TRUE(pitch.complete()) << pitch.failures[0].message();
    expect_turns_about_own_centres(pitch, 0.25, [&](std::size_t k) { return pitch_centres(pitch, k); });
  }
}

// The FSAE car's rear roll centre runs off sideways along the instantaneous-roll path: 1/y
// falls towards 0, faster than linearly (1/y is concave in the angle: its differences over
// 0.05 deg grow), so the straight line through its last two solved values bounds from above
// where it reaches 0, where the axis ends. A step that does not settle is halved, and the
// sweep says how far the axis settled, with its centres there: past the last solved step,
// below that bound, the rear centre far off (beyond three half tracks, 600 mm), the front one
// near the middle. The path depends on the steps (docs/conventions.md): in 0.5 deg steps the
// rear centre runs off sooner, and there too the failure is that centre running off.
TEST(InstantRollAxis, WhereTheAxisEndsTheSweepSaysHowFarItSettledAndWhereItsCentresWere) {
  const Model m = test::fsae();
  const SweepResult fine = sweep(m, Motion::Roll, 0, 1.2, 0.05, true);
  ASSERT_EQ(fine.failures.size(), 1u);
  const std::size_t n = fine.rows - 1;
  const double last = fine.at(n, 0);
  ASSERT_GT(last, 0.9);
  const double a = 1 / value(fine, n - 1, "roll_centre_y_rear"), b = 1 / value(fine, n, "roll_centre_y_rear");
  ASSERT_GT(a - b, 1 / value(fine, n - 2, "roll_centre_y_rear") - a);  // concave
  const double bound = last + 0.05 * b / (a - b);
  const SweepFailure& f = fine.failures[0];
  ASSERT_EQ(f.axis, Motion::Roll);
  EXPECT_EQ(f.value, last + 0.05);
  EXPECT_GT(f.settled, last) << f.message();
  EXPECT_LT(f.settled, bound) << f.message();
  EXPECT_GT(f.centres[1], 1800) << f.message();
  EXPECT_LT(std::abs(f.centres[0]), 200) << f.message();
  const SweepResult coarse = sweep(m, Motion::Roll, -2, 2, 0.5, true);
  ASSERT_EQ(coarse.rows, 3u);  // -0.5, 0, +0.5
  ASSERT_EQ(coarse.failures.size(), 2u);
  for (const SweepFailure& c : coarse.failures) {
    const double side = c.value > 0 ? 1 : -1;
    EXPECT_EQ(c.value, side);
    EXPECT_GT(side * c.settled, 0.5) << c.message();
    EXPECT_GT(side * c.centres[1], 1800) << c.message();
    EXPECT_NE(c.message().find(fmt::format("roll {:+g} deg: the instantaneous roll axis did not settle", side)),
              std::string::npos) << c.message();
    EXPECT_NE(c.message().find(fmt::format("it settled up to roll {:+g} deg", c.settled)), std::string::npos)
        << c.message();
  }
  // Where an engineer goes on (docs/conventions.md): the fixed axis through the static roll
  // centres, the instantaneous axis of the static position, solves every step to 2 deg.
  const std::array<Vec3, 2> rc = roll_centres(coarse, 1);
  ASSERT_EQ(coarse.at(1, 0), 0);
  SweepSpec spec{Motion::Roll, -2, 2, 0.5, {}, {}, {}};
  spec.roll_axis = Axis{rc[0], rc[0] - rc[1]};
  const SweepResult fixed = run_sweep(m, spec, {});
  EXPECT_TRUE(fixed.complete()) << fixed.failures[0].message();
  EXPECT_EQ(fixed.rows, 9u);
}

// Turning about the kinematic roll centre leaves each contact patch, to first order, without
// lateral velocity (the roll centre is, by Kennedy's theorem, the body's instant centre
// relative to the ground when the patches do not slide). So over +-3 deg in 0.5 deg steps the
// patches' y may drift only by second-order terms, while about the fixed ground axis, about
// 35 mm (front) and 55 mm (rear) below the roll centres, they slide some 35 mm * 3 deg *
// pi/180 = 1.8 mm and 2.9 mm.
TEST(InstantRollAxis, ContactPatchesDoNotSlideSideways) {
  const Model m = test::gt3();
  const SweepResult instant = sweep(m, Motion::Roll, -3, 3, 0.5, true);
  const SweepResult fixed = sweep(m, Motion::Roll, -3, 3, 0.5, false);
  ASSERT_TRUE(instant.complete() && fixed.complete());
  const std::size_t s = instant.rows / 2;
  for (const char* c : {"fl", "fr", "rl", "rr"}) {
    const std::string y = std::string("contact_patch_y_") + c;
    double drift = 0, slide = 0;
    for (std::size_t k = 0; k < instant.rows; ++k) {
      drift = std::max(drift, std::abs(value(instant, k, y) - value(instant, s, y)));
      slide = std::max(slide, std::abs(value(fixed, k, y) - value(fixed, s, y)));
    }
    EXPECT_LT(drift, 0.3) << c;
    EXPECT_GT(slide, 1.0) << c;
  }
}

TEST(InstantRollAxis, RollIsMirrorSymmetric) {
  const SweepResult r = sweep(test::gt3(), Motion::Roll, -2, 2, 0.5, true);
  ASSERT_TRUE(r.complete());
  for (std::size_t i = 0, j = r.rows - 1; i < r.rows; ++i, --j) {
    for (std::string ch : {"camber", "toe", "wheel_centre_z"})
      for (auto [l, rr] : {std::pair{"fl", "fr"}, std::pair{"rl", "rr"}})
        EXPECT_NEAR(value(r, i, ch + "_" + l), value(r, j, ch + "_" + rr), 1e-7) << ch << " row " << i;
    for (std::string axle : {"front", "rear"}) {
      EXPECT_NEAR(value(r, i, "roll_centre_y_" + axle), -value(r, j, "roll_centre_y_" + axle), 1e-6);
      EXPECT_NEAR(value(r, i, "roll_centre_z_" + axle), value(r, j, "roll_centre_z_" + axle), 1e-6);
    }
  }
}

// In 0.25 deg steps the FSAE car's instantaneous roll axis settles at 0.5 deg but not on the
// whole step to 0.75 deg (its rear roll centre runs off sideways, docs/conventions.md): the
// step is made in halves, 0.625 then 0.75 deg, each about the axis through its own end's
// centres. Together they turn the body by 0.25 deg (two turns of 0.125 deg about axes only
// slightly apart). Towards 1 deg no halving settles: that step is reported.
TEST(InstantRollAxis, AStepWhoseAxisDoesNotSettleIsMadeInHalves) {
  const SweepResult r = sweep(test::fsae(), Motion::Roll, 0, 2, 0.25, true);
  ASSERT_EQ(r.rows, 4u);  // 0 to 0.75 deg
  EXPECT_NEAR(angle_deg(increment(r, 2, 3)), 0.25, 1e-3);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.failures[0].axis, Motion::Roll);
  EXPECT_NE(r.failures[0].message().find("roll +1 deg: the instantaneous roll axis did not settle"), std::string::npos)
      << r.failures[0].message();
}

TEST(InstantRollAxis, AnAxisThatDoesNotSettleIsReportedWithTheMotionAndTheStep) {
  SweepSpec spec{Motion::Roll, 0, 2, 1, {}, {}, {}};
  spec.instant_roll = true;
  SweepOptions opt;
  opt.instant_axis_iterations = 1;  // the previous step's axis is never the new one's
  const SweepResult r = run_sweep(test::gt3(), spec, opt);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_EQ(r.rows, 1u);  // the static step
  EXPECT_EQ(r.failures[0].axis, Motion::Roll);
  EXPECT_NE(r.failures[0].message().find("roll +1 deg: the instantaneous roll axis did not settle"), std::string::npos)
      << r.failures[0].message();
}

TEST(InstantRollAxis, NeedsBothAxlesAndExcludesAFixedAxis) {
  ModelSpec front_only = test::Planar{}.spec();
  front_only.present[int(Axle::Rear)] = false;
  front_only.vehicle.wheelbase = 2500;
  SweepSpec spec{Motion::Roll, -1, 1, 1, {}, {}, {}};
  spec.instant_roll = true;
  EXPECT_THROW(run_sweep(build_model(front_only), spec), std::invalid_argument);
  spec.roll_axis = Axis{Vec3::Zero(), Vec3::UnitX()};
  EXPECT_THROW(spec.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hardpoint
