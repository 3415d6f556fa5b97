// Sign conventions (ISO 8855, docs/channels.md), mirror symmetry, and the thesis's own
// statements about the GT3 baseline (chapter 5).
#include <gtest/gtest.h>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using test::value;

SweepResult sweep(const Model& m, Motion mo, double from, double to, double step,
                  bool positions = false, bool mirror = true) {
  SweepOptions opt;
  opt.positions = positions;
  opt.mirror = mirror;
  SweepResult r = run_sweep(m, SweepSpec{mo, from, to, step, {}, {}, {}}, opt);
  EXPECT_TRUE(r.complete());
  return r;
}

TEST(Conventions, MotionsMoveTheBodyTheDocumentedWay) {
  const Model m = test::gt3();
  // Rows: -s, 0, +s.
  const SweepResult heave = sweep(m, Motion::Heave, -10, 10, 10, true);
  EXPECT_NEAR(value(heave, 2, "CHAS_LowFor_fl_z") - value(heave, 1, "CHAS_LowFor_fl_z"), 10, 1e-9);
  const SweepResult roll = sweep(m, Motion::Roll, -1, 1, 1, true);  // positive: right side down
  EXPECT_LT(value(roll, 2, "CHAS_UppFor_fr_z"), value(roll, 1, "CHAS_UppFor_fr_z"));
  EXPECT_GT(value(roll, 2, "CHAS_UppFor_fl_z"), value(roll, 1, "CHAS_UppFor_fl_z"));
  const SweepResult pitch = sweep(m, Motion::Pitch, -1, 1, 1, true);  // positive: front down
  EXPECT_LT(value(pitch, 2, "CHAS_UppFor_fl_z"), value(pitch, 1, "CHAS_UppFor_fl_z"));
  EXPECT_GT(value(pitch, 2, "CHAS_UppFor_rl_z"), value(pitch, 1, "CHAS_UppFor_rl_z"));
  const SweepResult steer = sweep(m, Motion::Steer, -90, 90, 90);  // positive: turns left
  EXPECT_GT(value(steer, 2, "steer_angle_front"), 0);
  EXPECT_LT(value(steer, 2, "toe_fl"), 0);  // the left wheel toes out in a left turn
  EXPECT_GT(value(steer, 2, "toe_fr"), 0);
  EXPECT_NEAR(value(steer, 2, "rack_travel_front"), 60.4 * 90 / 360, 1e-12);
}

TEST(Conventions, BumpGainsNegativeCamberAndRollMakesTheOuterWheelLean) {
  const Model m = test::gt3();
  const SweepResult heave = sweep(m, Motion::Heave, -30, 0, 30);  // row 0: bump
  EXPECT_LT(value(heave, 0, "camber_fl"), 0);
  EXPECT_LT(value(heave, 0, "camber_fr"), 0);
  // Rolled right-side-down by 1 deg with no camber gain the ground-relative camber of every
  // wheel would change by the roll angle; the body-relative one stays the suspension's own.
  const SweepResult roll = sweep(m, Motion::Roll, 0, 1, 1);
  const double body_fl = value(roll, 1, "camber_body_fl"), ground_fl = value(roll, 1, "camber_fl");
  // The body leans right, so the left wheel's top tilts inward by the roll angle.
  EXPECT_NEAR(ground_fl - body_fl, -1.0, 0.05);
}

