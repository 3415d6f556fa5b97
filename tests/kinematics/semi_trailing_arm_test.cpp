// The semi-trailing arm (kinematics/semi_trailing_arm.cpp): its wheel turns about the pivot axis
// only (camber, toe and the wheel centre by hand), the arm stays rigid on that axis through every
// motion, its front-view instant centre is where the axis meets the wheel's front-view plane, and
// it has no steering axis channels.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/forces.hpp"
#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using P = Point;

Model example() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/semi-trailing/model.yaml"); }

TEST(SemiTrailingArm, CamberAndToeFollowTheRotationAboutThePivotAxis) {
  // By hand, from the file's numbers: the rear-left wheel (centre 304 mm above the contact patch
  // at (-2565, 710, 0), spin axis +y at zero camber and toe) turned by theta about the line
  // through CHAS_ArmFor (-2250, 560, 310) and CHAS_ArmAft (-2370, 210, 290). In heave h (body
  // up) the ground lies at z = -h in the body frame; its lowest point there, centre.z -
  // r sqrt(1 - a.z^2), fixes theta (bisection). Camber -asin(a.z), toe atan2(a.x, a.y), the
  // wheel centre the turned one raised by h.
  const Vec3 pivot(-2250, 560, 310), aft(-2370, 210, 290);
  const Vec3 axis = (aft - pivot).normalized();
  const Vec3 centre0(-2565, 710, 304), spin0 = Vec3::UnitY();
  const double r = 304;
  auto turned = [&](double theta) {
    const Eigen::AngleAxisd R(theta, axis);
    return std::pair{Vec3(pivot + R * (centre0 - pivot)), Vec3(R * spin0)};
  };
  auto lowest = [&](double theta) {
    const auto [c, a] = turned(theta);
    return c.z() - r * std::sqrt(1 - a.z() * a.z());
  };
  const Model model = example();
  const SweepResult s = run_sweep(model, {Motion::Heave, -80, 80, 10, {}, {}, {}});
  ASSERT_TRUE(s.complete()) << s.failures[0].message();
  for (std::size_t i = 0; i < s.rows; ++i) {
    const double h = s.at(i, 0);
    // lowest() falls as theta grows (the wheel swings down about this axis): bisect on it.
    double lo = -0.5, hi = 0.5;
    ASSERT_GT(lowest(lo), -h);
    ASSERT_LT(lowest(hi), -h);
    for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) (lowest(0.5 * (lo + hi)) > -h ? lo : hi) = 0.5 * (lo + hi);
    const auto [c, a] = turned(0.5 * (lo + hi));
    const std::string what = fmt::format("heave {}", h);
    EXPECT_NEAR(test::value(s, i, "camber_rl"), -deg(std::asin(a.z())), 1e-9) << what;
    EXPECT_NEAR(test::value(s, i, "toe_rl"), deg(std::atan2(a.x(), a.y())), 1e-9) << what;
    EXPECT_NEAR(test::value(s, i, "wheel_centre_x_rl"), c.x(), 1e-9) << what;
    EXPECT_NEAR(test::value(s, i, "wheel_centre_y_rl"), c.y(), 1e-9) << what;
    EXPECT_NEAR(test::value(s, i, "wheel_centre_z_rl"), c.z() + h, 1e-9) << what;
  }
  // The camber changes (the arm is swept): the test is not of a wheel that stays upright.
  EXPECT_GT(std::abs(test::value(s, 0, "camber_rl")), 4);
}

TEST(SemiTrailingArm, ItsInstantCentreIsWhereThePivotAxisMeetsTheWheelsFrontViewPlane) {
  // By hand: the axis reaches the wheel centre's x = -2565 at t = (-2565 + 2250) / -120 = 2.625
  // along (-120, -350, -20) from CHAS_ArmFor: y = 560 - 918.75 = -358.75, z = 310 - 52.5 = 257.5.
  // The contact patch (710, 0) to it meets y = 0 at z = 257.5 * 710 / (710 + 358.75); both
  // sides alike, so that is the roll centre, the kinematic one too (the patch moves about the
  // axis, normal to the line to the centre).
  const SweepResult s = static_position(example());
  const double z = 257.5 * 710 / (710 + 358.75);
  EXPECT_NEAR(test::value(s, 0, "roll_centre_geometric_z_rear"), z, 1e-9);
  EXPECT_NEAR(test::value(s, 0, "roll_centre_geometric_y_rear"), 0, 1e-9);
  EXPECT_NEAR(test::value(s, 0, "roll_centre_z_rear"), z, 1e-9);
}

