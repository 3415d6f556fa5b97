// Pitman-arm steering (kinematics/pitman_arm.hpp): the steering link against a four-bar solved by
// hand, its joints and rigid body kept, its rates against central differences, and the shipped
// truck front through it: tie rods kept, both wheels steered by one linkage, mirror image at zero
// steer, the steering ratio against the secant of its own steer angle.
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/pitman_arm.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using P = PitmanPoint;
using test::value;

Model pitman_example() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/pitman/model.yaml"); }

// A linkage from its points, as model.cpp builds it (the pin normal to the arm's axis and the link).
PitmanArm linkage(const PitmanPoints& points) {
  PitmanArm p;
  p.point = points;
  p.pitman_axis = (p[P::CHAS_PitAx2] - p[P::CHAS_PitAx1]).normalized();
  p.idler_axis = (p[P::CHAS_IdlAx2] - p[P::CHAS_IdlAx1]).normalized();
  p.link_length = (p[P::IDLR_LnkPnt] - p[P::PITM_LnkPnt]).norm();
  p.link_pin = p.pitman_axis.cross(p[P::IDLR_LnkPnt] - p[P::PITM_LnkPnt]).normalized();
  return p;
}

// Planar: both axes along z, every joint in z = 0. Pitman arm 120 mm from A = (0, 300), idler arm
// 150 mm from B = (-20, -320), neither parallel nor as long as the other, so the link turns.
constexpr double kR1 = 120, kR2 = 150;
const Vec3 kA(0, 300, 0), kB(-20, -320, 0);
const double kAlpha0 = rad(10), kBeta0 = rad(-5);  // the arms' static directions from +x
PitmanArm planar() {
  const Vec3 p0 = kA + kR1 * Vec3(std::cos(kAlpha0), std::sin(kAlpha0), 0);
  const Vec3 i0 = kB + kR2 * Vec3(std::cos(kBeta0), std::sin(kBeta0), 0);
  return linkage({kA, kA + Vec3(0, 0, 100), p0, kB, kB + Vec3(0, 0, 100), i0});
}

double angle_of(const Vec3& v) { return std::atan2(v.y(), v.x()); }

TEST(PitmanArm, PlanarSteeringLinkFollowsTheFourBarByHand) {
  const PitmanArm p = planar();
  const Vec3 p0 = p[P::PITM_LnkPnt], i0 = p[P::IDLR_LnkPnt];
  const double L = (i0 - p0).norm();
  const Vec3 tie0(90, 460, 35);  // a tie rod's inner end on the link, off its line and its plane
  // Which of the two circle intersections: the side of line B-P the idler end is on at static.
  const double side = (p0 - kB).cross(i0 - kB).z() > 0 ? 1 : -1;
  for (double deg_theta = -30; deg_theta <= 30; deg_theta += 5) {
    SCOPED_TRACE(deg_theta);
    const double theta = rad(deg_theta);
    // By hand: the arm's end on its circle; the idler end where the circle of radius r2 about B
    // meets the circle of radius L about it (a = (r2^2 - L^2 + d^2) / 2d along B->P, h across);
    // the link turned by the change of its direction, the tie end carried with it.
    const Vec3 pe = kA + kR1 * Vec3(std::cos(kAlpha0 + theta), std::sin(kAlpha0 + theta), 0);
    const Vec3 bp = pe - kB;
    const double d = bp.norm(), a = (kR2 * kR2 - L * L + d * d) / (2 * d), h = std::sqrt(kR2 * kR2 - a * a);
    const Vec3 u = bp / d, n(-u.y(), u.x(), 0);
    const Vec3 ie = kB + a * u + side * h * n;
    const double turn = angle_of(ie - pe) - angle_of(i0 - p0);
    const Vec3 r = tie0 - p0;
    const Vec3 tie = pe + Vec3(std::cos(turn) * r.x() - std::sin(turn) * r.y(),
                               std::sin(turn) * r.x() + std::cos(turn) * r.y(), r.z());
    const std::optional<SteeringLink> s = solve_pitman_arm(p, theta);
    ASSERT_TRUE(s);
    EXPECT_LT((s->joint - pe).norm(), 1e-9);
    EXPECT_LT((tie0 + s->moved(tie0) - tie).norm(), 1e-9);
    EXPECT_NEAR(s->idler_angle, angle_of(ie - kB) - angle_of(i0 - kB), 1e-12);
  }
}