TEST(Symmetry, MirroredCornersAgreeInHeaveAndOppositeRollAndSteer) {
  const Model m = test::gt3();
  // Every corner solved: the mirror shortcut would make the right corners agree by construction.
  const bool solve_right = false;
  const SweepResult heave = sweep(m, Motion::Heave, -50, 50, 10, false, solve_right);
  for (std::size_t i = 0; i < heave.rows; ++i) {
    for (std::string ch : {"camber", "toe", "caster", "kpi", "scrub_radius", "mechanical_trail",
                           "motion_ratio", "anti_dive", "coilover_length"})
      EXPECT_NEAR(value(heave, i, ch + "_fl"), value(heave, i, ch + "_fr"), 1e-9) << ch;
    EXPECT_NEAR(value(heave, i, "wheel_centre_y_fl"), -value(heave, i, "wheel_centre_y_fr"), 1e-9);
    EXPECT_NEAR(value(heave, i, "roll_centre_y_front"), 0, 1e-7);
    EXPECT_NEAR(value(heave, i, "roll_centre_y_rear"), 0, 1e-7);
  }
  const SweepResult roll = sweep(m, Motion::Roll, -1.5, 1.5, 0.5, false, solve_right);
  const SweepResult steer = sweep(m, Motion::Steer, -270, 270, 30, false, solve_right);
  for (const SweepResult* r : {&roll, &steer})
    for (std::size_t i = 0, j = r->rows - 1; i < r->rows; ++i, --j) {
      EXPECT_NEAR(value(*r, i, "camber_fl"), value(*r, j, "camber_fr"), 1e-9);
      EXPECT_NEAR(value(*r, i, "toe_fl"), value(*r, j, "toe_fr"), 1e-9);
      EXPECT_NEAR(value(*r, i, "roll_centre_y_front"), -value(*r, j, "roll_centre_y_front"), 1e-6);
    }
  // Static toe zero on a symmetric car: no Ackerman at the centre, and the same either way.
  const std::size_t centre = steer.rows / 2;
  EXPECT_NEAR(value(steer, centre, "ackerman_front"), 0, 1e-12);
  EXPECT_NEAR(value(steer, 0, "ackerman_front"), value(steer, steer.rows - 1, "ackerman_front"), 1e-9);
}

TEST(Gt3Baseline, MatchesTheThesisStatementsOfChapterFive) {
  const Model m = test::gt3();
  const SweepResult heave = sweep(m, Motion::Heave, -50, 50, 5);
  const std::size_t s = heave.rows / 2;  // static
  EXPECT_NEAR(value(heave, s, "roll_centre_z_front"), 35, 2.5);  // "about 35 mm"
  EXPECT_NEAR(value(heave, s, "roll_centre_z_rear"), 55, 2.5);   // "about 55 mm"
  double lowest = 1e9;
  for (std::size_t i = 0; i < heave.rows; ++i) lowest = std::min(lowest, value(heave, i, "roll_centre_z_front"));
  EXPECT_LT(lowest, 0);  // the front roll centre goes below the ground in bump
  EXPECT_GT(value(heave, s, "scrub_radius_fl"), 15);
  // With the anti-feature inputs of examples/gt3/gt3.yaml (60 % front braking, rear drive).
  EXPECT_GT(value(heave, s, "anti_dive_fl"), 100);
  EXPECT_LT(value(heave, s, "anti_squat_rl"), 0);
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint {
namespace {

TEST(Asymmetry, AnExplicitMirroredRightSideChangesNothingAndAChangedOneOnlyItsCorner) {
  ModelSpec spec = io::read_model_spec(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml");
  const SweepSpec heave{Motion::Heave, -30, 30, 10, {}, {}, {}};
  const SweepResult mirrored = run_sweep(build_model(spec), heave);
  spec.axle(Axle::Front).right = mirror(spec.axle(Axle::Front).left);
  const SweepResult explicit_right = run_sweep(build_model(spec), heave);
  EXPECT_EQ(mirrored.values, explicit_right.values);

  at(*spec.axle(Axle::Front).right, "UPRI_TiePnt").z() += 10;  // raise the right tie-rod end
  const SweepResult changed = run_sweep(build_model(spec), heave);
  ASSERT_TRUE(changed.complete());
  for (std::size_t i = 0; i < changed.rows; ++i) {
    EXPECT_EQ(value(changed, i, "toe_fl"), value(mirrored, i, "toe_fl"));
    EXPECT_EQ(value(changed, i, "toe_rr"), value(mirrored, i, "toe_rr"));
  }
  EXPECT_GT(std::abs(value(changed, 0, "toe_fr") - value(mirrored, 0, "toe_fr")), 0.01);  // bump steer changes
}

TEST(RearRack, SteeringTurnsTheRearWheelsLeftToo) {
  ModelSpec spec = io::read_model_spec(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml");
  spec.axle(Axle::Rear).steering = {SteeringSpec::Type::Rack, 10.0};
  const SweepResult r = run_sweep(build_model(spec), SweepSpec{Motion::Steer, 0, 90, 90, {}, {}, {}});
  ASSERT_TRUE(r.complete());
  EXPECT_GT(value(r, 1, "steer_angle_rear"), 0);
  EXPECT_NEAR(value(r, 1, "rack_travel_rear"), 10.0 * 90 / 360, 1e-12);
  EXPECT_GT(value(r, 1, "steering_ratio_rear"), 0);
}

}  // namespace
}  // namespace hardpoint
