// Rockers and anti-roll-bar arms: the closed-form stage solve against hand calculations, its
// rates against finite differences.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "kinematics/drawing.hpp"
#include "kinematics/forces.hpp"
#include "kinematics/rocker.hpp"
#include "kinematics/tbar.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using P = Point;

TEST(LinkAngle, TheRootKeepsTheLinkLengthAndIsTheOneNearestThePreviousAngle) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 pivot(u(rng), u(rng), u(rng)), axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 own = pivot + 80 * Vec3(u(rng), u(rng), u(rng));
    const double truth = 2 * u(rng);  // rad
    const Vec3 moved = pivot + Eigen::AngleAxisd(truth, axis) * (own - pivot);
    const Vec3 target = moved + 150 * Vec3(u(rng), u(rng), u(rng));
    const double length = (moved - target).norm();
    const std::optional<double> t = link_angle(pivot, axis, own, target, length, truth + 0.01);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, truth, 1e-7);
    // A target farther than rocker radius + length cannot be reached.
    const Vec3 far = pivot + (own - pivot).norm() * axis.unitOrthogonal() * 10 + 1e3 * axis.unitOrthogonal();
    EXPECT_FALSE(link_angle(pivot, axis, own, far, length, 0));
  }
}

TEST(LinkMisfit, ALinkThatCannotReachMissesByTheGapToItsNearestOrFarthestReach) {
  // `own` turns on a circle of radius 30 about the z axis; the target is 100 mm out from the
  // axis and 40 mm along it: the two ends are between hypot(40, 100 - 30) and hypot(40, 100 +
  // 30) apart.
  const Vec3 pivot = Vec3::Zero(), axis = Vec3::UnitZ(), own(0, 30, 0), target(100, 0, 40);
  const double nearest = std::hypot(40.0, 70.0), farthest = std::hypot(40.0, 130.0);
  for (double length : {150.0, 50.0, 100.0, nearest + 1e-6, farthest - 1e-6}) {
    const double expected = length > farthest ? length - farthest : length < nearest ? length - nearest : 0;
    EXPECT_NEAR(link_misfit(pivot, axis, own, target, length), expected, 1e-9) << length;
    EXPECT_EQ(link_angle(pivot, axis, own, target, length, 0).has_value(), expected == 0) << length;
  }
}

// The planar double wishbone (every pivot axis along x) with a push rod from the lower arm to
// a rocker turning about x, and a U-bar whose drop link hangs from the lower arm.
ModelSpec planar_rocker(Mount bar_on) {
  ModelSpec s = test::Planar{}.spec();
  for (Axle a : kAxles) {
    AxleSpec& axle = s.axle(a);
    const double x0 = a == Axle::Front ? 0 : -2500;
    axle.actuation.type = Actuation::PushRod;
    axle.bar.type = BarSpec::Type::UBar;
    axle.bar.on = bar_on;
    Hardpoints& h = axle.left;
    at(h, "LOWA_RodPnt") = {x0, 600, 150};  // on the arm, 400 mm from its pivot axis (y 200, z 150)
    // The rocker's rod arm (O to ROCK_RodPnt) square to the rod at static.
    at(h, "CHAS_RocAx1") = {x0 - 20, 404, 495};
    at(h, "CHAS_RocAx2") = {x0 + 20, 404, 495};  // the axis points along +x
    at(h, "ROCK_RodPnt") = {x0, 350, 450};
    at(h, "ROCK_SprPnt") = {x0, 354, 555};
    at(h, "CHAS_SprPnt") = {x0, 50, 560};
    at(h, "ROCK_BarPnt") = {x0, 250, 450};
    at(h, "LOWA_BarPnt") = {x0, 500, 150};  // on the arm, 300 mm from its pivot axis
    at(h, "CHAS_BarPnt") = {x0 - 100, 450, 250};  // the bar axis is the y axis at x0 - 100, z 250
    at(h, "BARA_LnkPnt") = {x0, 450, 250};  // a 100 mm arm along +x
  }
  return s;
}

// The lower arm's angle in the front view, body frame: from its pivot axis (y 200, z 150) to
// the ball joint. `frame` takes ground-frame vectors to the body frame.
double lower_arm_angle(const Vec3& ball, const Vec3& pivot, const Eigen::Matrix3d& frame) {
  const Vec3 r = frame * (ball - pivot);
  return std::atan2(r.z(), r.y());
}

// The body's rotation, from two chassis vectors that are x and y at static.
Eigen::Matrix3d body_frame(const SweepResult& r, std::size_t row, Axle a) {
  const Corner l = corner_of(a, Side::Left), rr = corner_of(a, Side::Right);
  const Vec3 x = (test::position(r, row, P::CHAS_LowFor, l) - test::position(r, row, P::CHAS_LowAft, l)).normalized();
  Vec3 y = test::position(r, row, P::CHAS_LowFor, l) - test::position(r, row, P::CHAS_LowFor, rr);
  y = (y - y.dot(x) * x).normalized();
  Eigen::Matrix3d to_body;
  to_body << x.transpose(), y.transpose(), x.cross(y).transpose();
  return to_body;
}

// The angle at `a` in the triangle of sides a-b (ab), a-c (ac) and b-c (bc): law of cosines.
double cosine_law(double ab, double ac, double bc) { return std::acos((ab * ab + ac * ac - bc * bc) / (2 * ab * ac)); }

// The planar rocker's angle (rad) at row i of a sweep with positions, by hand.
// Front view (y, z): rocker axis O, rod on the rocker Q0, rod on the arm R0 at static.
constexpr double Oy = 404, Oz = 495, Qy = 350, Qz = 450, Ry = 600, Rz = 150;
double planar_rocker_angle(const SweepResult& r, std::size_t i) {
  const double radius = std::hypot(Qy - Oy, Qz - Oz), rod = std::hypot(Qy - Ry, Qz - Rz);
  // Q is where the circle about O (the rocker) meets the circle about R (the rod): at the angle
  // of O->R plus or minus the triangle's angle at O; the sign is the one that gives Q0.
  auto rocker_point_angle = [&](double ry, double rz, double sign) {
    const double d = std::hypot(ry - Oy, rz - Oz);
    return std::atan2(rz - Oz, ry - Oy) + sign * cosine_law(radius, d, rod);
  };
  const double q0 = std::atan2(Qz - Oz, Qy - Oy);
  const double sign = std::abs(rocker_point_angle(Ry, Rz, 1) - q0) < 1e-9 ? 1 : -1;
  EXPECT_NEAR(rocker_point_angle(Ry, Rz, sign), q0, 1e-9);
  const Eigen::Matrix3d frame = body_frame(r, i, Axle::Front);
  // The rod's arm end turns with the arm: 400 mm from the pivot axis at the arm's angle.
  const double alpha = lower_arm_angle(test::position(r, i, P::UPRI_LowPnt, Corner::FL),
                                       test::position(r, i, P::CHAS_LowFor, Corner::FL), frame);
  const double ry = 200 + 400 * std::cos(alpha), rz = 150 + 400 * std::sin(alpha);
  // Turning about +x takes y towards z: the rocker angle is the growth of atan2(z, y).
  return rocker_point_angle(ry, rz, sign) - q0;
}

