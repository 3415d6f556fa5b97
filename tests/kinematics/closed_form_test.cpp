// Closed-form cases: a planar double wishbone whose front-view geometry is worked out by hand
// here, and a parallelogram linkage.
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using Vec2 = Eigen::Vector2d;

double at_heave(const Model& m, double heave, std::string_view column) {
  const SweepResult r = run_sweep(m, SweepSpec{Motion::Heave, heave, heave, 1, {}, {}, {}});
  EXPECT_EQ(r.rows, 1u);
  return r.at(0, *r.layout.find(column));
}

Vec2 rotate(const Vec2& v, double a) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

// Intersection of circles (centre c1, radius r1) and (c2, r2) nearest to `near`.
Vec2 circles(const Vec2& c1, double r1, const Vec2& c2, double r2, const Vec2& near) {
  const double d = (c2 - c1).norm();
  const double a = (r1 * r1 - r2 * r2 + d * d) / (2 * d);
  const double h = std::sqrt(r1 * r1 - a * a);
  const Vec2 e = (c2 - c1) / d, base = c1 + a * e, perp(-e.y(), e.x());
  const Vec2 p1 = base + h * perp, p2 = base - h * perp;
  return (p1 - near).norm() < (p2 - near).norm() ? p1 : p2;
}

Vec2 line_intersection(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const Vec2 r = p2 - p1, s = q2 - q1;
  const double t = ((q1 - p1).x() * s.y() - (q1 - p1).y() * s.x()) / (r.x() * s.y() - r.y() * s.x());
  return p1 + t * r;
}

// Front view (y, z) of the planar linkage with the lower arm raised by theta: wheel centre,
// camber rotation, contact patch, instant centre — derived from the arm lengths alone.
struct FrontView {
  Vec2 contact, instant_centre;
  double phi;  // upright rotation, rad, counter-clockwise seen from the front (left corner)
};
FrontView by_hand(const test::Planar& g, double theta) {
  const Vec2 pl(g.lower_pivot_y, g.lower_pivot_z), bl0(g.lower_ball_y, g.lower_ball_z);
  const Vec2 pu(g.upper_pivot_y, g.upper_pivot_z), bu0(g.upper_ball_y, g.upper_ball_z);
  const Vec2 wc0(g.half_track, g.tire_diameter / 2);
  const Vec2 bl = pl + rotate(bl0 - pl, theta);
  const Vec2 bu = circles(pu, (bu0 - pu).norm(), bl, (bu0 - bl0).norm(), bu0);
  const Vec2 k0 = bu0 - bl0, k = bu - bl;
  FrontView f;
  f.phi = std::atan2(k.y(), k.x()) - std::atan2(k0.y(), k0.x());
  const Vec2 wc = bl + rotate(wc0 - bl0, f.phi);
  // The wheel plane is tilted by phi; its lowest point lies r * (sin phi, -cos phi) from the centre.
  const double r = g.tire_diameter / 2;
  f.contact = wc + r * Vec2(std::sin(f.phi), -std::cos(f.phi));
  f.instant_centre = line_intersection(pl, bl, pu, bu);
  return f;
}

class PlanarWishbone : public ::testing::TestWithParam<double> {};