// A linkage out of every plane: tilted axes, the link not normal to them.
PitmanArm tilted() {
  return linkage({Vec3(-440, 250, 20), Vec3(-430, 262, 120), Vec3(-310, 255, 10), Vec3(-450, -330, 25),
                  Vec3(-455, -318, 125), Vec3(-300, -320, 40)});
}

TEST(PitmanArm, KeepsItsArmsLinkAndUniversalJointAndItsRatesAreTheCentralDifference) {
  const PitmanArm p = tilted();
  const std::array<Vec3, 2> ties{Vec3(-250, 448, 54), Vec3(-250, -448, 54)};
  auto distance = [](const Vec3& a, const Vec3& b) { return (a - b).norm(); };
  for (double deg_theta = -40; deg_theta <= 40; deg_theta += 4) {
    SCOPED_TRACE(deg_theta);
    const double theta = rad(deg_theta);
    const std::optional<SteeringLink> s = solve_pitman_arm(p, theta);
    ASSERT_TRUE(s);
    const Vec3 idler = p[P::IDLR_LnkPnt] + s->moved(p[P::IDLR_LnkPnt]);
    // The arms turn about their axes: each end keeps its distance to both axis points.
    for (auto [end, now, a1, a2] : {std::tuple{P::PITM_LnkPnt, s->joint, P::CHAS_PitAx1, P::CHAS_PitAx2},
                                    {P::IDLR_LnkPnt, idler, P::CHAS_IdlAx1, P::CHAS_IdlAx2}}) {
      EXPECT_NEAR(distance(now, p[a1]), distance(p[end], p[a1]), 1e-9);
      EXPECT_NEAR(distance(now, p[a2]), distance(p[end], p[a2]), 1e-9);
    }
    // The link carries both joints and the tie ends rigidly; its pin stays normal to the arm's.
    EXPECT_LT(distance(p[P::PITM_LnkPnt] + s->moved(p[P::PITM_LnkPnt]), s->joint), 1e-9);
    EXPECT_NEAR(distance(idler, s->joint), p.link_length, 1e-9);
    EXPECT_NEAR((s->pose.rotation * p.link_pin).dot(p.pitman_axis), 0, 1e-12);
    // The angle turned about the Pitman axis is theta itself.
    const Vec3 r0 = p[P::PITM_LnkPnt] - p[P::CHAS_PitAx1], r = s->joint - p[P::CHAS_PitAx1];
    EXPECT_NEAR(std::atan2(r0.cross(r).dot(p.pitman_axis), r0.dot(r) - r0.dot(p.pitman_axis) * r.dot(p.pitman_axis)),
                theta, 1e-12);
    const double h = 1e-5;
    const std::optional<SteeringLink> plus = solve_pitman_arm(p, theta + h), minus = solve_pitman_arm(p, theta - h);
    ASSERT_TRUE(plus && minus);
    for (const Vec3& t : ties) {
      const Vec3 now = t + s->moved(t);
      for (const Vec3& q : {s->joint, idler}) EXPECT_NEAR(distance(now, q), distance(t, q == s->joint ? p[P::PITM_LnkPnt] : p[P::IDLR_LnkPnt]), 1e-9);
      const Vec3 fd = (plus->moved(t) - minus->moved(t)) / (2 * h);
      EXPECT_LT((s->rate(t) - fd).norm(), 1e-6 * fd.norm());
    }
  }
}