// A spec built in code meets its layout by name, as a model file does: a point its templates
// declare but the spec does not give is refused, naming the corner, the layout and the point.
TEST(PlanarRocker, ASpecWithoutOneOfItsLayoutsPointsIsRefusedNamingTheTemplateAndThePoint) {
  ModelSpec s = planar_rocker(Mount::LowerArm);
  s.axle(Axle::Rear).left.erase("ROCK_RodPnt");
  try {
    build_model(s);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("rear axle, left side: a double_wishbone suspension with a push_rod and a "
                                         "u_bar has ROCK_RodPnt, which is not given (its points: CHAS_LowFor, "),
              std::string::npos)
        << e.what();
  }
}

TEST(PlanarRocker, RockerAngleFollowsTheRodByTheLawOfCosines) {
  const Model model = build_model(planar_rocker(Mount::LowerArm));
  SweepOptions opt;
  opt.positions = true;
  const SweepResult r = run_sweep(model, {Motion::Heave, -40, 40, 10, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete()) << r.failures[0].message();
  for (std::size_t i = 0; i < r.rows; ++i) {
    const double expected = deg(planar_rocker_angle(r, i));
    EXPECT_NEAR(test::value(r, i, "rocker_angle_fl"), expected, 1e-9) << "heave " << r.at(i, 0);
    EXPECT_NEAR(test::value(r, i, "rocker_angle_fr"), expected, 1e-9) << "heave " << r.at(i, 0);
  }
  EXPECT_GT(std::abs(test::value(r, 0, "rocker_angle_fl")), 5.0);  // the rocker did turn
}

TEST(PlanarRocker, ARodThatCannotReachIsReportedWithByHowMuch) {
  // In bump the lower arm lifts the rod's end R towards the rocker axis O: once |R - O| +
  // the rocker radius is less than the rod, the rod is too long at every rocker angle by the
  // difference (front view: every point at x0 but the axis's ends, which are on the axis).
  const Model model = build_model(planar_rocker(Mount::LowerArm));
  const CornerModel& m = model.corner(Corner::FL);
  auto yz = [](const Vec3& p) { return Eigen::Vector2d(p.y(), p.z()); };
  const Eigen::Vector2d O = yz(m[P::CHAS_RocAx1]), P0 = yz(m[P::CHAS_LowFor]), R0 = yz(m[P::LOWA_RodPnt]);
  const double radius = (yz(m[P::ROCK_RodPnt]) - O).norm(), rod = (yz(m[P::ROCK_RodPnt]) - R0).norm();
  for (double bump : {110.0, 130.0}) {
    Pose pose;
    const SolveReport rep = solve_corner(m, CornerInput{Vec3::UnitZ(), bump, 0}, pose);
    ASSERT_EQ(rep.status, SolveStatus::Unreachable) << bump;
    EXPECT_EQ(rep.unreachable_body, kRocker);
    // The arm's turn, from its ball joint on the converged upright.
    const Eigen::Vector2d b0 = yz(m[P::UPRI_LowPnt]) - P0, b = yz(pose.upright().apply(m[P::UPRI_LowPnt])) - P0;
    const double turn = std::atan2(b.y(), b.x()) - std::atan2(b0.y(), b0.x());
    const Eigen::Vector2d R = P0 + Eigen::Rotation2Dd(turn) * (R0 - P0);
    const double d = (R - O).norm();
    ASSERT_LT(d + radius, rod) << bump;  // the case worked out above
    EXPECT_NEAR(rep.misfit, rod - (d + radius), 1e-9) << bump;
  }
}

// The U-bar arm end E turns about the bar axis (along y, through C) in the plane y = C_y; the
// drop link of length L from D cuts that plane in a circle of radius sqrt(L^2 - (C_y - D_y)^2)
// about D's projection. E is where it meets the arm's circle: law of cosines in the (x, z)
// plane. Turning by +phi about +y takes the arm's atan2(z, x) down by phi.
struct PlanarBar {
  double Cx = -100, Cy = 450, Cz = 250, arm = 100;
  double link = std::hypot(50.0, 100.0);  // BARA_LnkPnt (0, 450, 250) to LOWA_BarPnt (0, 500, 150)
  double sign = 0;
  double psi(double dx, double dy, double dz, double s) const {
    const double in_plane = std::sqrt(link * link - (Cy - dy) * (Cy - dy));
    const double d = std::hypot(dx - Cx, dz - Cz);
    return std::atan2(dz - Cz, dx - Cx) + s * cosine_law(arm, d, in_plane);
  }
  PlanarBar() { sign = std::abs(psi(0, 500, 150, 1) - 0.0) < 1e-9 ? 1 : -1; }
  double angle(double dx, double dy, double dz) const { return 0.0 - psi(dx, dy, dz, sign); }
};

TEST(PlanarUBar, TwistIsZeroInHeaveAndMatchesTheHandCalculationInRoll) {
  const Model model = build_model(planar_rocker(Mount::LowerArm));
  SweepOptions opt;
  opt.positions = true;
  const PlanarBar bar;
  ASSERT_NEAR(bar.angle(0, 500, 150), 0.0, 1e-9);
  for (Motion m : {Motion::Heave, Motion::Roll}) {
    const SweepResult r = run_sweep(model, {m, m == Motion::Heave ? -40.0 : -3.0, m == Motion::Heave ? 40.0 : 3.0,
                                            m == Motion::Heave ? 10.0 : 1.0, {}, {}, {}}, opt);
    ASSERT_TRUE(r.complete()) << r.failures[0].message();
    for (std::size_t i = 0; i < r.rows; ++i) {
      const Eigen::Matrix3d frame = body_frame(r, i, Axle::Front);
      // Each side's drop-link end, 300 mm out along its arm; the right side seen mirrored (its
      // bar arm turns about the same +y axis: a mirror in y keeps turns about y).
      std::array<double, 2> phi{};
      for (Side s : {Side::Left, Side::Right}) {
        const Corner c = corner_of(Axle::Front, s);
        Vec3 ball = frame * test::position(r, i, P::UPRI_LowPnt, c), pivot = frame * test::position(r, i, P::CHAS_LowFor, c);
        if (s == Side::Right) ball = mirror(ball), pivot = mirror(pivot);
        const double alpha = std::atan2(ball.z() - pivot.z(), ball.y() - pivot.y());
        phi[int(s)] = bar.angle(0, 200 + 300 * std::cos(alpha), 150 + 300 * std::sin(alpha));
      }
      const double twist = test::value(r, i, "bar_twist_front");
      EXPECT_NEAR(twist, deg(phi[0] - phi[1]), 1e-9) << motion_name(m) << " " << r.at(i, 0);
      EXPECT_NEAR(test::value(r, i, "bar_arm_angle_fl"), deg(phi[0]), 1e-9) << motion_name(m) << " " << r.at(i, 0);
      EXPECT_NEAR(test::value(r, i, "bar_arm_angle_fr"), deg(phi[1]), 1e-9) << motion_name(m) << " " << r.at(i, 0);
      if (m == Motion::Heave) {
        EXPECT_NEAR(twist, 0.0, 1e-9);
      }
      if (m == Motion::Roll && r.at(i, 0) != 0) {
        EXPECT_GT(std::abs(twist), 1.0) << r.at(i, 0);
      }
    }
  }
}

// Wheel travel along the body's z (positive in bump) of a corner: the wheel centre relative
// to a chassis point, in the body frame.
double wheel_travel(const SweepResult& r, std::size_t row, Corner c) {
  const Eigen::Matrix3d frame = body_frame(r, row, axle_of(c));
  const std::string wc = fmt::format("TIRE_WheelCentre_{}_", corner_name(c));
  const Vec3 centre(test::value(r, row, wc + "x"), test::value(r, row, wc + "y"), test::value(r, row, wc + "z"));
  return (frame * (centre - test::position(r, row, P::CHAS_LowFor, c))).z();
}

TEST(RockerRates, MotionRatiosAndTheRockerRateEqualCentralDifferencesInHeave) {
  const Model model = test::fsae();
  SweepOptions opt;
  opt.positions = true;
  const double h = 1e-3;
  for (double at : {-25.0, 0.0, 20.0}) {
    const SweepResult r = run_sweep(model, {Motion::Heave, at - h, at + h, h, {}, {}, {}}, opt);
    ASSERT_TRUE(r.complete() && r.rows == 3);
    for (Corner c : kCorners) {
      const double travel = wheel_travel(r, 2, c) - wheel_travel(r, 0, c);
      for (auto [ratio, length] : {std::pair{"motion_ratio", "coilover_length"}, {"damper_motion_ratio", "damper_length"}}) {
        const auto col = [&](const char* name, std::size_t row) {
          return test::value(r, row, fmt::format("{}_{}", name, corner_name(c)));
        };
        const double fd = -(col(length, 2) - col(length, 0)) / travel;
        EXPECT_NEAR(col(ratio, 1), fd, 1e-6) << ratio << " " << corner_name(c) << " heave " << at;
      }
      const std::string angle = fmt::format("rocker_angle_{}", corner_name(c));
      const double fd = (test::value(r, 2, angle) - test::value(r, 0, angle)) / travel;
      EXPECT_NEAR(test::value(r, 1, fmt::format("rocker_angle_rate_{}", corner_name(c))), fd, 1e-6)
          << corner_name(c) << " heave " << at;
      EXPECT_GT(std::abs(fd), 0.1);  // deg/mm: the rockers do turn
    }
  }
}

TEST(RockerRates, BarMotionRatioEqualsTheCentralDifferenceOfTheTwistInRoll) {
  for (const Model& model : {test::fsae(), test::fsae_tbar()}) {
    SweepOptions opt;
    opt.positions = true;
    const double h = 1e-4;  // deg of roll
    const SweepResult r = run_sweep(model, {Motion::Roll, -h, h, h, {}, {}, {}}, opt);
    ASSERT_TRUE(r.complete() && r.rows == 3);
    for (Axle a : kAxles) {
      const Corner l = corner_of(a, Side::Left), rr = corner_of(a, Side::Right);
      const auto relative = [&](std::size_t row) { return wheel_travel(r, row, l) - wheel_travel(r, row, rr); };
      const std::string twist = fmt::format("bar_twist_{}", axle_name(a));
      const double fd = (test::value(r, 2, twist) - test::value(r, 0, twist)) / (relative(2) - relative(0));
      EXPECT_NEAR(test::value(r, 1, fmt::format("bar_motion_ratio_{}", axle_name(a))), fd, 1e-6) << axle_name(a);
      EXPECT_GT(std::abs(fd), 0.02);  // the bars twist (the T-bar's long rear lever least)
    }
  }
}

// A T-bar turning about the y axis through the origin, its shaft along +x to the junction
// (100, 0, 0), its lever along y with ends at y = +-r, vertical drop links of length L below
// the ends.
TBar planar_tbar(double r, double L) {
  TBar t;
  t.pivot = Vec3::Zero();
  t.axis = Vec3::UnitY();
  t.junction = {100, 0, 0};
  t.shaft = Vec3::UnitX();
  t.end = {Vec3(100, r, 0), Vec3(100, -r, 0)};
  t.length = {L, L};
  return t;
}

TEST(TBarByHand, OppositeEndsTwistTheLeverByAsinDOverRAndEqualOnesTurnTheT) {
  const double r = 150, L = 80;
  const TBar t = planar_tbar(r, L);
  for (double d : {5.0, 20.0, 60.0, -30.0}) {
    // Twisting by phi about +x lifts the left end to z = r sin(phi) and draws it in to
    // y = r cos(phi), the right end the opposite way: links still vertical below the ends
    // moved by +d and -d need sin(phi) = d / r, with the T not turned.
    const double in = std::sqrt(r * r - d * d);
    const std::optional<TBarPose> p = solve_tbar(t, {Vec3(100, in, d - L), Vec3(100, -in, -d - L)}, {});
    ASSERT_TRUE(p) << d;
    EXPECT_NEAR(p->twist, std::asin(d / r), 1e-12) << d;
    EXPECT_NEAR(p->heave, 0.0, 1e-12) << d;
  }
  for (double h : {5.0, 30.0, -20.0}) {
    // Turning the T by theta about +y takes the junction to (100 cos(theta), 0, -100 sin(theta)):
    // both ends lowered by h need sin(theta) = h / 100, the lever untwisted.
    const double x = std::sqrt(100 * 100 - h * h);
    const std::optional<TBarPose> p = solve_tbar(t, {Vec3(x, r, -h - L), Vec3(x, -r, -h - L)}, {});
    ASSERT_TRUE(p) << h;
    EXPECT_NEAR(p->heave, std::asin(h / 100), 1e-12) << h;
    EXPECT_NEAR(p->twist, 0.0, 1e-12) << h;
  }
  // Link ends farther than the lever can follow. The left end is |(100, r, 0)| from the pivot
  // at every pose (both turns are about axes through it), its link's lower end |(100, r, -L -
  // 400)|: the link is too short by at least their difference less L.
  Eigen::Vector2d misfit;
  EXPECT_FALSE(solve_tbar(t, {Vec3(100, r, -L - 400), Vec3(100, -r, -L)}, {}, &misfit));
  EXPECT_LE(misfit[0], L - (Vec3(100, r, -L - 400).norm() - Vec3(100, r, 0).norm()));
  EXPECT_GT(std::abs(misfit[0]), std::abs(misfit[1]));
}

TEST(TBarByHand, JacobianEqualsCentralDifferences) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    TBar t;
    t.pivot = 50 * Vec3(u(rng), u(rng), u(rng));
    t.axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    t.junction = t.pivot + 100 * Vec3(u(rng), u(rng), u(rng));
    t.shaft = (t.junction - t.pivot).normalized();
    t.end = {t.junction + 150 * Vec3(u(rng), u(rng), u(rng)), t.junction + 150 * Vec3(u(rng), u(rng), u(rng))};
    const std::array<Vec3, 2> lower{t.end[0] + 80 * Vec3(u(rng), u(rng), u(rng)),
                                    t.end[1] + 80 * Vec3(u(rng), u(rng), u(rng))};
    t.length = {90, 70};
    const TBarPose at{0.5 * u(rng), 0.5 * u(rng)};
    Eigen::Matrix2d j;
    tbar_residual(t, at, lower, &j);
    const double h = 1e-6;
    for (int k = 0; k < 2; ++k) {
      TBarPose plus = at, minus = at;
      (k == 0 ? plus.heave : plus.twist) += h;
      (k == 0 ? minus.heave : minus.twist) -= h;
      const Eigen::Vector2d fd = (tbar_residual(t, plus, lower) - tbar_residual(t, minus, lower)) / (2 * h);
      EXPECT_NEAR(j(0, k), fd[0], 1e-6 * (1 + std::abs(fd[0]))) << trial << " column " << k;
      EXPECT_NEAR(j(1, k), fd[1], 1e-6 * (1 + std::abs(fd[1]))) << trial << " column " << k;
    }
  }
}

