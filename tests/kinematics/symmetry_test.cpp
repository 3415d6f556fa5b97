// The left/right mirror shortcut of sweeps (SweepOptions::mirror, kinematics/symmetry.hpp):
// taken exactly when the right corners mirror the left ones and the motion is symmetric, and
// then every channel equal to the one solved without it.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

// Two solves of the same corner agree to about the residual tolerance times the conditioning
// of the linkage (the pose error is J^-1 times the residuals, J^-1 of the GT3 and MacPherson
// corners well below 100 in mm per mm), and the channels read off the pose and the Jacobian
// add at most another factor of 100: lever arms of 100 mm and more turn mm into 0.01 rad,
// and the roll-centre lines project about the track over the contact-patch rate.
constexpr double kChannelTolerance = 1e4 * SolverOptions{}.tolerance;

SweepResult solved(const Model& m, const SweepSpec& spec, bool mirror) {
  SweepOptions opt;
  opt.positions = true;
  opt.mirror = mirror;
  return run_sweep(m, spec, opt);
}

void expect_same_channels(const SweepResult& with, const SweepResult& without, const std::string& what) {
  ASSERT_EQ(with.layout.columns, without.layout.columns) << what;
  ASSERT_EQ(with.rows, without.rows) << what;
  for (std::size_t i = 0; i < with.rows; ++i)
    for (std::size_t c = 0; c < with.layout.columns.size(); ++c) {
      const double a = with.at(i, c), b = without.at(i, c);
      EXPECT_NEAR(a, b, kChannelTolerance * (1 + std::abs(b))) << what << " row " << i << " " << with.layout.columns[c];
    }
}

const SweepSpec kMotionCases[] = {
    {Motion::Heave, -50, 50, 5, {}, {}, {}},    {Motion::Roll, -1.5, 1.5, 0.25, {}, {}, {}},
    {Motion::Pitch, -1, 1, 0.25, {}, {}, {}},   {Motion::Steer, -270, 270, 10, {}, {}, {}},
    {Motion::Steer, -180, 180, 30, MotionState{{-20, 0, 0, 0}}, {}, {}},
};

TEST(MirrorShortcut, EveryChannelEqualsTheSolvedOneOnSymmetricCars) {
  for (const auto& [name, model] :
       {std::pair{"gt3", test::gt3()},
        {"macpherson", io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/macpherson/model.yaml")},
        {"five-link", io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/five-link/model.yaml")}})
    for (const SweepSpec& spec : kMotionCases) {
      const std::string what = fmt::format("{} {}", name, motion_name(spec.swept));
      const SweepResult with = solved(model, spec, true), without = solved(model, spec, false);
      ASSERT_TRUE(with.complete()) << what << ": " << with.failures[0].message();
      EXPECT_EQ(with.mirrored, (std::array<bool, 2>{true, true})) << what;
      EXPECT_EQ(without.mirrored, (std::array<bool, 2>{})) << what;
      expect_same_channels(with, without, what);
    }
}

TEST(MirrorShortcut, RockersAndBarArmsOfTheFsaeCarEqualTheSolvedOnes) {
  // The rocker turns the other way on the mirrored side; the U-bar's arms about the one bar
  // axis; a T-bar is solved on both final corners, mirrored or solved.
  for (const auto& [name, model] : {std::pair{"fsae", test::fsae()}, {"fsae t-bar", test::fsae_tbar()}})
    for (const SweepSpec& spec : {SweepSpec{Motion::Heave, -30, 30, 5, {}, {}, {}}, {Motion::Roll, -1.5, 1.5, 0.25, {}, {}, {}},
                                  {Motion::Pitch, -1, 1, 0.25, {}, {}, {}},
                                  {Motion::Steer, -135, 135, 15, MotionState{{-10, 0, 0, 0}}, {}, {}}}) {
      const std::string what = fmt::format("{} {}", name, motion_name(spec.swept));
      const SweepResult with = solved(model, spec, true), without = solved(model, spec, false);
      ASSERT_TRUE(with.complete()) << what << ": " << with.failures[0].message();
      EXPECT_EQ(with.mirrored, (std::array<bool, 2>{true, true})) << what;
      expect_same_channels(with, without, what);
    }
}

TEST(MirrorShortcut, SolvesEveryCornerOfAnAsymmetricCarOrAnAsymmetricMotion) {
  ModelSpec spec = io::read_model_spec(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml");
  spec.axle(Axle::Front).right = mirror(spec.axle(Axle::Front).left);
  at(*spec.axle(Axle::Front).right, "UPRI_TiePnt").z() += 1e-6;  // far below any tolerance
  const Model lopsided = build_model(spec);
  for (const SweepSpec& motion : kMotionCases) {
    // Roll and steer mirror into the opposite step, so every axle must mirror, or none does.
    const bool opposite = motion.swept == Motion::Roll || motion.swept == Motion::Steer;
    const SweepResult r = solved(lopsided, motion, true);
    EXPECT_EQ(r.mirrored, (std::array<bool, 2>{false, !opposite})) << motion_name(motion.swept);
    expect_same_channels(r, solved(lopsided, motion, false), "lopsided");
  }
  const Model gt3 = test::gt3();
  MotionState steered;
  steered[Motion::Steer] = 90;
  for (const SweepSpec& motion : {SweepSpec{Motion::Roll, -1.5, 1.5, 0.5, steered, {}, {}},  // held steering
                                  SweepSpec{Motion::Heave, -10, 10, 5, steered, {}, {}},
                                  SweepSpec{Motion::Roll, -1, 1.5, 0.5, {}, {}, {}},     // range not symmetric
                                  SweepSpec{Motion::Steer, -90, 90, 20, {}, {}, {}},    // no step at 0
                                  SweepSpec{Motion::Roll, -1, 1, 0.5, {}, Axis{{0, 10, 0}, Vec3::UnitX()}, {}}})
    EXPECT_EQ(solved(gt3, motion, true).mirrored, (std::array<bool, 2>{})) << motion_name(motion.swept);
  SweepSpec instant{Motion::Roll, -1, 1, 0.5, {}, {}, {}};
  instant.instant_roll = true;
  EXPECT_EQ(solved(gt3, instant, true).mirrored, (std::array<bool, 2>{}));
}

TEST(MirrorShortcut, AFailingStepIsReportedAtTheSameStepAndCornerAsWithoutIt) {
  // Far beyond the GT3 steering lock: the sweep stops both ways at the same step, the left
  // wheel failing one way and the right one the other.
  const Model m = test::gt3();
  const SweepSpec lock{Motion::Steer, -900, 900, 30, {}, {}, {}};
  SweepOptions opt;
  opt.columns = {"toe_fl", "toe_fr", "steering_ratio_front"};
  const SweepResult with = run_sweep(m, lock, opt);
  opt.mirror = false;
  const SweepResult without = run_sweep(m, lock, opt);
  ASSERT_EQ(with.failures.size(), 2u);
  ASSERT_EQ(without.failures.size(), 2u);
  EXPECT_EQ(with.mirrored[int(Axle::Front)], true);
  EXPECT_EQ(with.rows, without.rows);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(with.failures[k].value, without.failures[k].value);
    EXPECT_EQ(with.failures[k].corner, without.failures[k].corner);
    EXPECT_EQ(with.failures[k].status, without.failures[k].status);
  }
  EXPECT_NE(with.failures[0].corner, with.failures[1].corner);
  expect_same_channels(with, without, "steering to the lock");
}

}  // namespace
}  // namespace hardpoint
