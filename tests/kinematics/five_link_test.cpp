// The five-link corner (kinematics/five_link.cpp): a five-link whose links meet in pairs at two
// upright points is a double A-arm; the rotations its four links allow meet all four lines and
// keep their lengths; the shipped example keeps every link through every motion.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

using P = Point;

Model five_link_example() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/five-link/model.yaml"); }

// The GT3 car with both axles as five-links: each A-arm's two legs are two links whose upright
// ends are its ball joint.
ModelSpec gt3_as_five_links() {
  ModelSpec s = test::gt3().spec;
  for (Axle a : kAxles) {
    AxleSpec& ax = s.axle(a);
    ax.type = SuspensionType::FiveLink;
    Hardpoints& h = ax.left;
    at(h, "UPRI_LowFor") = at(h, "UPRI_LowAft") = at(h, "UPRI_LowPnt");
    at(h, "UPRI_UppFor") = at(h, "UPRI_UppAft") = at(h, "UPRI_UppPnt");
    at(h, "UPRI_LowPnt") = at(h, "UPRI_UppPnt") = Vec3::Zero();
  }
  s.packaging = {};  // its parts are listed by point name, which differ
  return s;
}

const SweepSpec kMotions[] = {
    {Motion::Heave, -50, 50, 5, {}, {}, {}},
    {Motion::Roll, -1.5, 1.5, 0.25, {}, {}, {}},
    {Motion::Pitch, -1, 1, 0.25, {}, {}, {}},
    {Motion::Steer, -270, 270, 15, {}, {}, {}},
    {Motion::Roll, -1.5, 1.5, 0.5, MotionState{{0, 0, 0, 90}}, {}, {}},
    {Motion::Steer, -180, 180, 30, MotionState{{-20, 0, 0, 0}}, {}, {}},
};

TEST(FiveLink, WithItsLinksMeetingAtTwoBallJointsEqualsTheDoubleAArm) {
  // The same six rows hold the upright, so the poses agree to the bit; the channels the
  // steering axis and the instant centre give (caster ... spindle length, the geometric roll
  // centre) come from the links' rotations instead of the ball joints and the arm planes.
  const Model arms = test::gt3(), links = build_model(gt3_as_five_links());
  for (const SweepSpec& spec : kMotions) {
    const std::string what = fmt::format("{} from {}", motion_name(spec.swept), spec.from);
    const SweepResult a = run_sweep(arms, spec), b = run_sweep(links, spec);
    ASSERT_TRUE(a.complete() && b.complete()) << what;
    ASSERT_EQ(a.layout.columns, b.layout.columns) << what;
    for (std::size_t i = 0; i < a.rows; ++i)
      for (std::size_t c = 0; c < a.layout.columns.size(); ++c)
        EXPECT_NEAR(b.at(i, c), a.at(i, c), 1e-9 * std::max(1.0, std::abs(a.at(i, c))))
            << what << " row " << i << " " << a.layout.columns[c];
  }
}

// The distance between two lines (a + s d, b + t e).
double line_distance(const Vec3& a, const Vec3& d, const Vec3& b, const Vec3& e) {
  const Vec3 n = d.cross(e);
  return std::abs((b - a).dot(n)) / n.norm();
}

TEST(FiveLink, ItsTwoRotationsMeetEveryLinkAndKeepItsLength) {
  // A rotation keeps a link's length to first order iff its axis meets the link's line: the
  // axes found meet all four lines, and turning the upright's points by +-h about them changes
  // no link's length by more than O(h^2).
  const Model model = five_link_example();
  const CornerModel& m = model.corner(Corner::RL);
  const LinkRotations r = link_rotations(*m.type, m.point);
  ASSERT_TRUE(r.real);
  for (int k = 0; k < 2; ++k) {
    const Axis axis = r.twist[std::size_t(k)].axis();
    for (const TypeLink& l : m.type->upright_links) {
      const Vec3 u = m[l.upright], c = m[l.chassis];
      EXPECT_LT(line_distance(axis.point, axis.direction, c, (u - c).normalized()), 1e-9) << k << " " << l.name;
      const double h = 1e-4;
      auto length = [&](double angle) {
        const Eigen::AngleAxisd turn(angle, axis.direction);
        return (axis.point + turn * (u - axis.point) - c).norm();
      };
      // Central difference of the length over the turn: zero to first order.
      EXPECT_NEAR((length(h) - length(-h)) / (2 * h), 0.0, 1e-6) << k << " " << l.name;
    }
  }
  // The steering one is the nearer vertical, and its rotation turns the toe link (which holds it).
  EXPECT_GT(std::abs(r.twist[0].axis().direction.z()), std::abs(r.twist[1].axis().direction.z()));
}