TEST(SemiTrailingArm, TheArmStaysRigidOnItsAxisThroughEveryMotion) {
  // The arm's points (the spring seat, the wheel centre) keep their distances to both pivots:
  // each turns about the axis. The tyre stays on the ground.
  const Model model = example();
  SweepOptions opt;
  opt.positions = true;
  const SweepResult statics = static_position(model, opt);
  auto centre = [](const SweepResult& r, std::size_t i, Corner c) {
    const std::string base = fmt::format("TIRE_WheelCentre_{}_", corner_name(c));
    return Vec3(r.at(i, *r.layout.find(base + "x")), r.at(i, *r.layout.find(base + "y")), r.at(i, *r.layout.find(base + "z")));
  };
  for (const SweepSpec& spec : {SweepSpec{Motion::Heave, -80, 80, 10, {}, {}, {}}, {Motion::Roll, -3, 3, 0.5, {}, {}, {}},
                                {Motion::Pitch, -2, 2, 0.5, {}, {}, {}}, {Motion::Steer, -360, 360, 60, {}, {}, {}},
                                {Motion::Roll, -3, 3, 1, MotionState{{-30, 0, 1, 90}}, {}, {}}}) {
    const SweepResult r = run_sweep(model, spec, opt);
    ASSERT_TRUE(r.complete()) << motion_name(spec.swept) << ": " << r.failures[0].message();
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Corner c : {Corner::RL, Corner::RR}) {
        const std::string what = fmt::format("{} row {} {}", motion_name(spec.swept), i, corner_name(c));
        for (P pivot : {P::CHAS_ArmFor, P::CHAS_ArmAft}) {
          const Vec3 p = test::position(r, i, pivot, c), p0 = test::position(statics, 0, pivot, c);
          EXPECT_NEAR((test::position(r, i, P::NSMA_AttPnt, c) - p).norm(),
                      (test::position(statics, 0, P::NSMA_AttPnt, c) - p0).norm(), 1e-9)
              << what;
          EXPECT_NEAR((centre(r, i, c) - p).norm(), (centre(statics, 0, c) - p0).norm(), 1e-9) << what;
        }
        EXPECT_NEAR(r.at(i, *r.layout.find(fmt::format("TIRE_ContactPatch_{}_z", corner_name(c)))), 0.0, 1e-9) << what;
      }
  }
}

TEST(SemiTrailingArm, HasNoSteeringAxisChannels) {
  // Caster ... spindle length are absent at the rear, not NaN; the front strut keeps them.
  const Model model = example();
  const SweepResult s = static_position(model);
  for (const char* c : {"caster", "kpi", "scrub_radius", "mechanical_trail", "spindle_length"}) {
    EXPECT_TRUE(s.layout.find(fmt::format("{}_fl", c))) << c;
    EXPECT_FALSE(s.layout.find(fmt::format("{}_rl", c))) << c;
    EXPECT_FALSE(s.layout.find(fmt::format("{}_rr", c))) << c;
  }
  for (std::size_t c = 0; c < s.layout.columns.size(); ++c) EXPECT_TRUE(std::isfinite(s.at(0, c))) << s.layout.columns[c];
}

CornerForces rear_forces(const Model& model, const SolvedCar& car, const WheelLoad& load) {
  const CornerModel& m = model.corner(Corner::RL);
  const int i = int(Corner::RL);
  return corner_forces(m, corner_statics(m), car.input[i], car.pose[i], car.body, car.report[i],
                       wheel_wrench(m, car.input[i], car.pose[i], car.body, load));
}