TEST_P(PlanarWishbone, CamberTrackAndRollCentreMatchTheHandCalculation) {
  const test::Planar g;
  const Model m = build_model(g.spec());
  const FrontView f = by_hand(g, rad(GetParam()));
  // The body heave that puts the ground at the contact patch's height.
  const double heave = -f.contact.y();
  EXPECT_NEAR(at_heave(m, heave, "camber_fl"), -deg(f.phi), 1e-7);
  EXPECT_NEAR(at_heave(m, heave, "camber_fr"), -deg(f.phi), 1e-7);
  EXPECT_NEAR(at_heave(m, heave, "toe_fl"), 0.0, 1e-9);  // tie rod parallel to the lower arm
  EXPECT_NEAR(at_heave(m, heave, "track_front"), 2 * f.contact.x(), 1e-6);
  // Both roll-centre methods pass the line from contact patch to instant centre through y = 0.
  const Vec2 rc = line_intersection(f.contact, f.instant_centre, {0, 0}, {0, 1});
  EXPECT_NEAR(at_heave(m, heave, "roll_centre_z_front"), rc.y() - f.contact.y(), 1e-6);
  EXPECT_NEAR(at_heave(m, heave, "roll_centre_geometric_z_front"), rc.y() - f.contact.y(), 1e-6);
  EXPECT_NEAR(at_heave(m, heave, "roll_centre_y_front"), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(LowerArmAngles, PlanarWishbone, ::testing::Values(-8.0, -3.0, 1.0, 2.5, 7.0));

TEST(PlanarWishbone, SteeringRatioAtCentreIsTwoPiTimesSteeringArmOverCFactor) {
  // Small rotation about the kingpin by d moves the tie-rod end 150 mm ahead of it sideways
  // by 150 d k_z while the road-wheel angle changes by d k_z, so rack travel s gives s / 150
  // rad: ratio = wheel angle / road angle = 2 pi 150 / c. Exact to first order (the tie rod
  // lies along the rack, and the contact patch moves only along x), so the derivative is too.
  const test::Planar g;
  const SweepResult r = static_position(build_model(g.spec()));
  const double ratio = 2 * kPi * 150 / g.c_factor;
  EXPECT_NEAR(r.at(0, *r.layout.find("steering_ratio_front")), ratio, 1e-10 * ratio);
}

TEST(ParallelogramLinkage, CamberStaysAtStaticInHeave) {
  test::Planar g;
  g.upper_pivot_y = g.lower_pivot_y;  // equal, parallel arms: the upright only translates
  g.upper_ball_y = g.lower_ball_y;
  const SweepResult r = run_sweep(build_model(g.spec()), SweepSpec{Motion::Heave, -60, 60, 10, {}, {}, {}});
  ASSERT_EQ(r.rows, 13u);
  // Static: both arms horizontal, so every wheel's line is the ground itself; the roll centre
  // is taken on the ground, midway.
  EXPECT_NEAR(r.at(6, *r.layout.find("roll_centre_z_front")), 0.0, 1e-9);
  EXPECT_NEAR(r.at(6, *r.layout.find("roll_centre_geometric_z_front")), 0.0, 1e-9);
  for (std::size_t i = 0; i < r.rows; ++i) {
    EXPECT_NEAR(r.at(i, *r.layout.find("camber_fl")), 0.0, 1e-9);
    EXPECT_NEAR(r.at(i, *r.layout.find("camber_rr")), 0.0, 1e-9);
  }
}


// Front view of the planar strut with the lower arm raised by theta. The upright carries the
// lower ball joint B and the strut line (through S along u, static); the top mount T, fixed,
// lies on that line. In the upright's frame B = S + s_B u + d n (n = u turned by +90 deg) and
// T = S + len u, so |T - B|^2 = (len - s_B)^2 + d^2 gives the strut length len from the
// distance T-B, and T - B = (len - s_B) u - d n gives the upright's rotation phi.
struct StrutView {
  Vec2 contact, instant_centre;
  double phi, strut_length;
};
StrutView by_hand(const test::PlanarStrut& g, double theta) {
  const Vec2 p(g.lower_pivot_y, g.lower_pivot_z), b0(g.lower_ball_y, g.lower_ball_z);
  const Vec2 s0(g.strut_y, g.strut_z), t(g.top_y, g.top_z), wc0(g.half_track, g.tire_diameter / 2);
  const Vec2 u0 = (t - s0).normalized(), n0(-u0.y(), u0.x());
  const double s_b = (b0 - s0).dot(u0), d = (b0 - s0).dot(n0);
  const Vec2 b = p + rotate(b0 - p, theta);
  const double r = (t - b).norm();
  StrutView f;
  f.strut_length = s_b + std::sqrt(r * r - d * d);
  f.phi = std::atan2((t - b).y(), (t - b).x()) - std::atan2(u0.y(), u0.x()) -
          std::atan2(-d, f.strut_length - s_b);
  const Vec2 wc = b + rotate(wc0 - b0, f.phi);
  f.contact = wc + g.tire_diameter / 2 * Vec2(std::sin(f.phi), -std::cos(f.phi));
  // Instant centre: the lower arm's line meets the normal to the strut through the top mount.
  const Vec2 u = rotate(u0, f.phi);
  f.instant_centre = line_intersection(p, b, t, t + Vec2(-u.y(), u.x()));
  return f;
}

// The strut as built (UPRI_StrPnt off the line from the ball joint to the top mount) or with
// its axis through the lower ball joint (d = 0, Chrono's generic strut): the upright's spin
// about that axis is then held by the tie rod alone.
test::PlanarStrut strut(bool axis_through_ball_joint) {
  test::PlanarStrut g;
  if (axis_through_ball_joint)
    g.strut_y = g.lower_ball_y + (g.top_y - g.lower_ball_y) * (g.strut_z - g.lower_ball_z) / (g.top_z - g.lower_ball_z);
  return g;
}

class PlanarMacPherson : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(PlanarMacPherson, CamberTrackStrutLengthAndRollCentreMatchTheHandCalculation) {
  const test::PlanarStrut g = strut(std::get<1>(GetParam()));
  const Model m = build_model(g.spec());
  const StrutView f = by_hand(g, rad(std::get<0>(GetParam())));
  const double heave = -f.contact.y();
  EXPECT_NEAR(at_heave(m, heave, "coilover_length_fl"), f.strut_length, 1e-6);
  EXPECT_NEAR(at_heave(m, heave, "camber_fl"), -deg(f.phi), 1e-7);
  EXPECT_NEAR(at_heave(m, heave, "camber_fr"), -deg(f.phi), 1e-7);
  EXPECT_NEAR(at_heave(m, heave, "toe_fl"), 0.0, 1e-9);
  EXPECT_NEAR(at_heave(m, heave, "track_front"), 2 * f.contact.x(), 1e-6);
  const Vec2 rc = line_intersection(f.contact, f.instant_centre, {0, 0}, {0, 1});
  EXPECT_NEAR(at_heave(m, heave, "roll_centre_z_front"), rc.y() - f.contact.y(), 1e-6);
  EXPECT_NEAR(at_heave(m, heave, "roll_centre_geometric_z_front"), rc.y() - f.contact.y(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(LowerArmAngles, PlanarMacPherson,
                         ::testing::Combine(::testing::Values(-8.0, -3.0, 1.0, 2.5, 7.0), ::testing::Bool()));

TEST(PlanarMacPherson, KingpinRunsFromTheLowerBallJointToTheTopMount) {
  // Static: KPI = atan((B_y - T_y) / (T_z - B_z)) in the front view, caster zero (all at x = 0).
  const test::PlanarStrut g;
  const SweepResult r = static_position(build_model(g.spec()));
  EXPECT_NEAR(r.at(0, *r.layout.find("kpi_fl")),
              deg(std::atan2(g.lower_ball_y - g.top_y, g.top_z - g.lower_ball_z)), 1e-9);
  EXPECT_NEAR(r.at(0, *r.layout.find("caster_fl")), 0.0, 1e-9);
}

}  // namespace
}  // namespace hardpoint

namespace hardpoint {
namespace {

TEST(SingleAxleModel, FrontChannelsEqualThoseOfTheSameFrontWithARearAxle) {
  // The parametric study's front-only model against the same front with a rear axle added
  // one wheelbase behind (the front moved back, a fixed toe link): the front corners do not
  // see the rear, and the wheelbase (anti-features, default pitch axis at the CG) is the same.
  const Model single = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml");
  ASSERT_FALSE(single.has(Axle::Rear));
  ModelSpec both = single.spec;
  both.present[int(Axle::Rear)] = true;
  AxleSpec& rear = both.axle(Axle::Rear);
  rear = both.axle(Axle::Front);
  const double wb = single.spec.vehicle.wheelbase;
  for (auto& [name, p] : rear.left) p.x() -= wb;
  rear.wheel_left.longitudinal_offset -= wb;
  rear.steering = {};
  both.vehicle.wheelbase = 0;
  const Model full = build_model(both);
  const SweepSpec sweeps[] = {{Motion::Heave, -50, 50, 10, {}, {}, {}}, {Motion::Roll, -2, 2, 0.5, {}, {}, {}},
                              {Motion::Pitch, -1, 1, 0.25, {}, {}, {}}, {Motion::Steer, -180, 180, 30, {}, {}, {}}};
  for (const SweepSpec& s : sweeps) {
    const SweepResult a = run_sweep(single, s), b = run_sweep(full, s);
    ASSERT_EQ(a.rows, b.rows);
    for (const std::string& col : a.layout.columns) {
      EXPECT_FALSE(col.ends_with("_rl") || col.ends_with("_rr") || col.ends_with("_rear") ||
                   col.starts_with("wheelbase"))
          << col;
      for (std::size_t i = 0; i < a.rows; ++i)
        EXPECT_NEAR(a.at(i, *a.layout.find(col)), b.at(i, *b.layout.find(col)), 1e-12)
            << motion_name(s.swept) << " " << col << " row " << i;
    }
  }
}

}  // namespace
}  // namespace hardpoint