TEST(PitmanArm, TheTruckFrontKeepsItsTieRodsAndTurnsBothWheelsLeft) {
  const Model m = pitman_example();
  SweepOptions opt;
  opt.positions = true;
  const SweepResult r = run_sweep(m, {Motion::Steer, -480, 480, 40, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete()) << r.failures.front().message();
  const std::size_t mid = r.rows / 2;
  auto tie = [&](std::size_t row, Corner c) {
    return (test::position(r, row, Point::CHAS_TiePnt, c) - test::position(r, row, Point::UPRI_TiePnt, c)).norm();
  };
  auto across = [&](std::size_t row) {
    return (test::position(r, row, Point::CHAS_TiePnt, Corner::FL) - test::position(r, row, Point::CHAS_TiePnt, Corner::FR)).norm();
  };
  for (std::size_t i = 0; i < r.rows; ++i) {
    SCOPED_TRACE(value(r, i, "steer_deg"));
    for (Corner c : {Corner::FL, Corner::FR}) EXPECT_NEAR(tie(i, c), tie(mid, c), 1e-9);
    EXPECT_NEAR(across(i), across(mid), 1e-9);  // both inner ends on the one steering link
    const double steer = value(r, i, "steer_deg");
    // The box's ratio, 16, one way round for the whole sweep.
    const double arm = value(r, i, "pitman_arm_angle_front");
    EXPECT_NEAR(std::abs(arm), std::abs(steer) / 16, 1e-12);
    EXPECT_GE(arm * steer * value(r, 0, "pitman_arm_angle_front") * value(r, 0, "steer_deg"), 0);
    if (steer > 0) { EXPECT_GT(value(r, i, "steer_angle_front"), 0); }  // positive steering turns left
    if (steer < 0) { EXPECT_LT(value(r, i, "steer_angle_front"), 0); }
    // Left turn: the left wheel toes out (toe < 0), the right one in, for every step.
    if (steer != 0) { EXPECT_LT(value(r, i, "toe_fl") * steer, 0); }
    if (steer != 0) { EXPECT_GT(value(r, i, "toe_fr") * steer, 0); }
  }
  EXPECT_EQ(r.layout.find("rack_travel_front"), std::nullopt);
  // The steering ratio (the solve's derivative, through the linkage's rates) against the central
  // secant of the steer angle, at a few steps.
  for (double s : {-300.0, 0.0, 200.0}) {
    SCOPED_TRACE(s);
    const double d = 0.5;
    SweepOptions plain;
    plain.mirror = false;
    const SweepResult k = run_sweep(m, {Motion::Steer, s - d, s + d, d, {}, {}, {}}, plain);
    ASSERT_TRUE(k.complete());
    const double secant = 2 * d / (value(k, 2, "steer_angle_front") - value(k, 0, "steer_angle_front"));
    EXPECT_NEAR(value(k, 1, "steering_ratio_front"), secant, 1e-4 * std::abs(secant));
  }
}

TEST(PitmanArm, AtZeroSteerTheTruckFrontIsItsOwnMirrorImage) {
  const Model m = pitman_example();
  SweepOptions opt;
  opt.mirror = false;
  const SweepResult r = run_sweep(m, {Motion::Heave, -80, 80, 10, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete());
  EXPECT_FALSE(r.mirrored[0]);
  for (std::size_t i = 0; i < r.rows; ++i)
    for (const char* ch : {"camber", "toe", "caster", "kpi", "wheel_centre_x", "wheel_centre_z", "motion_ratio"})
      EXPECT_NEAR(value(r, i, std::string(ch) + "_fl"), value(r, i, std::string(ch) + "_fr"), 1e-9) << ch << " row " << i;
  // A steer sweep is never mirrored: the linkage has its Pitman arm on one side.
  EXPECT_FALSE(run_sweep(m, {Motion::Steer, -90, 90, 30, {}, {}, {}}).mirrored[0]);
  EXPECT_TRUE(run_sweep(m, {Motion::Heave, -80, 80, 10, {}, {}, {}}).mirrored[0]);
}

}  // namespace
}  // namespace hardpoint
