// Properties that hold at every step of every motion of the GT3 car, and the analytic
// Jacobian against central finite differences.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <span>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

struct MotionCase {
  Motion motion;
  double from, to, step;
  MotionState held;
};

// `lock`: the steering-wheel angle at full lock (deg), `travel`: the heave range (mm).
std::vector<MotionCase> cases(double lock = 270, double travel = 50) {
  MotionState steer90;
  steer90[Motion::Steer] = lock / 3;
  MotionState bump;
  bump[Motion::Heave] = -0.4 * travel;
  return {{Motion::Heave, -travel, travel, travel / 10, {}}, {Motion::Roll, -1.5, 1.5, 0.25, {}},
          {Motion::Pitch, -1, 1, 0.25, {}},  {Motion::Steer, -lock, lock, lock / 27, {}},
          {Motion::Roll, -1.5, 1.5, 0.5, steer90}, {Motion::Steer, -2 * lock / 3, 2 * lock / 3, lock / 9, bump}};
}

using test::position;
Vec3 contact(const SweepResult& r, std::size_t row, Corner c) {
  const std::string base = fmt::format("TIRE_ContactPatch_{}_", corner_name(c));
  return {r.at(row, *r.layout.find(base + "x")), r.at(row, *r.layout.find(base + "y")),
          r.at(row, *r.layout.find(base + "z"))};
}

SweepOptions with_positions() {
  SweepOptions o;
  o.positions = true;
  return o;
}

// At row i of r, each pair of corner c's points is as far apart as at the static position.
void expect_distances_kept(const SweepResult& r, std::size_t i, const SweepResult& statics, Corner c,
                           std::span<const std::pair<Point, Point>> pairs, const std::string& what) {
  for (auto [a, b] : pairs) {
    const double now = (position(r, i, a, c) - position(r, i, b, c)).norm();
    const double then = (position(statics, 0, a, c) - position(statics, 0, b, c)).norm();
    ASSERT_NEAR(now, then, 1e-9) << what << " row " << i << " " << corner_name(c) << " " << test::name(r, a, c) << "-"
                                 << test::name(r, b, c);
  }
}

TEST(Gt3Invariants, LinkLengthsKeptAndTyresOnTheGroundAtEveryStep) {
  const Model model = test::gt3();
  const SweepResult statics = static_position(model, with_positions());
  using P = Point;
  const std::pair<P, P> links[] = {
      {P::CHAS_LowFor, P::UPRI_LowPnt}, {P::CHAS_LowAft, P::UPRI_LowPnt},
      {P::CHAS_UppFor, P::UPRI_UppPnt}, {P::CHAS_UppAft, P::UPRI_UppPnt},
      {P::CHAS_TiePnt, P::UPRI_TiePnt}, {P::UPRI_LowPnt, P::UPRI_UppPnt},
      {P::UPRI_LowPnt, P::UPRI_TiePnt}, {P::UPRI_UppPnt, P::UPRI_TiePnt},
      {P::UPRI_LowPnt, P::NSMA_AttPnt}, {P::CHAS_LowFor, P::CHAS_AttPnt}};
  for (const MotionCase& mc : cases()) {
    const SweepResult r = run_sweep(model, {mc.motion, mc.from, mc.to, mc.step, mc.held, {}, {}}, with_positions());
    ASSERT_TRUE(r.complete()) << r.failures[0].message();
    ASSERT_EQ(r.rows, std::size_t(std::lround((mc.to - mc.from) / mc.step)) + 1);
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Corner c : kCorners) {
        ASSERT_NO_FATAL_FAILURE(expect_distances_kept(r, i, statics, c, links, std::string(motion_name(mc.motion))));
        ASSERT_NEAR(contact(r, i, c).z(), 0.0, 1e-9);
      }
  }
}