// The FSAE T-bar example (on the rockers at the front, the lower arms at the rear): at every
// step of every motion the drop links keep their lengths, the junction turns about the pivot
// axis and the lever about the shaft; bar_twist and tbar_heave_angle equal the angles read off
// the points; no twist in heave and pitch, twist in roll; left and right mirrored.
TEST(TBarInvariants, DropLinksKeptTheTRigidAndItsAnglesAsDrawnAtEveryStep) {
  const Model model = test::fsae_tbar();
  SweepOptions opt;
  opt.positions = true;
  const SweepResult statics = static_position(model, opt);
  const std::array<P, 2> lower{P::ROCK_BarPnt, P::LOWA_BarPnt};
  struct Frame {
    Vec3 piv, axs, junc;
    std::array<Vec3, 2> end, low;
  };
  auto frame = [&](const SweepResult& r, std::size_t i, Axle a) {
    const Corner l = corner_of(a, Side::Left), rr = corner_of(a, Side::Right);
    const auto at = [&](P p, Corner c) { return test::position(r, i, p, c); };
    return Frame{at(P::CHAS_TbrPiv, l), at(P::CHAS_TbrAxs, l), at(P::TBAR_Junc, l),
                 {at(P::TBAR_LnkPnt, l), at(P::TBAR_LnkPnt, rr)},
                 {at(lower[int(a)], l), at(lower[int(a)], rr)}};
  };
  // The shaft's angle about the pivot axis against a chassis direction, and the lever's about
  // the shaft against the pivot axis seen normal to the shaft (which turns with the T).
  auto angles = [&](const SweepResult& r, std::size_t i, Axle a) {
    const Frame f = frame(r, i, a);
    const Vec3 axis = (f.axs - f.piv).normalized(), s = (f.junc - f.piv).normalized();
    const Corner l = corner_of(a, Side::Left);
    Vec3 e2 = test::position(r, i, P::CHAS_LowFor, l) - test::position(r, i, P::CHAS_LowAft, l);
    e2 = (e2 - e2.dot(axis) * axis).normalized();
    const double heave = std::atan2(s.dot(axis.cross(e2)), s.dot(e2));
    const Vec3 f2 = (axis - axis.dot(s) * s).normalized(), f3 = s.cross(f2);
    Vec3 w = f.end[0] - f.end[1];
    w -= w.dot(s) * s;
    return std::pair{heave, std::atan2(w.dot(f3), w.dot(f2))};
  };
  const SweepSpec specs[] = {{Motion::Heave, -30, 30, 5, {}, {}, {}},
                             {Motion::Roll, -2, 2, 0.5, {}, {}, {}},
                             {Motion::Pitch, -1.5, 1.5, 0.5, {}, {}, {}},
                             {Motion::Steer, -135, 135, 15, {}, {}, {}},
                             {Motion::Roll, -2, 2, 0.5, MotionState{{-15, 0, 0, 60}}, {}, {}}};
  for (const SweepSpec& spec : specs) {
    const SweepResult r = run_sweep(model, spec, opt);
    ASSERT_TRUE(r.complete()) << r.failures[0].message();
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Axle a : kAxles) {
        const std::string what = fmt::format("{} {} {}", motion_name(spec.swept), r.at(i, 0), axle_name(a));
        const Frame f = frame(r, i, a), f0 = frame(statics, 0, a);
        const auto kept = [&](const Vec3& p, const Vec3& q, const Vec3& p0, const Vec3& q0, const char* name) {
          EXPECT_NEAR((p - q).norm(), (p0 - q0).norm(), 1e-9) << what << " " << name;
        };
        for (int k = 0; k < 2; ++k) {
          kept(f.end[k], f.low[k], f0.end[k], f0.low[k], "drop link");
          kept(f.end[k], f.junc, f0.end[k], f0.junc, "lever half");
          kept(f.end[k], f.piv, f0.end[k], f0.piv, "lever end about the shaft's base");
        }
        kept(f.end[0], f.end[1], f0.end[0], f0.end[1], "lever");
        kept(f.junc, f.piv, f0.junc, f0.piv, "shaft");
        kept(f.junc, f.axs, f0.junc, f0.axs, "junction about the pivot axis");
        const auto [heave, twist] = angles(r, i, a);
        const auto [heave0, twist0] = angles(statics, 0, a);
        const double bar = test::value(r, i, fmt::format("bar_twist_{}", axle_name(a)));
        EXPECT_NEAR(bar, deg(twist - twist0), 1e-9) << what;
        EXPECT_NEAR(test::value(r, i, fmt::format("tbar_heave_angle_{}", axle_name(a))), deg(heave - heave0), 1e-9)
            << what;
        const bool symmetric = (spec.swept == Motion::Heave || spec.swept == Motion::Pitch);
        if (symmetric) {
          EXPECT_NEAR(bar, 0.0, 1e-9) << what;
          EXPECT_LT((f.end[1] - mirror(f.end[0])).norm(), 1e-9) << what;
          EXPECT_NEAR(f.junc.y(), 0.0, 1e-9) << what;
        }
        if (spec.swept == Motion::Roll && r.at(i, 0) != 0) {
          EXPECT_GT(std::abs(bar), 0.3 * std::abs(r.at(i, 0))) << what;
        }
        if (spec.swept == Motion::Roll && spec.held[Motion::Heave] == 0) {
          // The mirror image of a roll is the opposite roll: the opposite twist.
          EXPECT_NEAR(bar, -test::value(r, r.rows - 1 - i, fmt::format("bar_twist_{}", axle_name(a))), 1e-9) << what;
        }
      }
    if (spec.swept == Motion::Heave) {
      EXPECT_GT(std::abs(test::value(r, 0, "tbar_heave_angle_front")), 1.0);  // the T did turn
    }
  }
}