TEST(SemiTrailingArm, MemberForcesMatchTheHandStaticsAboutThePivotAxis) {
  // By hand at the static position (the file's points; the contact patch C = (-2565, 710, 0)
  // under the wheel centre, the body frame the ground frame). The arm turns about the axis
  // a = (P2 - P1) / |P2 - P1|, P1 = CHAS_ArmFor (-2250, 560, 310), P2 = CHAS_ArmAft
  // (-2370, 210, 290), |P2 - P1| = sqrt(120^2 + 350^2 + 20^2) = 370.54 mm. Only the spring
  // (N = NSMA_AttPnt (-2450, 520, 240) on the arm, S = CHAS_AttPnt (-2460, 500, 540), tension
  // F_s pulls N towards S: -F_s e, e = (N - S) / |N - S|) holds it about the axis:
  //   a.((C - P1) x F) + a.((N - P1) x (-F_s e)) = 0.
  // The pivots take the rest: R1 at P1 and R2 at P2 on the arm with R1 + R2 = -(F - F_s e) and
  // (P2 - P1) x R2 = -M, M = (C - P1) x F - (N - P1) x F_s e (a.M = 0 by the first line):
  // R2 across the axis = a x M / |P2 - P1|; the thrust -(F - F_s e).a half on each. The chassis
  // takes -R1, -R2.
  const Model model = example();
  const SolvedCar car = solve_car(model, {});
  ASSERT_FALSE(car.failure);
  const Vec3 P1(-2250, 560, 310), P2(-2370, 210, 290), N(-2450, 520, 240), S(-2460, 500, 540), C(-2565, 710, 0);
  const double length = (P2 - P1).norm();
  EXPECT_NEAR(length, 370.54, 0.005);
  const Vec3 a = (P2 - P1) / length, e = (N - S).normalized();
  for (const Vec3& F : {Vec3(0, 0, 3000), Vec3(-800, 1500, 3000)}) {
    const double F_s = a.dot((C - P1).cross(F)) / a.dot((N - P1).cross(e));
    const Vec3 rest = F - F_s * e, M = (C - P1).cross(F) - (N - P1).cross(F_s * e);
    const Vec3 R2 = a.cross(M) / length - 0.5 * rest.dot(a) * a, R1 = -rest - R2;
    const CornerForces f = rear_forces(model, car, WheelLoad{F, Vec3::Zero()});
    ASSERT_TRUE(f.problem.empty()) << f.problem;
    const std::string what = fmt::format("F ({}, {}, {})", F.x(), F.y(), F.z());
    ASSERT_EQ(f.members.count, 1u) << "the spring alone: no damper, no link";
    EXPECT_NEAR(f.member("spring")->force, F_s, 1e-9 * F.norm()) << what;
    EXPECT_LT(F_s, -1000) << "the spring carries the wheel in compression";
    ASSERT_TRUE(f.pickup(P::CHAS_ArmFor) && f.pickup(P::CHAS_ArmAft));
    EXPECT_LT((f.pickup(P::CHAS_ArmFor)->force + R1).norm(), 1e-9 * F.norm()) << what;
    EXPECT_LT((f.pickup(P::CHAS_ArmAft)->force + R2).norm(), 1e-9 * F.norm()) << what;
    EXPECT_EQ(f.pickup(P::CHAS_ArmFor)->name, "CHAS_ArmFor");
    EXPECT_LT(std::abs(f.unbalanced), 1e-9 * F.norm()) << what;
  }
}

TEST(SemiTrailingArm, VirtualWorkOfTheLoadEqualsThePivotsAndTheSpringsWork) {
  // For a small motion of the arm in each of its 6 freedoms, from a rolled, pitched pose: the
  // load's work equals the work against the pivots' reactions (the chassis pushes the arm by
  // minus its pickups' forces, at the arm's points at the pivots) and the spring's force times
  // its length change. Central differences of the actual positions, relative 1e-6.
  const Model model = example();
  const SolvedCar car = solve_car(model, MotionState{{-20, 1.5, 0.8, 0}});
  ASSERT_FALSE(car.failure);
  const CornerModel& m = model.corner(Corner::RL);
  const Pose& pose = car.pose[int(Corner::RL)];
  const WheelLoad load{{-1200, 2200, 3500}, {20, -40, 30}, {900, 0, 0}};
  const CornerForces f = rear_forces(model, car, load);
  ASSERT_TRUE(f.problem.empty()) << f.problem;
  const Wrench w = wheel_wrench(m, car.input[int(Corner::RL)], pose, car.body, load);
  auto on_arm = [&](const Pose& p, const Vec3& now) {  // where the arm's point now at `now` goes in p
    return p.upright().apply(pose.upright().rotation.inverse() * (now - pose.upright().translation));
  };
  const CornerStatics s = corner_statics(m);
  const CornerStatics::Member& spring = s.members.item[std::size_t(s.spring)];
  for (int freedom = 0; freedom < 6; ++freedom) {
    // A turn (rad) about the wheel centre, or a move (mm).
    const VecN delta = VecN::Unit(6, freedom) * (freedom < 3 ? 1e-3 : 1.0);
    const double h = 1e-4;
    const Pose plus = perturbed(m, pose, h * delta), minus = perturbed(m, pose, -h * delta);
    auto moved = [&](const Vec3& now) { return Vec3((on_arm(plus, now) - on_arm(minus, now)) / (2 * h)); };
    const double load_work = w.force.dot(moved(w.point)) + w.moment.dot(delta.head<3>());
    double reaction_work = 0;
    for (P pivot : {P::CHAS_ArmFor, P::CHAS_ArmAft})
      reaction_work -= (car.body.rotation.transpose() * f.pickup(pivot)->force).dot(moved(m[pivot]));
    auto spring_length = [&](const Pose& p) { return (p.apply(spring.pa) - p.apply(spring.pb)).norm(); };
    const double spring_work = f.member("spring")->force * (spring_length(plus) - spring_length(minus)) / (2 * h);
    // The load's work is stored by the spring and done against the pivots: W_load + W_reactions = T dL.
    EXPECT_NEAR(load_work + reaction_work, spring_work, 1e-6 * (std::abs(load_work) + w.force.norm())) << freedom;
  }
}

