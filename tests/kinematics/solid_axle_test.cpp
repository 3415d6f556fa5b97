// The solid axle (kinematics/solid_axle.cpp): a parallel four-link translates in heave and its
// Panhard rod shifts it by r(1 - cos theta); a Watt's linkage's pivot keeps to its near-straight
// line; links keep their lengths; mirror symmetry; the Jacobian against central differences; the
// rates against solved poses; geometry that binds, that is not located or that cannot assemble.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "io/model_file.hpp"
#include "kinematics/solid_axle.hpp"
#include "kinematics/solid_axle_forces.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint {
namespace {

using A = AxlePoint;

// A truck-like rear axle (mm): wheels 800 mm from the centreline, radius 400; four trailing links
// of length 500 along x (chassis ends ahead), lower at z 300, y 500; upper at z 550, y 400.
constexpr double kL = 500, kPanZ = 450, kPanR = 1200;
SolidAxleSpec parallel_four_link(LateralLocator lateral = LateralLocator::Panhard, double incline_deg = 0) {
  SolidAxleSpec s;
  s.lateral = lateral;
  s.wheel.half_track = 800;
  s.wheel.tire_diameter = 800;
  s.wheel.rim_diameter = 500;
  s.wheel.tire_width = 250;
  s.wheel.longitudinal_offset = -3000;
  const Vec3 link = kL * Vec3(std::cos(rad(incline_deg)), 0, std::sin(rad(incline_deg)));
  const Vec3 x0(-3000, 0, 0);
  s.set(A::AXLE_LowLnk, x0 + Vec3(0, 500, 300));
  s.set(A::CHAS_LowLnk, x0 + Vec3(0, 500, 300) + link);
  s.set(A::AXLE_UppLnk, x0 + Vec3(0, 400, 550));
  s.set(A::CHAS_UppLnk, x0 + Vec3(0, 400, 550) + link);
  s.set(A::AXLE_SprPnt, x0 + Vec3(0, 600, 450));
  s.set(A::CHAS_SprPnt, x0 + Vec3(20, 580, 750));
  if (lateral == LateralLocator::Panhard) {
    // Horizontal, across the car: its chassis end on the left.
    s.set(A::AXLE_PanPnt, x0 + Vec3(100, -kPanR / 2, kPanZ));
    s.set(A::CHAS_PanPnt, x0 + Vec3(100, kPanR / 2, kPanZ));
  }
  if (lateral == LateralLocator::Watt) {
    // A vertical centre bar of half-length b on the axle, links of length a to either side.
    s.set(A::AXLE_WatPiv, x0 + Vec3(100, 0, 450));
    s.set(A::WATT_UppPnt, x0 + Vec3(100, 0, 550));
    s.set(A::WATT_LowPnt, x0 + Vec3(100, 0, 350));
    s.set(A::CHAS_WatUpp, x0 + Vec3(100, -500, 550));
    s.set(A::CHAS_WatLow, x0 + Vec3(100, 500, 350));
  }
  return s;
}

// Angled in plan view (Chrono's SolidAxle in mm, shifted): the links locate the axle across too.
SolidAxleSpec angled_four_link() {
  SolidAxleSpec s = parallel_four_link(LateralLocator::None);
  const Vec3 x0(-3000, 0, 0);
  s.set(A::AXLE_LowLnk, x0 + Vec3(10, 600, 325));
  s.set(A::CHAS_LowLnk, x0 + Vec3(450, 350, 355));
  s.set(A::AXLE_UppLnk, x0 + Vec3(-55, 475, 550));
  s.set(A::CHAS_UppLnk, x0 + Vec3(355, 500, 550));
  return s;
}

// Two lower links, one upper link off the centreline, a Panhard rod.
SolidAxleSpec three_link() {
  SolidAxleSpec s = parallel_four_link(LateralLocator::Panhard);
  s.links = AxleLinks::ThreeLink;
  const Vec3 x0(-3000, 0, 0);
  s.set(A::AXLE_UppLnk, x0 + Vec3(0, 150, 600));
  s.set(A::CHAS_UppLnk, x0 + Vec3(450, 100, 650));
  return s;
}

// A three-link, its upper link on the centreline along x, with a Watt's linkage.
SolidAxleSpec three_link_watt() {
  SolidAxleSpec s = parallel_four_link(LateralLocator::Watt);
  s.links = AxleLinks::ThreeLink;
  const Vec3 x0(-3000, 0, 0);
  s.set(A::AXLE_UppLnk, x0 + Vec3(0, 0, 550));
  s.set(A::CHAS_UppLnk, x0 + Vec3(kL, 0, 550));
  return s;
}

// The ground as the body sees it after heave (mm, body up) and roll (deg, ISO: right side down)
// about the x axis on the ground (motion.hpp's default roll axis).
struct Step {
  BodyPose body;
  CornerInput in;
};
Step at(double heave, double roll_deg) {
  MotionAxes axes;
  MotionState s;
  s[Motion::Heave] = heave;
  s[Motion::Roll] = roll_deg;
  Step st{body_pose(s, axes), {}};
  st.in.ground_normal = st.body.rotation.row(2).transpose();
  st.in.ground_offset = -st.body.translation.z();
  return st;
}

// Solves outward from static in steps of `step` to `to` (heave or roll), calling check at each.
template <class Check>
void sweep(const SolidAxleModel& m, bool roll, double to, double step, const Check& check, const SolidAxleOptions& opt = {}) {
  Pose pose = solid_axle_static_pose(m);
  const int n = int(std::round(std::abs(to) / step));
  for (int k = 0; k <= n; ++k) {
    const double v = std::copysign(k * step, to);
    const Step st = roll ? at(0, v) : at(v, 0);
    const SolidAxleReport r = solve_solid_axle(m, st.in, pose, opt);
    ASSERT_TRUE(r.ok()) << v << ": " << solid_axle_problem(m, r, opt);
    check(v, st, pose, r);
  }
}

double length(const SolidAxleModel& m, const Pose& pose, const AxleLink& l) {
  const Side s = l.side.value_or(Side::Left);
  const bool bar = l.axle_end == A::WATT_UppPnt || l.axle_end == A::WATT_LowPnt;
  return (pose.body[bar ? 1 : 0].apply(m(l.axle_end, s)) - m(l.chassis_end, s)).norm();
}

// By hand: the four equal links along x keep the axle from turning, so it translates by
// (dx, dy, -h) against the body for the body up h; each link's axle end stays at kL from its
// chassis end, (kL - dx)^2 + dy^2 + h^2 = kL^2, and the Panhard rod's, across the car, at kPanR:
// (kPanR - dy)^2 + dx^2 + h^2 = kPanR^2, so dy = r (1 - cos theta), theta the rod's angle from
// its static direction. Two scalar equations, solved by fixed-point iteration.
std::pair<double, double> panhard_by_hand(double h) {
  double dx = 0, dy = 0;
  for (int i = 0; i < 100; ++i) {
    dx = kL - std::sqrt(kL * kL - h * h - dy * dy);
    const double cos_theta = std::sqrt(1 - (dx * dx + h * h) / (kPanR * kPanR));
    dy = kPanR * (1 - cos_theta);
  }
  return {dx, dy};
}

TEST(SolidAxle, ParallelFourLinkTranslatesInHeaveAndThePanhardRodShiftsItByR1MinusCosTheta) {
  const SolidAxleModel m = build_solid_axle(parallel_four_link(), Axle::Rear);
  EXPECT_EQ(m.redundant, 1);  // four parallel links hold three freedoms
  for (double to : {-80.0, 80.0})
    sweep(m, false, to, 10, [&](double h, const Step& st, const Pose& pose, const SolidAxleReport& r) {
      const RigidPose& axle = pose.body[0];
      EXPECT_LT(Eigen::AngleAxisd(axle.rotation).angle(), 1e-12) << h;
      const auto [dx, dy] = panhard_by_hand(h);
      EXPECT_NEAR(axle.translation.x(), dx, 1e-9) << h;
      EXPECT_NEAR(axle.translation.y(), dy, 1e-9) << h;
      EXPECT_NEAR(axle.translation.z(), -h, 1e-9) << h;
      EXPECT_EQ(r.bind, 0) << h;  // compatible in heave: the least squares leave no error
      const SolidAxleChannels c = solid_axle_channels(m, st.in, pose, st.body, r, 3000, {.cg_height = 600});
      EXPECT_NEAR(c.axle_lateral_shift, dy, 1e-9) << h;
      EXPECT_NEAR(c.pinion_angle, 0, 1e-9) << h;
      EXPECT_NEAR(c.wheel[0].wheel_travel, -h, 1e-9) << h;
    });
}

TEST(SolidAxle, RollAxisOfAPanhardAxleRunsThroughTheRodAndParallelLinksGiveNoRollSteer) {
  // By hand: links along x forbid every velocity along x at four points not on a line, so the
  // axle turns about an axis along x; the Panhard rod along y forbids its end's y velocity,
  // -omega_x (z_rod - z_axis), so the axis is at the rod's height. Both wheels on the ground:
  // no pinion change in heave, and anti-squat from a contact-patch path normal to links inclined
  // at beta: drive * wheelbase / cg height * tan(beta) * 100.
  const SolidAxleModel m = build_solid_axle(parallel_four_link(), Axle::Rear);
  const Step st = at(0, 0);
  Pose pose = solid_axle_static_pose(m);
  const SolidAxleReport r = solve_solid_axle(m, st.in, pose);
  ASSERT_TRUE(r.ok());
  const VehicleSpec vehicle{.cg_height = 600, .drive_front_fraction = 0};
  const SolidAxleChannels c = solid_axle_channels(m, st.in, pose, st.body, r, 3000, vehicle);
  EXPECT_NEAR(c.roll_axis_z, kPanZ, 1e-6);
  EXPECT_NEAR(c.axle_roll_steer, 0, 1e-12);
  EXPECT_NEAR(c.anti_squat, 0, 1e-9);
  EXPECT_NEAR(c.track, 1600, 1e-9);
  const double beta = 10;
  const SolidAxleModel inclined = build_solid_axle(parallel_four_link(LateralLocator::Panhard, beta), Axle::Rear);
  Pose p2 = solid_axle_static_pose(inclined);
  const SolidAxleReport r2 = solve_solid_axle(inclined, st.in, p2);
  ASSERT_TRUE(r2.ok());
  EXPECT_NEAR(solid_axle_channels(inclined, st.in, p2, st.body, r2, 3000, vehicle).anti_squat,
              3000.0 / 600 * std::tan(rad(beta)) * 100, 1e-6);
}

TEST(SolidAxle, AThreeLinkWithAWattsLinkageRollsAboutTheWattsPivot) {
  // By hand: its three links along x forbid every velocity along x at three points not on a
  // line, so it turns about an axis along x; the Watt's links, level and either side of the bar,
  // leave the pivot no lateral velocity at static, so the axis runs through the pivot, at its
  // height; the links being level, no roll steer. Its links keep their lengths (not redundant).
  const SolidAxleModel m = build_solid_axle(three_link_watt(), Axle::Rear);
  EXPECT_EQ(m.redundant, 0);
  const Step st = at(0, 0);
  Pose pose = solid_axle_static_pose(m);
  const SolidAxleReport r = solve_solid_axle(m, st.in, pose);
  ASSERT_TRUE(r.ok());
  const SolidAxleChannels c = solid_axle_channels(m, st.in, pose, st.body, r, 3000, {.cg_height = 600});
  EXPECT_NEAR(c.roll_axis_z, m(A::AXLE_WatPiv, Side::Left).z(), 1e-6);
  EXPECT_NEAR(c.axle_roll_steer, 0, 1e-12);
  const Pose rest = solid_axle_static_pose(m);
  for (const auto& [roll, to, step] : {std::tuple{false, 80.0, 10.0}, {false, -80.0, 10.0}, {true, 3.0, 0.5}, {true, -3.0, 0.5}})
    sweep(m, roll, to, step, [&](double v, const Step&, const Pose& p, const SolidAxleReport& rep) {
      EXPECT_EQ(rep.bind, 0) << v;
      for (const AxleLink& l : m.links) EXPECT_NEAR(length(m, p, l), length(m, rest, l), 1e-9) << v << " " << l.label();
    });
}

TEST(SolidAxle, WattsLinkagePivotKeepsToItsNearStraightLine) {
  // By hand (Watt's linkage: centre bar of half-length b turning theta on the axle, links of
  // length a to either side): with the axle translated by (dx, u, dz) the upper link's length
  // gives (u - b sin + a)^2 + (dz + c)^2 + dx^2 = a^2 and the lower's (u + b sin - a)^2 +
  // (dz - c)^2 + dx^2 = a^2, c = b (cos - 1). Their difference gives u = -dz c / (a - b sin),
  // their sum u^2 + (a - b sin)^2 + dz^2 + c^2 + dx^2 = a^2, a scalar equation in theta solved by
  // bisection; the trailing links' dx = kL - sqrt(kL^2 - dz^2 - u^2) as with the Panhard rod.
  const double a = 500, b = 100;
  auto by_hand = [&](double dz) {
    double dx = 0, u = 0, theta = 0;
    for (int outer = 0; outer < 50; ++outer) {
      auto lateral = [&](double t) { return -dz * b * (std::cos(t) - 1) / (a - b * std::sin(t)); };
      auto g = [&](double t) {
        const double c = b * (std::cos(t) - 1), s = a - b * std::sin(t), w = lateral(t);
        return w * w + s * s + dz * dz + c * c + dx * dx - a * a;
      };
      double lo = 0, hi = 0.5;  // g(0) > 0, g falls with theta
      for (int i = 0; i < 200; ++i) (g(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
      theta = 0.5 * (lo + hi);
      u = lateral(theta);
      dx = kL - std::sqrt(kL * kL - dz * dz - u * u);
    }
    return std::tuple{dx, u, theta};
  };
  const SolidAxleModel m = build_solid_axle(parallel_four_link(LateralLocator::Watt), Axle::Rear);
  double largest = 0;
  for (double to : {-80.0, 80.0})
    sweep(m, false, to, 10, [&](double h, const Step&, const Pose& pose, const SolidAxleReport&) {
      const auto [dx, u, theta] = by_hand(-h);
      const RigidPose& axle = pose.body[0];
      EXPECT_LT(Eigen::AngleAxisd(axle.rotation).angle(), 1e-12) << h;
      EXPECT_NEAR(axle.translation.x(), dx, 1e-9) << h;
      EXPECT_NEAR(axle.translation.y(), u, 1e-9) << h;
      EXPECT_NEAR(axle.translation.z(), -h, 1e-9) << h;
      // The bar turns on the axle by theta about x, one way or the other.
      EXPECT_NEAR(Eigen::AngleAxisd(axle.rotation.inverse() * pose.body[1].rotation).angle(), theta, 1e-9) << h;
      largest = std::max(largest, std::abs(u));
    });
  EXPECT_LT(largest, 0.5);  // near-straight: well under a millimetre over 160 mm of travel
}

TEST(SolidAxle, LinksKeepTheirLengthsAndTheWheelsTouchTheGroundOverEveryMotion) {
  for (const auto& [name, spec] : {std::pair{"angled four-link", angled_four_link()}, {"three-link", three_link()},
                                   {"Watt's", parallel_four_link(LateralLocator::Watt)}}) {
    const SolidAxleModel m = build_solid_axle(spec, Axle::Rear);
    const Pose rest = solid_axle_static_pose(m);
    for (const auto& [roll, to, step] : {std::tuple{false, 90.0, 10.0}, {false, -90.0, 10.0}, {true, 3.0, 0.5}, {true, -3.0, 0.5}})
      sweep(m, roll, to, step, [&](double v, const Step& st, const Pose& pose, const SolidAxleReport& r) {
        // Exactly where the links are not redundant; redundant ones (the Watt's linkage with
        // parallel links) bind in roll by at most what the solve reports.
        if (m.redundant == 0) { EXPECT_EQ(r.bind, 0) << name; }
        for (const AxleLink& l : m.links)
          EXPECT_NEAR(length(m, pose, l), length(m, rest, l), r.bind + 1e-9) << name << " " << v << " " << l.label();
        const SolidAxleChannels c = solid_axle_channels(m, st.in, pose, st.body, r, 3000, {.cg_height = 600});
        for (const SolidAxleWheel& w : c.wheel) EXPECT_TRUE(std::isfinite(w.motion_ratio)) << name;
        EXPECT_TRUE(std::isfinite(c.roll_axis_z) && std::isfinite(c.axle_roll_steer)) << name;
      });
  }
}

TEST(SolidAxle, MirrorSymmetricAxleGivesMirroredWheels) {
  // The angled four-link without a lateral locator is its own mirror image: in heave both wheels
  // read alike, and rolled by phi the left reads as the right rolled by -phi.
  const SolidAxleModel m = build_solid_axle(angled_four_link(), Axle::Rear);
  auto solve = [&](double heave, double roll) {
    Pose pose = solid_axle_static_pose(m);
    SolidAxleChannels out{};
    const int n = 8;
    for (int k = 1; k <= n; ++k) {
      const Step st = at(heave * k / n, roll * k / n);
      const SolidAxleReport r = solve_solid_axle(m, st.in, pose);
      EXPECT_TRUE(r.ok());
      out = solid_axle_channels(m, st.in, pose, st.body, r, 3000, {.cg_height = 600});
    }
    return out;
  };
  auto same = [](const SolidAxleWheel& l, const SolidAxleWheel& r, const std::string& what) {
    EXPECT_NEAR(l.camber, r.camber, 1e-9) << what;
    EXPECT_NEAR(l.toe, r.toe, 1e-9) << what;
    EXPECT_NEAR(l.wheel_centre_x, r.wheel_centre_x, 1e-9) << what;
    EXPECT_NEAR(l.wheel_centre_y, -r.wheel_centre_y, 1e-9) << what;
    EXPECT_NEAR(l.wheel_centre_z, r.wheel_centre_z, 1e-9) << what;
    EXPECT_NEAR(l.coilover_length, r.coilover_length, 1e-9) << what;
    EXPECT_NEAR(l.motion_ratio, r.motion_ratio, 1e-9) << what;
  };
  const SolidAxleChannels h = solve(-60, 0);
  same(h.wheel[0], h.wheel[1], "heave");
  EXPECT_NEAR(h.axle_lateral_shift, 0, 1e-9);
  const SolidAxleChannels plus = solve(0, 2), minus = solve(0, -2);
  same(plus.wheel[0], minus.wheel[1], "roll");
  EXPECT_NEAR(plus.axle_roll_steer, minus.axle_roll_steer, 1e-9);
  EXPECT_NEAR(plus.axle_roll, -minus.axle_roll, 1e-9);
  EXPECT_GT(std::abs(plus.axle_roll), 1);  // the body rolled 2 deg over the axle on the ground
}

TEST(SolidAxle, JacobianMatchesCentralDifferences) {
  // Every row kind the axle has (links, a link to the Watt's bar, the bar's pivot, both wheels on
  // the ground), at a pose off the assembled one.
  const SolidAxleModel m = build_solid_axle(parallel_four_link(LateralLocator::Watt), Axle::Rear);
  Pose pose = solid_axle_static_pose(m);
  VecN kick = VecN::Zero(m.linkage.unknowns());
  for (int i = 0; i < kick.size(); ++i) kick[i] = (i % 6 < 3 ? 0.01 : 3.0) * std::sin(1.0 + i);
  pose = perturbed(m.linkage, pose, kick);
  const Step st = at(20, 1);
  VecN f;
  MatN j;
  solid_axle_residual(m, st.in, pose, f, &j);
  const double h = 1e-6;
  for (int k = 0; k < m.linkage.unknowns(); ++k) {
    VecN d = VecN::Zero(m.linkage.unknowns());
    d[k] = h;
    VecN fp, fm;
    solid_axle_residual(m, st.in, perturbed(m.linkage, pose, d), fp, nullptr);
    solid_axle_residual(m, st.in, perturbed(m.linkage, pose, VecN(-d)), fm, nullptr);
    const VecN numeric = (fp - fm) / (2 * h);
    for (int row = 0; row < m.linkage.rows; ++row)
      EXPECT_NEAR(j(row, k), numeric[row], 1e-6 * std::max(1.0, std::abs(numeric[row]))) << "row " << row << " col " << k;
  }
}

TEST(SolidAxle, RatesMatchSolvedPosesApart) {
  // Both wheels' rates together are the pose's derivative by the ground's rise under both: the
  // central difference of two solved poses 0.01 mm apart.
  const SolidAxleModel m = build_solid_axle(three_link(), Axle::Rear);
  const Step st = at(-30, 0);
  Pose pose = solid_axle_static_pose(m);
  ASSERT_TRUE(solve_solid_axle(m, st.in, pose).ok());
  const std::array<VecN, 2> rate = solid_axle_rates(m, st.in, pose);
  const VecN both = rate[0] + rate[1];
  const double d = 0.01;
  Vec3 moved[2];
  for (int sign : {1, -1}) {
    CornerInput in = st.in;
    in.ground_offset += sign * d;
    Pose p = pose;
    ASSERT_TRUE(solve_solid_axle(m, in, p).ok());
    moved[sign > 0 ? 0 : 1] = p.body[0].apply(m.wheel_centre[1]);
  }
  const Vec3 numeric = (moved[0] - moved[1]) / (2 * d);
  const Vec3 wc = pose.body[0].apply(m.wheel_centre[1]), centre = pose.body[0].apply(m.centre);
  const Vec3 analytic = both.head<3>().cross(wc - centre) + both.segment<3>(3);
  EXPECT_LT((analytic - numeric).norm(), 1e-7) << analytic.transpose() << " vs " << numeric.transpose();
}

TEST(SolidAxle, RedundantLinksThatBindAreReportedWithTheLinkAndHowMuch) {
  // The parallel four-link with a Panhard rod binds slightly in roll (the Panhard's lateral
  // shift differs at the upper and lower links); allowed no bind at all, the step fails naming
  // the link; with the default allowance it is solved and the bind reported.
  const SolidAxleModel m = build_solid_axle(parallel_four_link(), Axle::Rear);
  const Step st = at(0, 3);
  Pose loose = solid_axle_static_pose(m);
  for (int k = 1; k <= 6; ++k) ASSERT_TRUE(solve_solid_axle(m, at(0, 0.5 * k).in, loose).ok()) << k;
  const SolidAxleReport ok = solve_solid_axle(m, st.in, loose);
  EXPECT_GT(ok.bind, 1e-6);
  EXPECT_LT(ok.bind, SolidAxleOptions{}.max_bind);
  SolidAxleOptions strict;
  strict.max_bind = 0;
  Pose pose = loose;
  const SolidAxleReport r = solve_solid_axle(m, st.in, pose, strict);
  EXPECT_FALSE(r.ok());
  const std::string message = solid_axle_problem(m, r, strict);
  EXPECT_NE(message.find("the links bind by"), std::string::npos) << message;
  EXPECT_NE(message.find("link AXLE_"), std::string::npos) << message;
}

TEST(SolidAxle, BadGeometryIsRefusedSayingWhy) {
  auto error = [](const SolidAxleSpec& s) {
    try {
      build_solid_axle(s, Axle::Rear);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SolidAxleSpec missing = parallel_four_link();
  missing.point[std::size_t(A::CHAS_PanPnt)].reset();
  EXPECT_EQ(error(missing).rfind("rear axle (four_link solid axle with a Panhard rod): CHAS_PanPnt is missing", 0), 0u)
      << error(missing);
  SolidAxleSpec extra = parallel_four_link();
  extra.set(A::AXLE_WatPiv, Vec3(-3000, 0, 450));
  EXPECT_NE(error(extra).find("AXLE_WatPiv is not a point of this axle"), std::string::npos) << error(extra);
  // Upper links inclined against the lower ones with a Panhard rod: one freedom left.
  SolidAxleSpec binds = parallel_four_link();
  binds.set(A::CHAS_UppLnk, *binds.point[std::size_t(A::AXLE_UppLnk)] + Vec3(480, 0, 140));
  EXPECT_NE(error(binds).find("leave the axle 1 degree of freedom"), std::string::npos) << error(binds);
  EXPECT_NE(error(parallel_four_link(LateralLocator::None)).find("not located"), std::string::npos);
  SolidAxleSpec coincide = parallel_four_link();
  coincide.set(A::CHAS_PanPnt, *coincide.point[std::size_t(A::AXLE_PanPnt)]);
  EXPECT_NE(error(coincide).find("panhard_rod AXLE_PanPnt-CHAS_PanPnt's ends coincide"), std::string::npos) << error(coincide);
  // Links that cannot follow: 450 mm of rebound on 500 mm links rotated further than the solver's
  // branch allows in one step is asked in one go: it fails, naming the link furthest off.
  const SolidAxleModel m = build_solid_axle(three_link(), Axle::Rear);
  Pose pose = solid_axle_static_pose(m);
  const SolidAxleReport r = solve_solid_axle(m, at(700, 0).in, pose);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(solid_axle_problem(m, r, {}).find("could not be assembled"), std::string::npos) << solid_axle_problem(m, r, {});
}

TEST(SolidAxle, TruckExampleGoesThroughEveryMotionWithItsOwnChannelsOnly) {
  const std::string file = std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml";
  const Model model = io::load_model(file);
  ASSERT_TRUE(model.solid_axle(Axle::Rear));
  const SolidAxleModel& axle = *model.solid_axle(Axle::Rear);
  EXPECT_EQ(axle.redundant, 1);  // four links parallel in side view and a Panhard rod
  const SweepSpec motions[] = {
      {Motion::Heave, -80, 80, 10, {}, {}, {}},
      {Motion::Roll, -3, 3, 0.5, {}, {}, {}},
      {Motion::Pitch, -2, 2, 0.5, {}, {}, {}},
      {Motion::Steer, -270, 270, 30, {}, {}, {}},
      {Motion::Roll, -3, 3, 1, MotionState{{-40, 0, 0, 90}}, {}, {}},
  };
  for (const SweepSpec& spec : motions) {
    const std::string what = fmt::format("{} from {}", motion_name(spec.swept), spec.from);
    const SweepResult r = run_sweep(model, spec);
    ASSERT_TRUE(r.complete()) << what << ": " << r.failures[0].message();
    ASSERT_EQ(r.rows, spec.count()) << what;
    for (const char* present : {"camber_rl", "toe_rr", "wheel_travel_rl", "motion_ratio_rr", "wheel_rate_heave_rl",
                                "track_rear", "axle_roll_steer_rear", "axle_lateral_shift_rear", "pinion_angle_rear",
                                "roll_axis_z_rear", "axle_anti_squat_rear", "link_bind_rear", "caster_fl", "track_front"})
      EXPECT_TRUE(r.layout.find(present)) << present;
    for (const char* absent : {"caster_rl", "kpi_rr", "scrub_radius_rl", "roll_centre_z_rear", "anti_squat_rl",
                               "wheel_travel_fl", "link_bind_front", "wheelbase_left"})
      EXPECT_FALSE(r.layout.find(absent)) << absent;
    for (std::size_t i = 0; i < r.rows; ++i)
      for (std::size_t c = 0; c < r.layout.columns.size(); ++c)
        ASSERT_TRUE(std::isfinite(r.at(i, c))) << what << " row " << i << " " << r.layout.columns[c];
    // The links bind a little in roll, well inside what is allowed.
    const std::size_t bind = *r.layout.find("link_bind_rear");
    for (std::size_t i = 0; i < r.rows; ++i) EXPECT_LE(r.at(i, bind), SweepOptions{}.solid_axle.max_bind) << what;
  }
  // In heave the truck's axle rises against the body as the body comes down, both wheels alike.
  const SweepResult h = run_sweep(model, {Motion::Heave, -50, 50, 50, {}, {}, {}});
  const std::size_t travel = *h.layout.find("wheel_travel_rl"), right = *h.layout.find("wheel_travel_rr");
  EXPECT_NEAR(h.at(0, travel), 50, 1e-6);
  EXPECT_NEAR(h.at(0, right), 50, 1e-6);
}

TEST(SolidAxle, ModelFileRefusesCornerPointsAndReadsBackWhatItWrites) {
  const std::string file = std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml";
  const ModelSpec spec = io::read_model_spec(file);
  // Written and read again: the same axle.
  const ModelSpec again = io::read_model_text(io::model_text(spec), "again");
  ASSERT_TRUE(again.axle(Axle::Rear).solid_axle);
  const SolidAxleSpec &a = *spec.axle(Axle::Rear).solid_axle, &b = *again.axle(Axle::Rear).solid_axle;
  EXPECT_EQ(a.links, b.links);
  EXPECT_EQ(a.lateral, b.lateral);
  for (std::size_t i = 0; i < kAxlePointCount; ++i) EXPECT_EQ(a.point[i], b.point[i]) << i;
  EXPECT_EQ(a.spring_rate, b.spring_rate);
  std::string text = io::model_text(spec);
  const std::size_t at = text.find("AXLE_LowLnk");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("AXLE_LowLnk").size(), "UPRI_LowPnt");
  try {
    io::read_model_text(text, "corner points");
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("rear.hardpoints: UPRI_LowPnt is a corner's point; a solid axle is one body"),
              std::string::npos)
        << e.what();
  }
}

// ---- Member forces (kinematics/solid_axle_forces.hpp) ----

// For statics by hand: the lateral locator in the vertical plane of the wheel centres (so it turns
// nothing about z) and the springs vertical above AXLE_SprPnt.
SolidAxleSpec for_statics(SolidAxleSpec s) {
  const Vec3 x0(-3000, 0, 0);
  s.set(A::CHAS_SprPnt, *s.point[std::size_t(A::AXLE_SprPnt)] + Vec3(0, 0, 300));
  for (std::size_t i = std::size_t(A::CHAS_PanPnt); i < kAxlePointCount; ++i)
    if (s.point[i]) s.point[i]->x() = x0.x();
  return s;
}

struct Solved {
  Step st;
  Pose pose;
};
Solved solved_at(const SolidAxleModel& m, double heave, double roll) {
  Solved out{at(heave, roll), solid_axle_static_pose(m)};
  for (int k = 1; k <= 4; ++k) {  // outward from static, as a sweep
    const Step st = at(heave * k / 4, roll * k / 4);
    EXPECT_TRUE(solve_solid_axle(m, st.in, out.pose).ok());
  }
  return out;
}

WheelLoad load(const Vec3& force, const Vec3& moment = Vec3::Zero(), const Vec3& centre = Vec3::Zero()) {
  WheelLoad w;
  w.force = force, w.moment = moment, w.centre_force = centre;
  return w;
}

double force_of(const SolidAxleForces& f, std::string_view name, std::string_view where) {
  const AxleMemberForce* m = f.member(name, where);
  EXPECT_NE(m, nullptr) << name << " " << where;
  return m ? m->force : NAN;
}

TEST(SolidAxleForces, ALateralLoadGoesToThePanhardRodOrTheWattsLinkageAndItsRollMomentToTheSprings) {
  // By hand, for Fy on each contact patch (z = 0): the links along x carry nothing across, so
  // the lateral locator takes 2 Fy: the Panhard rod (its axle end on the right, e = -y from its
  // chassis end) a tension -2 Fy; the Watt's bar, held at its pivot, balances its links about x,
  // 100 t_u + 100 t_l = 0, so t_u = Fy (its chassis end on the right), t_l = -Fy, and its pivot
  // pushes the axle by -2 Fy along y. That force at the locator's height h rolls the axle by
  // 2 Fy h, which the vertical springs at y = +-600 hold as a couple: T_left = -Fy h / 600 =
  // -T_right. Nothing along x or about z: the trailing links carry nothing.
  const double fy = 2500;
  for (const SolidAxleSpec& spec : {parallel_four_link(LateralLocator::Panhard), parallel_four_link(LateralLocator::Watt),
                                    three_link_watt()}) {
    const LateralLocator lateral = spec.lateral;
    const SolidAxleModel m = build_solid_axle(for_statics(spec), Axle::Rear);
    const Solved s = solved_at(m, 0, 0);
    const SolidAxleForces f = solid_axle_forces(m, s.st.in, s.pose, s.st.body, {load({0, fy, 0}), load({0, fy, 0})});
    ASSERT_TRUE(f.problem.empty()) << f.problem;
    const bool panhard = lateral == LateralLocator::Panhard;
    const double h = m(panhard ? A::AXLE_PanPnt : A::AXLE_WatPiv, Side::Left).z(), y = m(A::AXLE_SprPnt, Side::Left).y();
    const std::string what = axle_layout_name(spec.links, lateral);
    if (panhard) {
      EXPECT_NEAR(force_of(f, "panhard_rod", "rear"), -2 * fy, 1e-6) << what;
    } else {
      EXPECT_NEAR(force_of(f, "watt_upper_link", "rear"), fy, 1e-6) << what;
      EXPECT_NEAR(force_of(f, "watt_lower_link", "rear"), -fy, 1e-6) << what;
      EXPECT_LT((f.watt_pivot - Vec3(0, -2 * fy, 0)).norm(), 1e-6) << what;
    }
    EXPECT_NEAR(force_of(f, "spring", "rl"), -fy * h / y, 1e-6) << what;
    EXPECT_NEAR(force_of(f, "spring", "rr"), fy * h / y, 1e-6) << what;
    for (std::size_t k = 0; k < m.links.count; ++k)
      if (m.links.item[k].name == "lower_link" || m.links.item[k].name == "upper_link")
        EXPECT_NEAR(f.members.item[k].force, 0, 1e-6) << what << " " << m.links.item[k].label();
    for (double u : f.unbalanced) EXPECT_NEAR(u, 0, 1e-6) << what;
  }
}

TEST(SolidAxleForces, AVerticalSymmetricLoadIsCarriedByTheSpringsThroughTheirMotionRatio) {
  // By hand: the parallel four-link translates in heave, so per mm of both wheels' rise the spring
  // from AXLE_SprPnt to CHAS_SprPnt = AXLE_SprPnt + d, d = (20, -20, 300) (mirrored on the right),
  // shortens by 300 / |d| (its motion ratio): 2 Fz = 2 T (-300 / |d|)... so T = -Fz |d| / 300.
  // Its sideways parts cancel across the car (the Panhard rod carries nothing) and its parts
  // along x, -T (-20 / |d|) each, are the links': the sum of their tensions (each pulling the axle
  // along +x) is -40 T / |d|.
  const SolidAxleModel m = build_solid_axle(parallel_four_link(), Axle::Rear);
  const Solved s = solved_at(m, 0, 0);
  const double fz = 6000, d = std::sqrt(20.0 * 20 + 20 * 20 + 300 * 300), t = -fz * d / 300;
  const SolidAxleForces f = solid_axle_forces(m, s.st.in, s.pose, s.st.body, {load({0, 0, fz}), load({0, 0, fz})});
  ASSERT_TRUE(f.problem.empty()) << f.problem;
  EXPECT_NEAR(force_of(f, "spring", "rl"), t, 1e-6);
  EXPECT_NEAR(force_of(f, "spring", "rr"), t, 1e-6);
  EXPECT_NEAR(force_of(f, "panhard_rod", "rear"), 0, 1e-6);
  double links = 0;
  for (std::string_view link : {"lower_link", "upper_link"})
    for (std::string_view where : {"rl", "rr"}) links += force_of(f, link, where);
  EXPECT_NEAR(links, -40 * t / d, 1e-6);
}

// The work of the wheels' loads and the members' (their forces times their length changes) over
// a small rigid motion delta of the axle (the Watt's bar moving with it), central differences
// of positions and lengths: no Jacobian.
void expect_virtual_work(const SolidAxleModel& m, const Solved& s, const std::array<WheelLoad, 2>& loads,
                         const std::string& what) {
  const SolidAxleForces f = solid_axle_forces(m, s.st.in, s.pose, s.st.body, loads);
  ASSERT_TRUE(f.problem.empty()) << what << f.problem;
  const Linkage& l = m.linkage;
  VecN delta = VecN::Zero(l.unknowns());
  for (int i = 0; i < 6; ++i) delta[i] = (i < 3 ? 1e-4 : 0.1) * std::sin(2.0 + 3 * i);
  if (l.bodies == 2) {  // the bar with the axle: the same turn, its reference carried along
    const Vec3 w = delta.head<3>(), arm = s.pose.body[1].apply(l.reference[1]) - s.pose.body[0].apply(l.reference[0]);
    delta.segment<3>(6) = w;
    delta.segment<3>(9) = delta.segment<3>(3) + w.cross(arm);
  }
  const double eps = 1e-3;
  const Pose plus = perturbed(l, s.pose, VecN(eps * delta)), minus = perturbed(l, s.pose, VecN(-eps * delta));
  const Eigen::Matrix3d to_body = s.st.body.rotation.transpose();
  const RigidPose& axle = s.pose.body[0];
  auto moved = [&](const Vec3& now) {  // the axle's material point at `now`: where +eps and -eps put it
    const Vec3 x = axle.rotation.inverse() * (now - axle.translation);
    return Vec3(plus.body[0].apply(x) - minus.body[0].apply(x));
  };
  const Vec3 turn = 2 * eps * delta.head<3>();
  double external = 0;
  for (Side side : {Side::Left, Side::Right}) {
    const std::size_t i = std::size_t(side);
    const Vec3 centre = axle.apply(m.wheel_centre[i]), axis = axle.rotation * m.spin_axis[i];
    const Vec3& n = s.st.in.ground_normal;
    const Vec3 patch = centre - m.wheel_radius * (n - n.dot(axis) * axis).normalized();
    external += (to_body * loads[i].force).dot(moved(patch)) + 1000 * (to_body * loads[i].moment).dot(turn) +
                (to_body * loads[i].centre_force).dot(moved(centre));
  }
  double internal = 0;
  for (std::size_t k = 0; k < m.links.count; ++k)
    internal += f.members.item[k].force * (length(m, plus, m.links.item[k]) - length(m, minus, m.links.item[k]));
  for (Side side : {Side::Left, Side::Right}) {
    auto spring = [&](const Pose& p) { return (p.body[0].apply(m(A::AXLE_SprPnt, side)) - m(A::CHAS_SprPnt, side)).norm(); };
    internal += f.members.item[m.links.count + std::size_t(side)].force * (spring(plus) - spring(minus));
  }
  EXPECT_NEAR(internal, external, 1e-6 * std::abs(external)) << what;
  for (double u : f.unbalanced) EXPECT_NEAR(u, 0, 1e-9 * 10000) << what;
}

TEST(SolidAxleForces, VirtualWorkOfTheLoadsEqualsTheMembersForcesTimesTheirLengthChanges) {
  const std::array<WheelLoad, 2> loads{load({-1800, 2300, 5200}, {120, -60, 90}, {900, 0, 0}),
                                       load({-1200, 1700, 3900}, {-40, 30, 70}, {600, 0, 0})};
  for (const auto& [name, spec] :
       {std::pair{"parallel four-link, Panhard", parallel_four_link()}, {"angled four-link", angled_four_link()},
        {"three-link", three_link()}, {"Watt's", parallel_four_link(LateralLocator::Watt)},
        {"three-link, Watt's", three_link_watt()}})
    for (const auto& [heave, roll] : {std::pair{0.0, 0.0}, {-30.0, 1.5}}) {
      const SolidAxleModel m = build_solid_axle(spec, Axle::Rear);
      expect_virtual_work(m, solved_at(m, heave, roll), loads, fmt::format("{} at heave {}, roll {}", name, heave, roll));
    }
}

TEST(SolidAxleForces, MirroredLoadsOnAMirrorSymmetricAxleGiveMirroredForces) {
  // Mirrored: y components of forces change sign, x and z components of moments (axial vectors).
  auto mirrored = [](const WheelLoad& w) {
    return load(mirror(w.force), Vec3(-w.moment.x(), w.moment.y(), -w.moment.z()), mirror(w.centre_force));
  };
  const SolidAxleModel m = build_solid_axle(angled_four_link(), Axle::Rear);
  const Solved s = solved_at(m, 0, 0);
  const WheelLoad left = load({-1800, 2300, 5200}, {120, -60, 90}, {900, 0, 0}), right = load({-1200, 1700, 3900}, {-40, 30, 70});
  const SolidAxleForces a = solid_axle_forces(m, s.st.in, s.pose, s.st.body, {left, right});
  const SolidAxleForces b = solid_axle_forces(m, s.st.in, s.pose, s.st.body, {mirrored(right), mirrored(left)});
  for (const AxleMemberForce& x : a.members) {
    const double other = force_of(b, x.name, x.where == "rl" ? "rr" : "rl");
    EXPECT_NEAR(x.force, other, 1e-9 * std::abs(other)) << x.name << " " << x.where;
  }
  for (const AxlePickupForce& p : a.pickups)
    for (const AxlePickupForce& q : b.pickups)
      if (q.point == p.point && q.where != p.where) { EXPECT_LT((p.force - mirror(q.force)).norm(), 1e-9 * p.force.norm()); }
}

TEST(SolidAxleForces, ALoadAlongALinkIsThatLinksForceAlone) {
  // The load's line of action along a link through its axle end (the force at the contact patch
  // and the moment carrying it there): that link holds it alone, every other member nothing.
  auto along = [](const SolidAxleModel& m, const AxleLink& link, double size) {
    const Side side = link.side.value_or(Side::Left);
    const Vec3 end = m(link.axle_end, side), e = (end - m(link.chassis_end, side)).normalized();
    const Vec3 patch = m.wheel_centre[0] - Vec3(0, 0, m.wheel_radius);
    return load(size * e, (end - patch).cross(size * e) / 1000);
  };
  struct Case {
    std::string name;
    SolidAxleSpec spec;
    std::size_t link;
  };
  for (const Case& c : {Case{"angled four-link, left lower link", angled_four_link(), 0},
                        Case{"angled four-link, right upper link", angled_four_link(), 3},
                        Case{"parallel four-link, Panhard rod", parallel_four_link(), 4},
                        Case{"three-link, upper link", three_link(), 2}}) {
    const SolidAxleModel m = build_solid_axle(c.spec, Axle::Rear);
    const Solved s = solved_at(m, 0, 0);
    const double size = 3000;
    const SolidAxleForces f = solid_axle_forces(m, s.st.in, s.pose, s.st.body, {along(m, m.links.item[c.link], size), load(Vec3::Zero())});
    ASSERT_TRUE(f.problem.empty()) << f.problem;
    for (std::size_t k = 0; k < f.members.count; ++k)
      EXPECT_NEAR(f.members.item[k].force, k == c.link ? size : 0.0, 1e-6 * size)
          << c.name << ": " << f.members.item[k].name << " " << f.members.item[k].where;
  }
}

TEST(SolidAxleForces, ThePickupsTakeTheWheelsLoadsInForceAndMoment) {
  // The axle (and a Watt's bar) is in equilibrium: what reaches the chassis at its pickups is
  // what the road puts on the wheels, forces and moments about the origin (ground frame).
  const std::array<WheelLoad, 2> loads{load({-1800, 2300, 5200}, {120, -60, 90}, {900, 0, 0}),
                                       load({-1200, 1700, 3900}, {-40, 30, 70}, {600, 0, 0})};
  for (const auto& [name, spec] : {std::pair{"three-link", three_link()}, {"Watt's", parallel_four_link(LateralLocator::Watt)},
                                   {"parallel four-link, Panhard", parallel_four_link()}}) {
    const SolidAxleModel m = build_solid_axle(spec, Axle::Rear);
    const Solved s = solved_at(m, -20, 1);
    const SolidAxleForces f = solid_axle_forces(m, s.st.in, s.pose, s.st.body, loads);
    ASSERT_TRUE(f.problem.empty()) << f.problem;
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (const AxlePickupForce& p : f.pickups) {
      const Vec3 at = s.st.body.to_ground(m(p.point, p.where == "rr" ? Side::Right : Side::Left));
      force += p.force;
      moment += at.cross(p.force) / 1000;
    }
    Vec3 load_force = Vec3::Zero(), load_moment = Vec3::Zero();
    for (Side side : {Side::Left, Side::Right}) {
      const std::size_t i = std::size_t(side);
      const RigidPose& axle = s.pose.body[0];
      const Vec3 centre = axle.apply(m.wheel_centre[i]), axis = axle.rotation * m.spin_axis[i];
      const Vec3& n = s.st.in.ground_normal;
      const Vec3 patch = s.st.body.to_ground(centre - m.wheel_radius * (n - n.dot(axis) * axis).normalized());
      load_force += loads[i].force + loads[i].centre_force;
      load_moment += patch.cross(loads[i].force) / 1000 + loads[i].moment +
                     s.st.body.to_ground(centre).cross(loads[i].centre_force) / 1000;
    }
    EXPECT_LT((force - load_force).norm(), 1e-6 * load_force.norm()) << name;
    EXPECT_LT((moment - load_moment).norm(), 1e-6 * load_moment.norm()) << name;
  }
}

}  // namespace
}  // namespace hardpoint