// The drawing links a and b, and has both points.
bool linked(const Geometry& g, const std::string& a, const std::string& b) {
  for (const auto& [p, q] : g.links)
    if ((p == a && q == b) || (p == b && q == a)) return g.points.count(a) && g.points.count(b);
  return false;
}

TEST(RockerDrawing, TheDrawingsLinkTheRodRockerSpringDamperAndBar) {
  const Geometry g = static_geometry(test::fsae(), "fsae");
  const auto has = [&](const std::string& a, const std::string& b) { return linked(g, a, b); };
  EXPECT_TRUE(has("LOWA_RodPnt_fl", "ROCK_RodPnt_fl"));   // push rod
  EXPECT_TRUE(has("UPPA_RodPnt_rr", "ROCK_RodPnt_rr"));   // pull rod
  EXPECT_TRUE(has("ROCK_SprPnt_fr", "CHAS_SprPnt_fr"));   // spring
  EXPECT_TRUE(has("ROCK_DmpPnt_rl", "CHAS_DmpPnt_rl"));   // separate damper
  EXPECT_TRUE(has("CHAS_RocAx1_fl", "CHAS_RocAx2_fl"));   // rocker axis
  EXPECT_TRUE(has("BARA_LnkPnt_fl", "ROCK_BarPnt_fl"));   // drop link
  EXPECT_TRUE(has("CHAS_BarPnt_rl", "CHAS_BarPnt_rr"));   // bar tube
  EXPECT_FALSE(g.points.count("NSMA_AttPnt_fl"));          // no coil-over on the upright
  // Drawn as symbols, moving end first: a coil-over on each front rocker; at the rear a
  // spring and a separate damper on each rocker.
  using K = Element::Kind;
  std::vector<std::tuple<K, std::string, std::string>> elements;
  for (const auto& e : g.elements) elements.emplace_back(e.kind, e.from, e.to);
  EXPECT_THAT(elements, ::testing::UnorderedElementsAre(
                            std::tuple{K::coilover, "ROCK_SprPnt_fl", "CHAS_SprPnt_fl"},
                            std::tuple{K::coilover, "ROCK_SprPnt_fr", "CHAS_SprPnt_fr"},
                            std::tuple{K::spring, "ROCK_SprPnt_rl", "CHAS_SprPnt_rl"},
                            std::tuple{K::damper, "ROCK_DmpPnt_rl", "CHAS_DmpPnt_rl"},
                            std::tuple{K::spring, "ROCK_SprPnt_rr", "CHAS_SprPnt_rr"},
                            std::tuple{K::damper, "ROCK_DmpPnt_rr", "CHAS_DmpPnt_rr"}));
  const Geometry t = static_geometry(test::fsae_tbar(), "fsae t-bar");
  const auto t_has = [&](const std::string& a, const std::string& b) { return linked(t, a, b); };
  EXPECT_TRUE(t_has("CHAS_TbrPiv_fl", "CHAS_TbrAxs_fl"));  // pivot axis
  EXPECT_TRUE(t_has("CHAS_TbrPiv_rl", "TBAR_Junc_rl"));    // shaft
  EXPECT_TRUE(t_has("TBAR_Junc_fr", "TBAR_LnkPnt_fr"));    // lever, right half
  EXPECT_TRUE(t_has("TBAR_LnkPnt_rr", "LOWA_BarPnt_rr"));  // drop link
  EXPECT_FALSE(t.points.count("CHAS_BarPnt_fl"));          // no U-bar tube
}