TEST(FiveLink, TheExampleKeepsEveryLinkAndItsTyresOnTheGroundThroughEveryMotion) {
  const Model model = five_link_example();
  SweepOptions opt;
  opt.positions = true;
  const SweepResult statics = static_position(model, opt);
  const std::pair<P, P> links[] = {{P::CHAS_LowFor, P::UPRI_LowFor}, {P::CHAS_LowAft, P::UPRI_LowAft},
                                   {P::CHAS_UppFor, P::UPRI_UppFor}, {P::CHAS_UppAft, P::UPRI_UppAft},
                                   {P::CHAS_TiePnt, P::UPRI_TiePnt}, {P::UPRI_LowFor, P::UPRI_TiePnt},
                                   {P::UPRI_LowAft, P::UPRI_UppFor}, {P::UPRI_LowFor, P::NSMA_AttPnt}};
  for (const SweepSpec& spec : kMotions) {
    const SweepResult r = run_sweep(model, spec, opt);
    ASSERT_TRUE(r.complete()) << motion_name(spec.swept) << ": " << r.failures[0].message();
    for (std::size_t i = 0; i < r.rows; ++i)
      for (Corner c : {Corner::RL, Corner::RR}) {
        for (auto [a, b] : links)
          ASSERT_NEAR((test::position(r, i, a, c) - test::position(r, i, b, c)).norm(),
                      (test::position(statics, 0, a, c) - test::position(statics, 0, b, c)).norm(), 1e-9)
              << motion_name(spec.swept) << " row " << i << " " << test::name(r, a, c) << "-" << test::name(r, b, c);
        ASSERT_NEAR(r.at(i, *r.layout.find(fmt::format("TIRE_ContactPatch_{}_z", corner_name(c)))), 0.0, 1e-9);
      }
  }
}

TEST(FiveLink, ALinkThatCannotReachIsNamedWithTheStep) {
  // The rear axle alone, bumped beyond its links' reach: the failure names the step, the corner
  // and the link furthest off at the last iterate.
  ModelSpec s = five_link_example().spec;
  s.present[int(Axle::Front)] = false;
  s.vehicle.wheelbase = 2460;
  const SweepResult r = run_sweep(build_model(s), {Motion::Heave, 0, 400, 20, {}, {}, {}});
  ASSERT_FALSE(r.complete());
  const std::string msg = r.failures[0].message();
  EXPECT_NE(msg.find("heave +"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mm: corner rl could not be assembled"), std::string::npos) << msg;
  EXPECT_TRUE(msg.find("worst at the lower_front_link UPRI_LowFor-CHAS_LowFor") != std::string::npos ||
              msg.find("worst at the lower_rear_link UPRI_LowAft-CHAS_LowAft") != std::string::npos ||
              msg.find("worst at the upper_front_link UPRI_UppFor-CHAS_UppFor") != std::string::npos ||
              msg.find("worst at the upper_rear_link UPRI_UppAft-CHAS_UppAft") != std::string::npos ||
              msg.find("worst at the toe_link UPRI_TiePnt-CHAS_TiePnt") != std::string::npos)
      << msg;
}

TEST(FiveLink, AMissingPointNamesTheTypeAndThePoint) {
  std::string text = "vehicle: {mass: 1000, front_mass_fraction: 0.5, cg_height: 400, brake_front_fraction: 0.6,\n"
                     "          drive_front_fraction: 0, wheelbase: 2500}\n"
                     "rear:\n  type: five_link\n  hardpoints:\n";
  for (const char* p : {"CHAS_LowFor", "UPRI_LowFor", "CHAS_LowAft", "CHAS_UppFor", "UPRI_UppFor", "CHAS_UppAft",
                        "UPRI_UppAft", "CHAS_TiePnt", "UPRI_TiePnt", "NSMA_AttPnt", "CHAS_AttPnt"})
    text += fmt::format("    {}: [0, 0, 0]\n", p);
  text += "  wheel: {half_track: 800, tire_diameter: 600, rim_diameter: 400, tire_width: 200}\n  steering: {type: fixed}\n";
  try {
    io::read_model_text(text, "m.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing point UPRI_LowAft (a five_link suspension has"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hardpoint