// The corner's analytic Jacobian against central finite differences at random poses away
// from the solution, on a tilted ground and with some rack travel.
void expect_jacobian_matches_finite_differences(const CornerModel& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    VecN d(6);
    for (int k = 0; k < 6; ++k) d[k] = k < 3 ? 0.05 * u(rng) : 20 * u(rng);
    const Pose pose = perturbed(m, Pose{}, d);
    const Vec3 normal = Vec3(0.02 * u(rng), 0.03 * u(rng), 1).normalized();
    const double offset = 10 * u(rng);
    const CornerInput in = test::at_rack(m, normal, offset, 15 * u(rng));
    MatN J;
    residual(m, in, pose, &J);
    for (int k = 0; k < 6; ++k) {
      const double h = k < 3 ? 1e-6 : 1e-4;
      const VecN e = VecN::Unit(6, k) * h;
      const VecN fd = (residual(m, in, perturbed(m, pose, e)) - residual(m, in, perturbed(m, pose, -e))) / (2 * h);
      for (int row = 0; row < 6; ++row)
        EXPECT_NEAR(J(row, k), fd[row], 1e-6 * (1 + std::abs(fd[row])))
            << corner_name(m.corner) << " row " << row << " column " << k;
    }
  }
}

TEST(Gt3Invariants, AnalyticJacobianEqualsFiniteDifferences) {
  const Model model = test::gt3();
  for (Corner c : kCorners) expect_jacobian_matches_finite_differences(model.corner(c), 7 + unsigned(c));
}