// The angle (deg) the rocker turned from row `from` to row `row` of a sweep with positions:
// ROCK_RodPnt about CHAS_RocAx1 -> CHAS_RocAx2, both rows seen in the body frame, times the
// side sign (as rocker_angle counts the right side).
double rocker_turn(const SweepResult& r, std::size_t from, std::size_t row, Corner c) {
  auto in_body = [&](std::size_t i, P p) { return Vec3(body_frame(r, i, axle_of(c)) * (test::position(r, i, p, c) - test::position(r, i, P::CHAS_RocAx1, c))); };
  const Vec3 axis = in_body(from, P::CHAS_RocAx2).normalized();
  const auto across = [&](const Vec3& v) { return Vec3(v - v.dot(axis) * axis); };
  const Vec3 p0 = across(in_body(from, P::ROCK_RodPnt)), p = across(in_body(row, P::ROCK_RodPnt));
  return side_sign(side_of(c)) * deg(std::atan2(axis.dot(p0.cross(p)), p0.dot(p)));
}

TEST(TorsionBar, ItsTwistIsTheRockerAngleMeasuredFromThePositions) {
  const Model model = test::fsae_torsion_bars(3, 4);
  SweepOptions opt;
  opt.positions = true;
  for (const SweepSpec& sweep : {SweepSpec{Motion::Heave, -30, 30, 5, {}, {}, {}}, SweepSpec{Motion::Roll, -2, 2, 0.5, {}, {}, {}}}) {
    const SweepResult r = run_sweep(model, sweep, opt);
    ASSERT_TRUE(r.complete());
    const std::size_t zero = r.rows / 2;  // the static row: the ranges are symmetric about 0
    ASSERT_EQ(r.at(zero, 0), 0.0);
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Corner c : kCorners) {
        const double twist = test::value(r, i, fmt::format("torsion_bar_twist_{}", corner_name(c)));
        EXPECT_NEAR(twist, rocker_turn(r, zero, i, c), 1e-9) << corner_name(c) << " " << r.at(i, 0);
        EXPECT_EQ(twist, test::value(r, i, fmt::format("rocker_angle_{}", corner_name(c))));
        if (i != zero && sweep.swept == Motion::Heave) {
          EXPECT_GT(std::abs(twist), 0.5);  // the bars do twist
        }
      }
    EXPECT_FALSE(r.layout.find("coilover_length_fl"));  // a torsion bar has no ends
    EXPECT_FALSE(r.layout.find("motion_ratio_rr"));
  }
}