TEST(SemiTrailingArm, AStepBeyondTheArmsReachIsNamed) {
  // The rear alone, the body raised until the wheel hangs off the ground.
  ModelSpec spec = example().spec;
  spec.present[int(Axle::Front)] = false;
  spec.vehicle.wheelbase = 2565;
  const SweepResult r = run_sweep(build_model(spec), {Motion::Heave, 0, 800, 50, {}, {}, {}});
  ASSERT_FALSE(r.complete());
  const std::string msg = r.failures[0].message();
  EXPECT_NE(msg.find("mm: corner rl could not be assembled"), std::string::npos) << msg;
}

// A rear axle of the example's with its points replaced: the model's error, or "" if it builds.
std::string rear_problem(const std::string& points, const std::string& steering = "{type: fixed}") {
  const std::string text = fmt::format(
      "vehicle: {{mass: 1000, front_mass_fraction: 0.5, cg_height: 400, brake_front_fraction: 0.6,\n"
      "          drive_front_fraction: 0, wheelbase: 2500}}\n"
      "rear:\n  type: semi_trailing_arm\n  hardpoints:\n{}"
      "  wheel: {{half_track: 710, longitudinal_offset: -2565, tire_diameter: 608, rim_diameter: 355.6, tire_width: 195}}\n"
      "  steering: {}\n",
      points, steering);
  try {
    build_model(io::read_model_text(text, "m.yaml"));
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(SemiTrailingArm, BadInputIsNamed) {
  const std::string spring = "    NSMA_AttPnt: [-2450, 520, 240]\n    CHAS_AttPnt: [-2460, 500, 540]\n";
  const std::string good = "    CHAS_ArmFor: [-2250, 560, 310]\n    CHAS_ArmAft: [-2370, 210, 290]\n" + spring;
  EXPECT_EQ(rear_problem(good), "");
  auto expect = [](const std::string& got, const std::string& want) {
    EXPECT_NE(got.find(want), std::string::npos) << got;
  };
  expect(rear_problem("    CHAS_ArmFor: [-2250, 560, 310]\n" + spring),
         "missing point CHAS_ArmAft (a semi_trailing_arm suspension has");
  expect(rear_problem("    CHAS_ArmFor: [-2250, 560, 310]\n    CHAS_ArmAft: [-2250, 560, 310]\n" + spring),
         "rear axle, left side: CHAS_ArmFor and CHAS_ArmAft coincide");
  // A vertical axis, and one pointing at the contact patch, turn the wheel without lifting it.
  expect(rear_problem("    CHAS_ArmFor: [-2250, 560, 310]\n    CHAS_ArmAft: [-2250, 560, 100]\n" + spring),
         "the arm's pivot axis CHAS_ArmFor-CHAS_ArmAft cannot lift the wheel");
  expect(rear_problem("    CHAS_ArmFor: [-2250, 560, 310]\n    CHAS_ArmAft: [-2565, 710, 0]\n" + spring),
         "the arm's pivot axis CHAS_ArmFor-CHAS_ArmAft cannot lift the wheel");
  expect(rear_problem(good, "{type: rack, c_factor: 50}"),
         "rear axle: steering.type: rack: a semi_trailing_arm has no tie rod and does not steer");
}

}  // namespace
}  // namespace hardpoint