TEST(Gt3Invariants, SolverConvergesBelowTheRequiredResidual) {
  const Model model = test::gt3();
  const CornerModel& m = model.corner(Corner::FL);
  Pose pose;
  const SolveReport rep = solve_corner(m, test::at_rack(m, Vec3::UnitZ(), 30, 10), pose);
  ASSERT_TRUE(rep.ok());
  EXPECT_LT(residual(m, test::at_rack(m, Vec3::UnitZ(), 30, 10), pose).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint {
namespace {

// The solver's own tests, on the GT3 front-left corner.
class Solver : public ::testing::Test {
 protected:
  const Model model = test::gt3();
  const CornerModel& m = model.corner(Corner::FL);
};

TEST_F(Solver, ReportsAJumpToAnotherAssemblyInsteadOfReturningIt) {
  // Asked to reach 60 mm of bump in one solve with a tiny branch allowance, the solver must
  // say so rather than hand back a pose far from where it started.
  SolverOptions opt;
  opt.max_branch_rotation = 1e-4;
  Pose pose;
  EXPECT_EQ(solve_corner(m, CornerInput{Vec3::UnitZ(), 60, 0}, pose, opt).status, SolveStatus::BranchJump);
  pose = Pose{};
  EXPECT_EQ(solve_corner(m, CornerInput{Vec3::UnitZ(), 60, 0}, pose).status, SolveStatus::Converged);
}

TEST_F(Solver, TangentPredictorLeavesASecondOrderResidual) {
  // From a converged pose the first step is the tangent, J^-1 times the residual the new input
  // opens (for a ground height change alone: the report's bump rate times it). Exact to first
  // order, it leaves a residual of order h^2: halving the input's step quarters it.
  Pose start;
  const SolveReport at_rest = solve_corner(m, CornerInput{Vec3::UnitZ(), 0, 0}, start);
  ASSERT_TRUE(at_rest.ok());
  SolverOptions predictor_only;
  predictor_only.max_iterations = 1;
  auto left_by_predictor = [&](double offset, double rack) {
    Pose p = start;
    const SolveReport rep = solve_corner(m, test::at_rack(m, Vec3::UnitZ(), offset, rack), p, predictor_only, &at_rest);
    EXPECT_EQ(rep.status, SolveStatus::NotConverged);
    return rep.residual;
  };
  for (const auto& [offset, rack] : {std::pair{2.0, 0.0}, std::pair{0.0, 2.0}}) {
    const double h = left_by_predictor(offset, rack), half = left_by_predictor(offset / 2, rack / 2);
    EXPECT_LT(h, 0.05 * (offset + rack));
    EXPECT_NEAR(h / half, 4, 0.5) << "ground offset " << offset << ", rack " << rack;
  }
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint {
namespace {

TEST(ChannelSelection, SelectedColumnsEqualTheFullSweepsAndUnknownNamesAreRejected) {
  const Model model = test::gt3();
  const SweepSpec steer{Motion::Steer, -90, 90, 30, {}, {}, {}};
  const SweepResult full = run_sweep(model, steer);
  SweepOptions opt;
  // Front only: the rear corners are not solved.
  opt.columns = {"toe_fl", "steering_ratio_front", "roll_centre_z_front", "camber_fr"};
  const SweepResult some = run_sweep(model, steer, opt);
  ASSERT_TRUE(some.complete());
  ASSERT_EQ(some.layout.columns.size(), 5u);
  EXPECT_FALSE(some.layout.corner_needed[int(Corner::RL)]);
  for (std::size_t i = 0; i < full.rows; ++i)
    for (const std::string& c : opt.columns)
      EXPECT_EQ(some.at(i, *some.layout.find(c)), full.at(i, *full.layout.find(c))) << c;
  opt.columns = {"toe_fl", "camber_front"};
  EXPECT_THROW(run_sweep(model, steer, opt), std::invalid_argument);
}

// A column computes only what it reads (ChannelLayout's flags), and must still read all of it:
// a wheel's rate in roll has the anti-roll bar's share from both wheels of its axle, the roll
// stiffness both wheels' rates, the geometric roll centre its instant centres, a pitch centre
// its side's two wheels, a motion ratio its elements' rates, a roll centre its carriers' bump
// velocities. Every column alone equals the full sweep's column.
TEST(ChannelSelection, EachColumnAloneEqualsTheFullSweep) {
  for (const Model& model : {test::fsae(), test::fsae_tbar()}) {  // U-bars, T-bars
    const SweepSpec roll{Motion::Roll, -2, 2, 1, {}, {}, {}};
    SweepOptions every;
    every.positions = true;
    every.mirror = false;  // every corner solved the same way in both
    const SweepResult full = run_sweep(model, roll, every);
    ASSERT_TRUE(full.complete());
    ASSERT_GT(full.layout.columns.size(), 200u);
    for (std::size_t k = 1; k < full.layout.columns.size(); ++k) {
      const std::string& c = full.layout.columns[k];
      SweepOptions opt = every;
      opt.columns = {c};
      const SweepResult one = run_sweep(model, roll, opt);
      ASSERT_TRUE(one.complete()) << c;
      ASSERT_EQ(one.layout.columns.size(), 2u);
      for (std::size_t i = 0; i < full.rows; ++i) EXPECT_EQ(one.at(i, 1), full.at(i, k)) << c << " row " << i;
    }
  }
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint {
namespace {

Model macpherson_car() {
  return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/macpherson/model.yaml");
}

TEST(MacPhersonInvariants, LinksKeptTopMountOnTheStrutAndLeftRightMirroredAtEveryStep) {
  const Model model = macpherson_car();
  SweepOptions options = with_positions();
  options.mirror = false;  // the right corners solved, so that their mirror check means something
  const SweepResult statics = static_position(model, options);
  using P = Point;
  // The lower arm's links, the tie rod, and the upright's rigid shape.
  const std::pair<P, P> links[] = {{P::CHAS_LowFor, P::UPRI_LowPnt}, {P::CHAS_LowAft, P::UPRI_LowPnt},
                                   {P::CHAS_TiePnt, P::UPRI_TiePnt}, {P::UPRI_LowPnt, P::UPRI_StrPnt},
                                   {P::UPRI_LowPnt, P::UPRI_TiePnt}, {P::UPRI_StrPnt, P::UPRI_TiePnt}};
  // The strut axis as a fixed combination of the upright's three points (S, B, tie-rod end T):
  // u = alpha (B - S) + beta (T - S) + gamma (B - S) x (T - S), solved at static.
  auto frame = [&](const SweepResult& r, std::size_t row, Corner c) {
    const Vec3 s = position(r, row, P::UPRI_StrPnt, c);
    const Vec3 e1 = position(r, row, P::UPRI_LowPnt, c) - s, e2 = position(r, row, P::UPRI_TiePnt, c) - s;
    Eigen::Matrix3d m;
    m << e1, e2, e1.cross(e2);
    return m;
  };
  for (const MotionCase& mc : cases()) {
    const SweepResult r = run_sweep(model, {mc.motion, mc.from, mc.to, mc.step, mc.held, {}, {}}, options);
    ASSERT_TRUE(r.complete()) << r.failures[0].message();
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Corner c : kCorners) {
        if (axle_of(c) == Axle::Rear) continue;
        ASSERT_NO_FATAL_FAILURE(expect_distances_kept(r, i, statics, c, links, std::string(motion_name(mc.motion))));
        const Vec3 coeff = frame(statics, 0, c).lu().solve(
            position(statics, 0, P::CHAS_StrPnt, c) - position(statics, 0, P::UPRI_StrPnt, c));
        const Vec3 u = (frame(r, i, c) * coeff).normalized();
        const Vec3 top = position(r, i, P::CHAS_StrPnt, c) - position(r, i, P::UPRI_StrPnt, c);
        ASSERT_LT(top.cross(u).norm(), 1e-9) << motion_name(mc.motion) << " row " << i << " " << corner_name(c);
        ASSERT_NEAR(contact(r, i, c).z(), 0.0, 1e-9);
      }
    // Heave and pitch keep the car symmetric: the right corner is the left one mirrored.
    if (mc.motion != Motion::Heave && mc.motion != Motion::Pitch) continue;
    if (mc.held[Motion::Steer] != 0) continue;
    for (std::size_t i = 0; i < r.rows; ++i)
      for (P p : {P::UPRI_LowPnt, P::UPRI_StrPnt, P::UPRI_TiePnt})
        ASSERT_LT((mirror(position(r, i, p, Corner::FL)) - position(r, i, p, Corner::FR)).norm(), 1e-9);
  }
}

TEST(MacPhersonInvariants, AnalyticJacobianEqualsFiniteDifferences) {
  const Model model = macpherson_car();
  for (Corner c : kCorners) expect_jacobian_matches_finite_differences(model.corner(c), 11 + unsigned(c));
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint {
namespace {

// The FSAE example (push rods and a U-bar on the rockers at the front, pull rods, a separate
// damper and a U-bar on the lower arms at the rear): every rigid distance of every body kept
// at every step of every motion, the bar untwisted in heave, left and right mirrored.
TEST(RockerInvariants, RodsRockersArmsAndBarArmsKeepTheirShapeAtEveryStep) {
  const Model model = test::fsae();
  const SweepResult statics = static_position(model, with_positions());
  using P = Point;
  // Per axle, pairs of points whose distance is fixed: links, the rod, each rocker point to
  // both rocker-axis points (its radius and axial position), each arm point to its arm's
  // pivots and ball joint, the bar arm to its bearing, the drop link.
  const std::vector<std::pair<P, P>> front = {
      {P::CHAS_LowFor, P::UPRI_LowPnt}, {P::CHAS_UppAft, P::UPRI_UppPnt}, {P::CHAS_TiePnt, P::UPRI_TiePnt},
      {P::LOWA_RodPnt, P::ROCK_RodPnt}, {P::LOWA_RodPnt, P::CHAS_LowFor}, {P::LOWA_RodPnt, P::CHAS_LowAft},
      {P::LOWA_RodPnt, P::UPRI_LowPnt}, {P::ROCK_RodPnt, P::CHAS_RocAx1}, {P::ROCK_RodPnt, P::CHAS_RocAx2},
      {P::ROCK_SprPnt, P::CHAS_RocAx1}, {P::ROCK_SprPnt, P::CHAS_RocAx2}, {P::ROCK_BarPnt, P::CHAS_RocAx1},
      {P::ROCK_BarPnt, P::CHAS_RocAx2}, {P::ROCK_RodPnt, P::ROCK_SprPnt}, {P::ROCK_RodPnt, P::ROCK_BarPnt},
      {P::BARA_LnkPnt, P::CHAS_BarPnt}, {P::BARA_LnkPnt, P::ROCK_BarPnt}};
  const std::vector<std::pair<P, P>> rear = {
      {P::CHAS_LowFor, P::UPRI_LowPnt}, {P::CHAS_UppAft, P::UPRI_UppPnt}, {P::CHAS_TiePnt, P::UPRI_TiePnt},
      {P::UPPA_RodPnt, P::ROCK_RodPnt}, {P::UPPA_RodPnt, P::CHAS_UppFor}, {P::UPPA_RodPnt, P::CHAS_UppAft},
      {P::UPPA_RodPnt, P::UPRI_UppPnt}, {P::ROCK_RodPnt, P::CHAS_RocAx1}, {P::ROCK_RodPnt, P::CHAS_RocAx2},
      {P::ROCK_SprPnt, P::CHAS_RocAx1}, {P::ROCK_SprPnt, P::CHAS_RocAx2}, {P::ROCK_DmpPnt, P::CHAS_RocAx1},
      {P::ROCK_DmpPnt, P::CHAS_RocAx2}, {P::ROCK_DmpPnt, P::ROCK_RodPnt}, {P::LOWA_BarPnt, P::CHAS_LowFor},
      {P::LOWA_BarPnt, P::CHAS_LowAft}, {P::LOWA_BarPnt, P::UPRI_LowPnt}, {P::BARA_LnkPnt, P::CHAS_BarPnt},
      {P::BARA_LnkPnt, P::LOWA_BarPnt}};
  const std::string rod[] = {"rod_length_fl", "rod_length_fr", "rod_length_rl", "rod_length_rr"};
  for (const MotionCase& mc : cases(135, 30)) {  // an FSAE car's lock and wheel travel
    const SweepResult r = run_sweep(model, {mc.motion, mc.from, mc.to, mc.step, mc.held, {}, {}}, with_positions());
    ASSERT_TRUE(r.complete()) << r.failures[0].message();
    const std::string what = fmt::format("{} from {}", motion_name(mc.motion), mc.from);
    for (std::size_t i = 0; i < r.rows; ++i) {
      for (Corner c : kCorners) {
        const Corner mate = corner_of(axle_of(c), side_of(c) == Side::Left ? Side::Right : Side::Left);
        ASSERT_NO_FATAL_FAILURE(expect_distances_kept(r, i, statics, c, axle_of(c) == Axle::Front ? front : rear, what));
        // The bar arm turns about the axis through both bearings: its distance to the other
        // side's bearing is kept too.
        const auto to_mate = [&](const SweepResult& s, std::size_t row) {
          return (position(s, row, P::BARA_LnkPnt, c) - position(s, row, P::CHAS_BarPnt, mate)).norm();
        };
        ASSERT_NEAR(to_mate(r, i), to_mate(statics, 0), 1e-9) << what << " row " << i << " " << corner_name(c);
        ASSERT_NEAR(test::value(r, i, rod[int(c)]), test::value(statics, 0, rod[int(c)]), 1e-9);
        ASSERT_NEAR(contact(r, i, c).z(), 0.0, 1e-9);
      }
      if (mc.motion == Motion::Heave) {
        for (const char* bar : {"bar_twist_front", "bar_twist_rear"})
          ASSERT_NEAR(test::value(r, i, bar), 0.0, 1e-9) << what << " row " << i;
      }
    }
    // Heave and pitch keep the car symmetric: the right corner is the left one mirrored.
    if ((mc.motion != Motion::Heave && mc.motion != Motion::Pitch) || mc.held[Motion::Steer] != 0) continue;
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Axle a : kAxles) {
        const Corner left = corner_of(a, Side::Left), right = corner_of(a, Side::Right);
        for (const TypePoint& t : model.corner(left).layout.points)
          ASSERT_LT((position(r, i, t.point, right) - mirror(position(r, i, t.point, left))).norm(), 1e-9)
              << what << " row " << i << " " << t.name;
        for (const char* ch : {"rocker_angle", "rocker_angle_rate", "rod_length", "coilover_length", "motion_ratio",
                               "damper_length", "damper_motion_ratio", "bar_arm_angle"})
          ASSERT_NEAR(test::value(r, i, fmt::format("{}_{}", ch, corner_name(left))),
                      test::value(r, i, fmt::format("{}_{}", ch, corner_name(right))), 1e-9)
              << what << " row " << i << " " << ch;
      }
  }
}

TEST_F(Solver, PredictorAfterAGroundStepIsSecondOrder) {
  // After a ground step h (0 -> h) the next one (h -> 2h) adds t^2 / 2 times the bump rate's
  // change along the first: its error is of order h^3, so halving h divides it by 8.
  SolverOptions predictor_only;
  predictor_only.max_iterations = 1;
  auto left_by_predictor = [&](double h) {
    Pose p;
    const SolveReport at_rest = solve_corner(m, CornerInput{Vec3::UnitZ(), 0, 0}, p);
    const SolveReport first = solve_corner(m, CornerInput{Vec3::UnitZ(), h, 0}, p, {}, &at_rest);
    EXPECT_TRUE(first.ok() && first.bend.size() == 6);
    return solve_corner(m, CornerInput{Vec3::UnitZ(), 2 * h, 0}, p, predictor_only, &first).residual;
  };
  const double h = left_by_predictor(4), half = left_by_predictor(2);
  EXPECT_LT(h, 1e-3);
  EXPECT_NEAR(h / half, 8, 1);
}

// A ground that is not a number (a body pose from an undefined axis) is reported as not
// converged, from rest and from a previous solve; never as converged (a NaN row is passed over
// by a maximum of |residual|).
TEST_F(Solver, ANonFiniteGroundIsNotConverged) {
  Pose pose;
  const SolveReport at_rest = solve_corner(m, CornerInput{Vec3::UnitZ(), 0, 0}, pose);
  ASSERT_TRUE(at_rest.ok());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const CornerInput& in : {CornerInput{Vec3::UnitZ(), nan, 0}, CornerInput{Vec3(0, 0, nan), 0, 0}})
    for (const SolveReport* previous : {static_cast<const SolveReport*>(nullptr), &at_rest}) {
      Pose p = pose;
      const SolveReport rep = solve_corner(m, in, p, {}, previous);
      EXPECT_EQ(rep.status, SolveStatus::NotConverged) << (previous ? "from the previous solve" : "from rest");
    }
}

// No turn is the identity about any axis, even an undefined one (an instantaneous axis before
// the static position is solved); a quarter turn about z takes x to y about the axis's point.
TEST(Motion, RotationAboutAnAxis) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Axis& axis : {Axis{Vec3(1, 2, 3), Vec3::Zero()}, Axis{Vec3::Constant(nan), Vec3::Constant(nan)}}) {
    const BodyPose p = rotation_about(axis, 0);
    EXPECT_EQ(p.rotation, Eigen::Matrix3d::Identity());
    EXPECT_EQ(p.translation, Vec3::Zero());
  }
  const BodyPose q = rotation_about({Vec3(100, 0, 0), Vec3(0, 0, 2)}, 90);
  EXPECT_LT((q.to_ground(Vec3(101, 0, 5)) - Vec3(100, 1, 5)).norm(), 1e-12);
}

// A converged report's solve() and bump rate are J^-1 at the returned pose, to rounding, though
// its LU is of the last Newton iterate's Jacobian: checked by the linear residual J x - b with J
// evaluated afresh there. Along steps of every kind, from rest and from a previous solve.
TEST(SolveReport, SolvesWithTheJacobianAtTheReturnedPose) {
  const Model gt3 = test::gt3(), fsae = test::fsae();
  const Model macpherson = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/macpherson/model.yaml");
  const Vec3 tilted = Vec3(0.01, 0.03, 1).normalized();
  for (const Model* model : {&gt3, &fsae, &macpherson}) {
    const CornerModel& m = model->corner(Corner::FL);
    Pose pose;
    SolveReport previous;
    int step = 0;
    for (const CornerInput& in : {CornerInput{Vec3::UnitZ(), 0, 0}, CornerInput{Vec3::UnitZ(), 5, 0},
                                  CornerInput{Vec3::UnitZ(), 10, 0}, CornerInput{Vec3::UnitZ(), 30, 0},
                                  test::at_rack(m, Vec3::UnitZ(), 30, 8), test::at_rack(m, tilted, 25, 8),
                                  test::at_rack(m, tilted, -20, -5)}) {
      SCOPED_TRACE(fmt::format("{}, step {}", model->spec.name, step));
      const SolveReport rep = solve_corner(m, in, pose, {}, step++ == 0 ? nullptr : &previous);
      ASSERT_TRUE(rep.ok());
      MatN J;
      residual(m, in, pose, &J);
      const int n = int(J.rows());
      VecN rhs(n);
      for (int i = 0; i < n; ++i) rhs[i] = std::cos(1.0 + i);  // any right-hand side
      for (const auto& [x, b] : {std::pair{rep.bump_rate(), VecN(VecN::Unit(n, m.linkage.ground_row))},
                                 std::pair{rep.solve(rhs), rhs}})
        EXPECT_LT((J * x - b).norm(), 1e-13 * J.norm() * x.norm());
      previous = rep;
    }
  }
}

}  // namespace
}  // namespace hardpoint