TEST(TorsionBar, WheelRateIsTheBarRateTimesTheSquaredTwistRateFromCentralDifferences) {
  // The bar stores U = 1/2 K theta^2 with K = 1000 k_t 180/pi N mm/rad (k_t in N m/deg, theta
  // in rad). The wheel rate is d2U/dz2 at the step (without the change of dtheta/dz, as k MR^2
  // for a coil-over): K (dtheta_rad/dz)^2 = 1000 k_t (180/pi) (pi/180)^2 (dtheta_deg/dz)^2
  // = 1000 k_t (pi/180) (dtheta_deg/dz)^2 N/mm, dtheta_deg/dz in deg of twist per mm of wheel
  // travel, here from a central difference of the twist over +-1e-3 mm of heave.
  const double k_front = 3, k_rear = 4.5, pi = std::acos(-1.0);  // N m/deg
  const Model model = test::fsae_torsion_bars(k_front, k_rear);
  SweepOptions opt;
  opt.positions = true;
  const double h = 1e-3;
  for (double at : {-20.0, 0.0, 15.0}) {
    const SweepResult r = run_sweep(model, {Motion::Heave, at - h, at + h, h, {}, {}, {}}, opt);
    ASSERT_TRUE(r.complete() && r.rows == 3);
    for (Corner c : kCorners) {
      const std::string twist = fmt::format("torsion_bar_twist_{}", corner_name(c));
      const double rate = (test::value(r, 2, twist) - test::value(r, 0, twist)) / (wheel_travel(r, 2, c) - wheel_travel(r, 0, c));
      EXPECT_NEAR(test::value(r, 1, fmt::format("torsion_bar_twist_rate_{}", corner_name(c))), rate, 1e-6) << corner_name(c);
      const double k_t = axle_of(c) == Axle::Front ? k_front : k_rear;
      const double wheel_rate = 1000 * k_t * (pi / 180) * rate * rate;  // N/mm
      EXPECT_NEAR(test::value(r, 1, fmt::format("wheel_rate_heave_{}", corner_name(c))), wheel_rate, 1e-5 * wheel_rate)
          << corner_name(c) << " heave " << at;
      EXPECT_GT(wheel_rate, 5.0);
    }
  }
}

// Under a load a torsion bar is no member: no force_spring column, the rod's and the links' are there.
TEST(TorsionBar, IsATorqueNotAMemberOfTheForces) {
  const Model model = test::fsae_torsion_bars(3, 4);
  const ChannelLayout l = ChannelLayout::make(model, Motion::Heave, false, {}, true);
  EXPECT_FALSE(l.find("force_spring_fl"));
  EXPECT_TRUE(l.find("force_push_rod_fl"));
  EXPECT_TRUE(l.find("force_lower_front_leg_fl"));
}

TEST(ThirdSpring, ItsTravelInHeaveIsTheHandValueOfThePlanarRockers) {
  // The planar rockers turn about x through (y 404, z 495); the third spring's left end at
  // (y 380, z 560) turns with the left rocker by its angle theta (by hand: the law of cosines,
  // planar_rocker_angle), the right end is its mirror image, so the spring lies along y:
  //   L = 2 (Oy + rho cos(phi0 + theta)), rho = hypot(380 - 404, 560 - 495),
  //   phi0 = atan2(560 - 495, 380 - 404), travel = 2 * 380 - L.
  ModelSpec spec = planar_rocker(Mount::LowerArm);
  for (Axle a : kAxles) {
    spec.axle(a).third_spring.present = true;
    at(spec.axle(a).left, "ROCK_3rdPnt") = {a == Axle::Front ? 0.0 : -2500.0, 380, 560};
  }
  SweepOptions opt;
  opt.positions = true;
  const SweepResult r = run_sweep(build_model(spec), {Motion::Heave, -40, 40, 10, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete()) << r.failures[0].message();
  const double rho = std::hypot(380.0 - Oy, 560.0 - Oz), phi0 = std::atan2(560.0 - Oz, 380.0 - Oy);
  for (std::size_t i = 0; i < r.rows; ++i) {
    const double length = 2 * (Oy + rho * std::cos(phi0 + planar_rocker_angle(r, i)));
    EXPECT_NEAR(test::value(r, i, "third_spring_length_front"), length, 1e-9) << "heave " << r.at(i, 0);
    EXPECT_NEAR(test::value(r, i, "third_spring_travel_front"), 760 - length, 1e-9) << "heave " << r.at(i, 0);
  }
  EXPECT_GT(std::abs(test::value(r, 0, "third_spring_travel_front")), 10.0);  // it does move
}

TEST(ThirdSpring, InRollOfTheSymmetricCarItsLengthIsStationaryAndInHeaveItsRatioIsTheCentralDifference) {
  const Model model = test::fsae_third_spring();
  SweepOptions opt;
  opt.positions = true;
  const double h = 1e-3;  // deg of roll, mm of heave
  const SweepResult roll = run_sweep(model, {Motion::Roll, -h, h, h, {}, {}, {}}, opt);
  const SweepResult heave = run_sweep(model, {Motion::Heave, -h, h, h, {}, {}, {}}, opt);
  ASSERT_TRUE(roll.complete() && heave.complete());
  for (Axle a : kAxles) {
    const std::string length = fmt::format("third_spring_length_{}", axle_name(a));
    const Corner l = corner_of(a, Side::Left), rr = corner_of(a, Side::Right);
    // Heave: both wheels travel alike; the ratio is the spring's shortening per mm of that.
    const double travel = wheel_travel(heave, 2, l) - wheel_travel(heave, 0, l);
    EXPECT_NEAR(travel, wheel_travel(heave, 2, rr) - wheel_travel(heave, 0, rr), 1e-9);
    const double ratio = -(test::value(heave, 2, length) - test::value(heave, 0, length)) / travel;
    EXPECT_NEAR(test::value(heave, 1, fmt::format("third_spring_motion_ratio_{}", axle_name(a))), ratio, 1e-6) << axle_name(a);
    EXPECT_GT(ratio, 0.3) << axle_name(a);  // it shortens in bump
    // Roll: one wheel rises as far as the other falls; by the mirror symmetry L(phi) = L(-phi).
    const double roll_travel = wheel_travel(roll, 2, l) - wheel_travel(roll, 0, l);
    EXPECT_GT(std::abs(roll_travel), 1e-2);
    EXPECT_NEAR((test::value(roll, 2, length) - test::value(roll, 0, length)) / roll_travel, 0.0, 1e-8) << axle_name(a);
  }
}

// A step that does not converge (one Newton iteration allowed) on an axle the member forces
// refuse (a third spring on the T-bar) is reported, naming the step, the corner and the row
// furthest off, not thrown (the row's name comes from the member list, which the forces' refusal
// must not guard).
TEST(ThirdSpring, AStepThatDoesNotConvergeIsReportedNamingTheCornerAndStep) {
  ModelSpec spec = test::fsae_tbar().spec;
  spec.axle(Axle::Front).third_spring = {true, ThirdSpring::TBar, 40, {Vec3(-40, 0, 480), Vec3(-40, 0, 600)}};
  const Model model = build_model(spec);
  EXPECT_THROW(require_forces(model), ModelError);
  SweepOptions opt;
  opt.solver.max_iterations = 1;
  const SweepResult r = run_sweep(model, {Motion::Heave, 0, 20, 10, {}, {}, {}}, opt);
  ASSERT_FALSE(r.complete());
  EXPECT_THAT(r.failures[0].message(),
              ::testing::MatchesRegex("heave \\+10 mm: corner fl could not be assembled: .*worst at the .*"));
}

TEST(ThirdSpring, ItsRateStiffensHeaveByRateTimesTheRatioSquaredAndLeavesRollStiffnessAlone) {
  // U = k3 dL^2 / 2 with dL = -MR3 z in heave (z both wheels' travel): the axle's heave force is
  // k3 MR3^2 z, half on each wheel of the symmetric car; in roll dL = 0 to first order.
  const Model with = test::fsae_third_spring();
  ModelSpec spec = with.spec;
  for (Axle a : kAxles) spec.axle(a).third_spring.rate.reset();
  const Model without = build_model(spec);
  SweepOptions opt;
  opt.positions = true;
  const double h = 1e-3;
  const SweepResult r = run_sweep(with, {Motion::Heave, -h, h, h, {}, {}, {}}, opt);
  const SweepResult r0 = run_sweep(without, {Motion::Heave, -h, h, h, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete() && r0.complete());
  for (Axle a : kAxles) {
    const double k3 = *with.spec.axle(a).third_spring.rate;
    const std::string length = fmt::format("third_spring_length_{}", axle_name(a));
    const Corner l = corner_of(a, Side::Left);
    const double mr3 = -(test::value(r, 2, length) - test::value(r, 0, length)) / (wheel_travel(r, 2, l) - wheel_travel(r, 0, l));
    for (Corner c : {l, corner_of(a, Side::Right)}) {
      const std::string heave = fmt::format("wheel_rate_heave_{}", corner_name(c)), roll = fmt::format("wheel_rate_roll_{}", corner_name(c));
      EXPECT_NEAR(test::value(r, 1, heave) - test::value(r0, 1, heave), k3 * mr3 * mr3 / 2, 1e-5) << corner_name(c);
      EXPECT_NEAR(test::value(r, 1, roll) - test::value(r0, 1, roll), 0.0, 1e-9) << corner_name(c);
    }
    const std::string stiffness = fmt::format("roll_stiffness_{}", axle_name(a));
    EXPECT_NEAR(test::value(r, 1, stiffness), test::value(r0, 1, stiffness), 1e-9) << axle_name(a);
    EXPECT_GT(k3 * mr3 * mr3 / 2, 5.0);
  }
}

// The FSAE car with T-bars and a third spring on the front T: from TBAR_3rdPnt on the shaft,
// 60 mm ahead of the pivot axis (y through (x -100, z 480)), straight up to CHAS_3rdPnt
// (x -40, z 600), rate 50 N/mm.
Model fsae_tbar_third_spring(std::optional<double> rate = 50.0) {
  ModelSpec spec = test::fsae_tbar().spec;
  ThirdSpringSpec& t = spec.axle(Axle::Front).third_spring;
  t.present = true;
  t.on = ThirdSpring::TBar;
  t.rate = rate;
  t.tbar_points = {Vec3(-40, 0, 480), Vec3(-40, 0, 600)};
  return build_model(spec);
}

TEST(ThirdSpring, OnTheTBarItsLengthIsTheHandValueOfTheTurnedShaft) {
  // The T turns about +y by its heave angle h (tbar_heave_angle), right-handed: the shaft's end
  // 60 mm ahead of the axis goes to (60 cos h, -60 sin h) in (x, z) from the pivot, and the
  // chassis end is (60, 120) from it: L = hypot(60 cos h - 60, -60 sin h - 120).
  const Model model = fsae_tbar_third_spring();
  for (Motion m : {Motion::Heave, Motion::Roll}) {
    const SweepResult r = m == Motion::Heave ? run_sweep(model, {Motion::Heave, -30, 30, 5, {}, {}, {}})
                                             : run_sweep(model, {Motion::Roll, -2, 2, 0.5, {}, {}, {}});
    ASSERT_TRUE(r.complete()) << r.failures[0].message();
    for (std::size_t i = 0; i < r.rows; ++i) {
      const double h = rad(test::value(r, i, "tbar_heave_angle_front"));
      const double length = std::hypot(60 * std::cos(h) - 60, -60 * std::sin(h) - 120);
      EXPECT_NEAR(test::value(r, i, "third_spring_length_front"), length, 1e-9) << motion_name(m) << " " << r.at(i, 0);
      EXPECT_NEAR(test::value(r, i, "third_spring_travel_front"), 120 - length, 1e-9) << motion_name(m) << " " << r.at(i, 0);
    }
    if (m == Motion::Heave) { EXPECT_GT(std::abs(test::value(r, 0, "third_spring_travel_front")), 0.5); }  // it does move
  }
}

TEST(ThirdSpring, OnTheTBarItsRatioIsTheCentralDifferenceAndItsRateStiffensHeaveOnly) {
  const Model with = fsae_tbar_third_spring(), without = fsae_tbar_third_spring(std::nullopt);
  SweepOptions opt;
  opt.positions = true;
  const double h = 1e-3;
  const SweepResult r = run_sweep(with, {Motion::Heave, -h, h, h, {}, {}, {}}, opt);
  const SweepResult r0 = run_sweep(without, {Motion::Heave, -h, h, h, {}, {}, {}}, opt);
  const SweepResult roll = run_sweep(with, {Motion::Roll, -h, h, h, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete() && r0.complete() && roll.complete());
  const Corner l = Corner::FL;
  const double travel = wheel_travel(r, 2, l) - wheel_travel(r, 0, l);
  const double mr3 = -(test::value(r, 2, "third_spring_length_front") - test::value(r, 0, "third_spring_length_front")) / travel;
  EXPECT_NEAR(test::value(r, 1, "third_spring_motion_ratio_front"), mr3, 1e-6);
  EXPECT_GT(std::abs(mr3), 0.01);
  for (Corner c : {Corner::FL, Corner::FR}) {
    const std::string heave = fmt::format("wheel_rate_heave_{}", corner_name(c)), rate = fmt::format("wheel_rate_roll_{}", corner_name(c));
    EXPECT_NEAR(test::value(r, 1, heave) - test::value(r0, 1, heave), 50 * mr3 * mr3 / 2, 1e-5) << corner_name(c);
    EXPECT_NEAR(test::value(r, 1, rate) - test::value(r0, 1, rate), 0.0, 1e-9) << corner_name(c);
  }
  // In roll of the symmetric car the T does not turn to first order: the spring keeps its length.
  const double roll_travel = wheel_travel(roll, 2, l) - wheel_travel(roll, 0, l);
  EXPECT_NEAR((test::value(roll, 2, "third_spring_length_front") - test::value(roll, 0, "third_spring_length_front")) / roll_travel,
              0.0, 1e-8);
}

TEST(SeparateSpring, ASpringOnTheLowerArmAndTheDamperOnTheUprightByHand) {
  // The planar double wishbone's front with its spring apart on the lower arm: LOWA_SprPnt
  // (y 500, z 150) is 300 mm out along the arm from its pivot axis (y 200, z 150), CHAS_SprPnt
  // at (y 450, z 520); in the front view about the pivot the spring runs from
  // 300 (cos a, sin a) to (250, 370), a the arm's angle, so L = |300 (cos a, sin a) - (250, 370)|.
  // The coil-over points stay as the damper, NSMA_AttPnt (upright) to CHAS_AttPnt.
  ModelSpec spec = test::Planar{}.spec();
  AxleSpec& front = spec.axle(Axle::Front);
  front.actuation.spring_on = Mount::LowerArm;
  at(front.left, "LOWA_SprPnt") = {0, 500, 150};
  at(front.left, "CHAS_SprPnt") = {0, 450, 520};
  const Model model = build_model(spec);
  SweepOptions opt;
  opt.positions = true;
  const SweepResult r = run_sweep(model, {Motion::Heave, -40, 40, 10, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete()) << r.failures[0].message();
  for (std::size_t i = 0; i < r.rows; ++i) {
    const double a = lower_arm_angle(test::position(r, i, P::UPRI_LowPnt, Corner::FL),
                                     test::position(r, i, P::CHAS_LowFor, Corner::FL), body_frame(r, i, Axle::Front));
    const double length = std::hypot(300 * std::cos(a) - 250, 300 * std::sin(a) - 370);
    const double damper = (test::position(r, i, P::NSMA_AttPnt, Corner::FL) - test::position(r, i, P::CHAS_AttPnt, Corner::FL)).norm();
    for (const char* c : {"fl", "fr"}) {
      EXPECT_NEAR(test::value(r, i, fmt::format("coilover_length_{}", c)), length, 1e-9) << c << " heave " << r.at(i, 0);
      EXPECT_NEAR(test::value(r, i, fmt::format("damper_length_{}", c)), damper, 1e-9) << c << " heave " << r.at(i, 0);
    }
  }
  EXPECT_FALSE(r.layout.find("damper_length_rl"));  // the rear keeps its coil-over, one element
  // Each element's motion ratio is its shortening over the wheel's travel, by central differences.
  const double h = 1e-3;
  for (double at : {-30.0, 0.0, 25.0}) {
    const SweepResult d = run_sweep(model, {Motion::Heave, at - h, at + h, h, {}, {}, {}}, opt);
    ASSERT_TRUE(d.complete() && d.rows == 3);
    for (Corner c : {Corner::FL, Corner::FR}) {
      const double travel = wheel_travel(d, 2, c) - wheel_travel(d, 0, c);
      for (auto [ratio, length] : {std::pair{"motion_ratio", "coilover_length"}, {"damper_motion_ratio", "damper_length"}}) {
        const auto col = [&](const char* name, std::size_t row) { return test::value(d, row, fmt::format("{}_{}", name, corner_name(c))); };
        EXPECT_NEAR(col(ratio, 1), -(col(length, 2) - col(length, 0)) / travel, 1e-6) << ratio << " " << corner_name(c) << " " << at;
      }
    }
  }
}

}  // namespace
}  // namespace hardpoint
