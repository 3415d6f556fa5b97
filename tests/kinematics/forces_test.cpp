// Member forces (kinematics/forces.hpp) against a hand statics solution, virtual work, the
// balance of the whole corner, mirror symmetry and a load along one link.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/forces.hpp"
#include "tests/kinematics/test_models.hpp"

namespace hardpoint {
namespace {

using test::Planar;

SolvedCar solved(const Model& model, MotionState state = {}) {
  const SolvedCar car = solve_car(model, state);
  EXPECT_FALSE(car.failure) << car.failure->message();
  return car;
}

CornerForces forces(const Model& model, const SolvedCar& car, Corner c, const WheelLoad& load, const BarLoad& bar = {}) {
  const CornerModel& m = model.corner(c);
  const int i = int(c);
  return corner_forces(m, corner_statics(m), car.input[i], car.pose[i], car.body, car.report[i],
                       wheel_wrench(m, car.input[i], car.pose[i], car.body, load), bar);
}

double member(const CornerForces& f, std::string_view name) {
  const MemberForce* m = f.member(name);
  EXPECT_TRUE(m) << name;
  return m ? m->force : NAN;
}

// The planar double wishbone (tests/kinematics/test_models.hpp) at static, in its front view:
// the lower legs and the tie rod lie in the plane z = 150, the upper legs in z = 450, so only
// the coil-over (680, 250) -> (400, 600) carries a vertical load. Forces on the upright, with
// each member's unit vector e from its chassis end: -t e. Loads at the contact patch
// C = (0, 800, 0). Components of the balance, with D_L = (t_LF - t_LA) 100 / |lower leg| and
// D_U likewise the legs' x forces, L = (t_LF + t_LA) 500 / |lower leg| and U = (t_UF + t_UA)
// 350 / |upper leg| their pulls along -y, s_y = 280 / |spring|, s_z = 350 / |spring|:
//   z:   s_z F_s + Fz = 0                                (the spring alone)
//   x:   D_L + D_U + Fx = 0
//   M_y about the origin: 150 D_L + 450 D_U = 0          (the tie rod and C lie at z = 0 / x-free)
//   M_z: -700 D_L - 650 D_U - 150 t_T - 800 Fx = 0      (t_T the tie rod, at x = 150)
//   y:   -L - U - t_T - s_y F_s + Fy = 0
//   M_x: 150 L + 450 U + 150 t_T + (680 s_z + 250 s_y) F_s + 800 Fz = 0
struct PlanarHand {
  double F_s, t_T, t_LF, t_LA, t_UF, t_UA;
};
PlanarHand planar_hand(double Fx, double Fy, double Fz) {
  const double lower = std::sqrt(100.0 * 100 + 500 * 500), upper = std::sqrt(100.0 * 100 + 350 * 350);
  const double spring = std::sqrt(280.0 * 280 + 350 * 350), s_y = 280 / spring, s_z = 350 / spring;
  const double F_s = -Fz / s_z;
  const double D_U = Fx / 2, D_L = -3 * D_U;  // x and M_y
  const double t_T = (-700 * D_L - 650 * D_U - 800 * Fx) / 150;
  // y and M_x: L + U = Fy - t_T - s_y F_s; 150 L + 450 U = -150 t_T - (680 s_z + 250 s_y) F_s - 800 Fz.
  const double sum = Fy - t_T - s_y * F_s;
  const double moment = -150 * t_T - (680 * s_z + 250 * s_y) * F_s - 800 * Fz;
  const double U = (moment - 150 * sum) / 300, L = sum - U;
  const double t_LF = 0.5 * (L * lower / 500 + D_L * lower / 100), t_LA = 0.5 * (L * lower / 500 - D_L * lower / 100);
  const double t_UF = 0.5 * (U * upper / 350 + D_U * upper / 100), t_UA = 0.5 * (U * upper / 350 - D_U * upper / 100);
  return {F_s, t_T, t_LF, t_LA, t_UF, t_UA};
}

TEST(MemberForces, PlanarDoubleWishboneMatchesTheHandStatics) {
  const Model model = build_model(Planar{}.spec());
  const SolvedCar car = solved(model);
  const double Fx = -1500, Fy = 2500, Fz = 4000;
  const CornerForces f = forces(model, car, Corner::FL, {{Fx, Fy, Fz}, Vec3::Zero()});
  ASSERT_TRUE(f.problem.empty()) << f.problem;
  const auto [F_s, t_T, t_LF, t_LA, t_UF, t_UA] = planar_hand(Fx, Fy, Fz);
  const double lower = std::sqrt(100.0 * 100 + 500 * 500), spring = std::sqrt(280.0 * 280 + 350 * 350);
  const double s_y = 280 / spring, s_z = 350 / spring;

  const double tol = 1e-7 * Fz;
  EXPECT_NEAR(member(f, "spring"), F_s, tol);
  EXPECT_NEAR(member(f, "tie_rod"), t_T, tol);
  EXPECT_NEAR(member(f, "lower_front_leg"), t_LF, tol);
  EXPECT_NEAR(member(f, "lower_rear_leg"), t_LA, tol);
  EXPECT_NEAR(member(f, "upper_front_leg"), t_UF, tol);
  EXPECT_NEAR(member(f, "upper_rear_leg"), t_UA, tol);
  EXPECT_LT(std::abs(f.unbalanced), 1e-9 * Fz);
  // The chassis pickups: each link pulls its pickup towards the upright by its tension.
  const Vec3 toward = Vec3(-100, 500, 0) / lower;
  EXPECT_LT((f.pickup(Point::CHAS_LowFor)->force - t_LF * toward).norm(), tol);
  EXPECT_LT((f.pickup(Point::CHAS_AttPnt)->force - F_s * Vec3(0, s_y, -s_z)).norm(), tol);
}

// A heave sweep under a load has the members' forces as columns: at the static step the
// planar corner's hand statics above (link_force_max the largest link, the spring left out);
// under mirror-image loads on the left and right the right corners' columns equal the left's at
// every step (every corner solved, none mirrored).
TEST(MemberForces, ASweepUnderALoadHasTheForcesAsColumns) {
  const Model model = build_model(Planar{}.spec());
  const double Fx = -1500, Fy = 2500, Fz = 4000;
  const WheelLoad left{{Fx, Fy, Fz}, Vec3::Zero()}, right{{Fx, -Fy, Fz}, Vec3::Zero()};
  SweepOptions opt;
  opt.load = {left, right, left, right};
  const SweepResult r = run_sweep(model, {Motion::Heave, -20, 20, 10, {}, {}, {}}, opt);
  ASSERT_TRUE(r.complete()) << r.failures[0].message();
  ASSERT_EQ(r.rows, 5u);
  EXPECT_EQ(r.mirrored, (std::array<bool, 2>{}));
  const auto [F_s, t_T, t_LF, t_LA, t_UF, t_UA] = planar_hand(Fx, Fy, Fz);
  const double tol = 1e-7 * Fz;
  EXPECT_NEAR(test::value(r, 2, "force_spring_fl"), F_s, tol);
  EXPECT_NEAR(test::value(r, 2, "force_tie_rod_fl"), t_T, tol);
  EXPECT_NEAR(test::value(r, 2, "force_lower_front_leg_fl"), t_LF, tol);
  EXPECT_NEAR(test::value(r, 2, "force_lower_rear_leg_fl"), t_LA, tol);
  EXPECT_NEAR(test::value(r, 2, "force_upper_front_leg_fl"), t_UF, tol);
  EXPECT_NEAR(test::value(r, 2, "force_upper_rear_leg_fl"), t_UA, tol);
  const double most = std::max({std::abs(t_T), std::abs(t_LF), std::abs(t_LA), std::abs(t_UF), std::abs(t_UA)});
  EXPECT_NEAR(test::value(r, 2, "link_force_max_fl"), most, tol);
  EXPECT_FALSE(r.layout.find("force_damper_fl"));
  EXPECT_TRUE(r.layout.find("force_toe_link_rl"));  // the planar rear axle has fixed steering
  for (std::size_t i = 0; i < r.rows; ++i)
    for (std::size_t c = 1; c < r.layout.columns.size(); ++c) {
      const std::string& col = r.layout.columns[c];
      if (!(col.starts_with("force_") || col.starts_with("link_force_max")) || !col.ends_with("_fl")) continue;
      const std::string fr = col.substr(0, col.size() - 3) + "_fr";
      EXPECT_NEAR(test::value(r, i, fr), r.at(i, c), 1e-9 * Fz) << col << " row " << i;
    }
  // The forces move with the pose: the spring's at full bump is not the static one.
  EXPECT_GT(std::abs(test::value(r, 4, "force_spring_fl") - F_s), 1.0);
  // A vertical load alone: the spring carries more than any link, and is not counted.
  opt.load = {WheelLoad{{0, 0, Fz}}, WheelLoad{{0, 0, Fz}}, WheelLoad{{0, 0, Fz}}, WheelLoad{{0, 0, Fz}}};
  const SweepResult v = run_sweep(model, {Motion::Heave, 0, 0, 1, {}, {}, {}}, opt);
  const PlanarHand h = planar_hand(0, 0, Fz);
  const double links = std::max({std::abs(h.t_T), std::abs(h.t_LF), std::abs(h.t_LA), std::abs(h.t_UF), std::abs(h.t_UA)});
  ASSERT_GT(std::abs(h.F_s), links);
  EXPECT_NEAR(test::value(v, 0, "link_force_max_fl"), links, tol);
}

// A load the members cannot carry stops the sweep at that step, naming the corner: on a
// parallelogram double wishbone (level arms) the upright moves straight up at static, so a
// level spring across that motion has motion ratio 0 there. A load that is not a number is
// refused.
TEST(MemberForces, ASweepWhoseMembersCannotCarryTheLoadSaysWhere) {
  Planar planar;
  planar.upper_pivot_y = 150, planar.upper_ball_y = 650;
  ModelSpec spec = planar.spec();
  for (Axle a : kAxles) {
    const double x0 = a == Axle::Front ? 0 : -2500;
    at(spec.axle(a).left, "NSMA_AttPnt") = {x0, 680, 250};
    at(spec.axle(a).left, "CHAS_AttPnt") = {x0, 400, 250};
  }
  const Model model = build_model(spec);
  SweepOptions opt;
  opt.load = {WheelLoad{{0, 0, 3000}}, WheelLoad{{0, 0, 3000}}, WheelLoad{{0, 0, 3000}}, WheelLoad{{0, 0, 3000}}};
  const SweepResult r = run_sweep(model, {Motion::Heave, -10, 10, 10, {}, {}, {}}, opt);
  ASSERT_FALSE(r.complete());
  EXPECT_EQ(r.rows, 0u);
  EXPECT_EQ(r.failures[0].message(),
            "heave +0 mm: corner fl: the members cannot carry the load: the spring cannot hold the corner in bump "
            "(motion ratio 0)");
  // Without the load the same sweep is complete.
  EXPECT_TRUE(run_sweep(model, {Motion::Heave, -10, 10, 10, {}, {}, {}}).complete());
  (*opt.load)[1].moment.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(opt.validate(), std::invalid_argument);
}

// The whole corner is balanced: the chassis takes the wheel's load (forces, and moments about
// the origin; the contact patch's load and the wheel centre's); a T-bar's drop link adds its
// pull, a couple on the chassis beside its pickups (a torsion bar's anchor) its moment. An axle
// with a U-bar is balanced as a whole: its tube is one body in two bearings, which take both
// sides' drop links.
void expect_balanced(const Model& model, const SolvedCar& car, std::initializer_list<Corner> corners,
                     const std::array<WheelLoad, 4>& loads, const std::array<CornerForces, 4>& f,
                     const Vec3& bar_force = Vec3::Zero(), const Vec3& bar_force_at = Vec3::Zero(),
                     const Vec3& couple = Vec3::Zero()) {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero(), expected_force = bar_force,
       expected_moment = bar_force_at.cross(bar_force) + couple;
  double scale = 1;
  for (Corner c : corners) {
    const int i = int(c);
    ASSERT_TRUE(f[i].problem.empty()) << f[i].problem;
    const CornerModel& m = model.corner(c);
    const Wrench w = wheel_wrench(m, car.input[i], car.pose[i], car.body, loads[i]);
    const Vec3 centre = car.body.to_ground(car.pose[i].upright().apply(m.wheel_centre));
    expected_force += loads[i].force + loads[i].centre_force;
    expected_moment += 1000 * loads[i].moment + car.body.to_ground(w.point).cross(loads[i].force) +
                       centre.cross(loads[i].centre_force);
    scale += loads[i].force.norm() + loads[i].centre_force.norm();
    for (const PickupForce& p : f[i].pickups) {
      const Vec3 rack = p.point == Point::CHAS_TiePnt ? Vec3(car.input[i].rack * m.rack_direction) : Vec3::Zero();
      force += p.force;
      moment += car.body.to_ground(m[p.point] + rack).cross(p.force);
    }
    EXPECT_LT(std::abs(f[i].unbalanced), 1e-9 * scale) << corner_name(c);
  }
  EXPECT_LT((force - expected_force).norm(), 1e-9 * scale) << corner_name(*corners.begin());
  EXPECT_LT((moment - expected_moment).norm(), 1e-9 * scale * 1000) << corner_name(*corners.begin());
}

TEST(MemberForces, EveryExampleCornerIsBalancedByItsPickups) {
  const WheelLoad cornering{{-800, 3000, 4200}, {15, -20, 40}};
  const WheelLoad traction{{0, -500, 3000}, {0, 0, 10}, {2000, 0, 0}};
  MotionState rolled;
  rolled[Motion::Roll] = 1.2;
  rolled[Motion::Steer] = 40;
  rolled[Motion::Heave] = -8;
  for (const std::string file : {"gt3/gt3.yaml", "macpherson/model.yaml", "fsae/model.yaml", "semi-trailing/model.yaml"}) {
    const Model model = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + file);
    for (const MotionState& state : {MotionState{}, rolled}) {
      SCOPED_TRACE(file);
      const SolvedCar car = solved(model, state);
      const std::array<WheelLoad, 4> loads{cornering, traction, traction, cornering};
      const std::array<CornerForces, 4> f = car_forces(model, car, loads);
      for (Axle a : kAxles) {
        const Corner l = corner_of(a, Side::Left), r = corner_of(a, Side::Right);
        if (model.spec.axle(a).bar.type == BarSpec::Type::UBar) {
          expect_balanced(model, car, {l, r}, loads, f);
        } else {
          expect_balanced(model, car, {l}, loads, f);
          expect_balanced(model, car, {r}, loads, f);
        }
      }
    }
  }
}

TEST(MemberForces, TBarCornersAreBalancedWithTheDropLinksPull) {
  const Model model = test::fsae_tbar();
  MotionState rolled;
  rolled[Motion::Roll] = 1.0;
  const SolvedCar car = solved(model, rolled);
  const WheelLoad load{{0, 2500, 3000}, Vec3::Zero()};
  const std::array<WheelLoad, 4> loads{load, load, load, load};
  const std::array<CornerForces, 4> f = car_forces(model, car, loads);
  TBarPose tbar;
  const auto bar = bar_loads(model, Axle::Front, car.pose[0], car.pose[1], tbar);
  ASSERT_TRUE(bar);
  // The T's balance: the links' pulls on it have no moment about its pivot axis (its heave is
  // free) and one about its shaft that the lever's twist stiffness holds: stiffness N m/deg is
  // 1000 N mm per pi/180 rad.
  const TBar& t = *model.tbar(Axle::Front);
  const Vec3 shaft = Eigen::AngleAxisd(tbar.heave, t.axis) * t.shaft;
  double about_axis = 0, about_shaft = 0;
  for (Corner c : {Corner::FL, Corner::FR}) {
    const BarLoad& b = (*bar)[int(side_of(c))];
    const Vec3 lower = car.pose[int(c)].apply(model.corner(c).body_point(t.lower));
    const Vec3 on_t = b.tension * (lower - b.link_end).normalized();
    about_axis += t.axis.dot((b.link_end - t.pivot).cross(on_t));
    about_shaft += shaft.dot((b.link_end - t.pivot).cross(on_t));
  }
  const double stiffness = 1000 * model.spec.axle(Axle::Front).bar.stiffness / (kPi / 180);
  EXPECT_NEAR(about_axis, 0, 1e-9 * std::abs(about_shaft));
  EXPECT_NEAR(about_shaft, stiffness * tbar.twist, 1e-9 * std::abs(about_shaft));
  for (Corner c : {Corner::FL, Corner::FR}) {
    const CornerModel& m = model.corner(c);
    const BarLoad& b = (*bar)[int(side_of(c))];
    // The T-bar pulls the link's lower end towards its upper end by the link's tension.
    const Vec3 lower = car.pose[int(c)].apply(m.body_point(model.tbar(Axle::Front)->lower));
    const Vec3 pull = car.body.rotation * ((b.link_end - lower).normalized() * b.tension);
    EXPECT_GT(std::abs(b.tension), 1.0) << "the rolled T-bar is twisted";
    expect_balanced(model, car, {c}, loads, f, pull, car.body.to_ground(lower));
  }
}

// Virtual work: for a small motion of the upright (any of its 6 freedoms), the load's work
// equals the sum of each constraint row's force times that row's change (the links' length
// changes, the strut's top mount off its axis; the ground row none), plus the spring's force
// times its length change.
// Central differences of the actual positions, relative 1e-6.
TEST(MemberForces, VirtualWorkOfTheLoadEqualsTheMembersForcesTimesTheirLengthChanges) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::string file : {"gt3/gt3.yaml", "macpherson/model.yaml"}) {
    const Model model = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + file);
    const SolvedCar car = solved(model);
    const CornerModel& m = model.corner(Corner::FL);
    const WheelLoad load{{u(rng) * 2000, u(rng) * 3000, 4000}, {u(rng) * 50, u(rng) * 50, u(rng) * 50}};
    const CornerForces f = forces(model, car, Corner::FL, load);
    ASSERT_TRUE(f.problem.empty());
    const Pose& pose = car.pose[0];
    const CornerInput& in = car.input[0];
    const Wrench w = wheel_wrench(m, in, pose, car.body, load);
    const Vec3 contact_static = pose.upright().rotation.inverse() * (w.point - pose.upright().translation);
    const CornerStatics s = corner_statics(m);
    const CornerStatics::Member& spring = s.members.item[std::size_t(s.spring)];
    for (int trial = 0; trial < 5; ++trial) {
      VecN delta(6);
      for (int k = 0; k < 6; ++k) delta[k] = u(rng) * (k < 3 ? 1e-3 : 1.0);
      const double h = 1e-4;
      const Pose plus = perturbed(m, pose, h * delta), minus = perturbed(m, pose, -h * delta);
      const Vec3 moved = plus.upright().apply(contact_static) - minus.upright().apply(contact_static);
      const double load_work = (w.force.dot(moved) + w.moment.dot(2 * h * delta.head<3>())) / (2 * h);
      const VecN rows = (residual(m, in, plus) - residual(m, in, minus)) / (2 * h);
      auto spring_length = [&](const Pose& p) { return (p.apply(spring.pa) - p.apply(spring.pb)).norm(); };
      VecN members = f.row;
      members[m.linkage.ground_row] = 0;  // the ground holds nothing: the load is the road's
      double member_work = members.dot(rows) + member(f, "spring") * (spring_length(plus) - spring_length(minus)) / (2 * h);
      EXPECT_NEAR(member_work, load_work, 1e-6 * (std::abs(load_work) + w.force.norm())) << file << " trial " << trial;
    }
  }
}

// A corner's poses solved h mm up and down in bump from the car's, and, per mm of bump, the work
// of a wrench on its upright and of the members' forces times their length changes (central
// differences of the actual positions).
struct BumpStep {
  std::array<Pose, 2> pose;
  double h = 0.01;
  double angle_rate(int body) const {  // rad/mm
    const std::size_t slot = std::size_t(body - kMaxBodies);
    return (pose[0].angle[slot] - pose[1].angle[slot]) / (2 * h);
  }
  double load_work(const Pose& at, const Wrench& w) const {
    const RigidPose& up = at.upright();
    const Vec3 contact_static = up.rotation.inverse() * (w.point - up.translation);
    const Vec3 moved = pose[0].upright().apply(contact_static) - pose[1].upright().apply(contact_static);
    const Eigen::AngleAxisd turn(pose[0].upright().rotation * pose[1].upright().rotation.inverse());
    return (w.force.dot(moved) + w.moment.dot(turn.angle() * turn.axis())) / (2 * h);
  }
  double member_work(const CornerStatics& s, const CornerForces& f) const {
    auto length = [&](const CornerStatics::Member& mb, const Pose& q) { return (q.apply(mb.pa) - q.apply(mb.pb)).norm(); };
    double work = 0;
    for (std::size_t k = 0; k < s.members.count; ++k)
      work += f.members.item[k].force * (length(s.members.item[k], pose[0]) - length(s.members.item[k], pose[1])) / (2 * h);
    return work;
  }
};
BumpStep bump_step(const CornerModel& m, const SolvedCar& car, int i) {
  BumpStep b{{car.pose[i], car.pose[i]}};
  for (int k = 0; k < 2; ++k) {
    CornerInput in = car.input[i];
    in.ground_offset += k == 0 ? b.h : -b.h;
    EXPECT_TRUE(solve_corner(m, in, b.pose[k]).ok()) << corner_name(m.corner);
  }
  return b;
}

// Along bump the rocker, rod, bar arm and drop link move with the upright: the load's work per
// mm equals the spring's force times its length change plus the bar's torque times the twist
// change (FSAE front: push rod, rocker, U-bar on the rockers; rear: pull rod on the upper arm,
// bar on the lower arm), from poses solved 0.01 mm up and down.
TEST(MemberForces, VirtualWorkAlongBumpThroughRockerAndBar) {
  const Model model = test::fsae();
  const SolvedCar car = solved(model);
  for (Corner c : {Corner::FL, Corner::RL}) {
    const CornerModel& m = model.corner(c);
    const int i = int(c);
    const WheelLoad load{{-300, 900, 1200}, {5, 0, 8}};
    const BarLoad bar{25'000, 0, Vec3::Zero()};  // N mm on this arm
    const CornerForces f = forces(model, car, c, load, bar);
    ASSERT_TRUE(f.problem.empty()) << f.problem;
    const Wrench w = wheel_wrench(m, car.input[i], car.pose[i], car.body, load);
    const BumpStep b = bump_step(m, car, i);
    // The tube's torque T on the arm does work T dangle on the mechanism, as the load does.
    const double member_work = b.member_work(corner_statics(m), f) - bar.torque * b.angle_rate(kBarArm);
    EXPECT_NEAR(member_work, b.load_work(car.pose[i], w), 1e-6 * w.force.norm()) << corner_name(c);
    EXPECT_NE(member(f, "drop_link"), 0.0);
  }
}

// A torsion bar on the rocker axis holds the corner by a torque T on the rocker (no spring
// member), from poses solved 0.01 mm up and down in bump. By hand: a vertical load F alone at
// the contact patch, which rises with the pad (1 mm per mm), does F of work per mm of bump, and
// T does T w, w the rocker's turn per mm from those poses: T = -F / w. Virtual work for a general
// load: its work per mm equals the members' forces times their length changes less T w, as for
// the U-bar's tube above.
TEST(MemberForces, ATorsionBarHoldsTheCornerByATorqueOnTheRocker) {
  const Model model = test::fsae_torsion_bars(20, 25);
  const SolvedCar car = solved(model);
  for (Corner c : {Corner::FL, Corner::RL}) {
    const CornerModel& m = model.corner(c);
    const int i = int(c);
    const BumpStep b = bump_step(m, car, i);
    const double turn_rate = b.angle_rate(kRocker);
    const CornerForces up = forces(model, car, c, WheelLoad{{0, 0, 1000}});
    ASSERT_TRUE(up.problem.empty()) << up.problem;
    EXPECT_FALSE(up.member("spring")) << corner_name(c);
    EXPECT_NEAR(up.torsion_bar_torque, -1000 / turn_rate / 1000, 1e-6 * std::abs(up.torsion_bar_torque)) << corner_name(c);

    const WheelLoad load{{-300, 900, 1200}, {5, 0, 8}};
    const CornerForces f = forces(model, car, c, load);
    ASSERT_TRUE(f.problem.empty()) << f.problem;
    const Wrench w = wheel_wrench(m, car.input[i], car.pose[i], car.body, load);
    const double member_work = b.member_work(corner_statics(m), f) - 1000 * f.torsion_bar_torque * turn_rate;
    EXPECT_NEAR(member_work, b.load_work(car.pose[i], w), 1e-6 * w.force.norm()) << corner_name(c);
    EXPECT_NE(f.torsion_bar_torque, 0.0);
  }
  // The rod's tension, which the kinematic motion above does not stretch: with it the whole
  // axle (one U-bar tube) is balanced by its pickups and the bars' anchors, where the chassis
  // takes -T about each rocker's axis CHAS_RocAx1->CHAS_RocAx2 besides the pickups: so the
  // pickups' moment is the loads' plus T along each axis (T is reported flipped on the right).
  const WheelLoad left{{-300, 900, 1200}, {5, 0, 8}}, right{{200, -700, 1500}, {-3, 2, 0}};
  const std::array<WheelLoad, 4> loads{left, right, right, left};
  const std::array<CornerForces, 4> f = car_forces(model, car, loads);
  for (Axle a : kAxles) {
    const Corner l = corner_of(a, Side::Left), r = corner_of(a, Side::Right);
    Vec3 couple = Vec3::Zero();
    for (Corner c : {l, r}) {
      const CornerModel& m = model.corner(c);
      const Vec3 axis = car.body.rotation * (m[Point::CHAS_RocAx2] - m[Point::CHAS_RocAx1]).normalized();
      couple += 1000 * m.side * f[int(c)].torsion_bar_torque * axis;  // flipped on the right
    }
    expect_balanced(model, car, {l, r}, loads, f, Vec3::Zero(), Vec3::Zero(), couple);
  }
}

// A third spring between the rockers (examples/fsae/model-third-spring.yaml: torsion bars at the
// front, coil-overs at the rear). By hand, symmetric vertical loads F at both contact patches of
// an axle, from poses solved 0.01 mm up and down: each corner's bump freedom z takes the power F
// per mm (the patch rises with the pad), its own spring's stiffness along it is c = k s^2 (s the
// spring's length change per mm; a torsion bar's k_t w^2, w the rocker's turn per mm) and the
// third spring's length changes by a per mm of each side's bump (the other side held). With
// U = c z_l^2 / 2 + c z_r^2 / 2 + k3 (a z_l + a z_r)^2 / 2 the balance per side is
// F = (c + k3 a^2) z + k3 a^2 z, so z = F / (c + 2 k3 a^2), the third spring's tension
// T3 = 2 k3 a z and each corner's spring holds the rest, F - T3 a: a coil's force (F - T3 a) / s,
// a torsion bar's torque -(F - T3 a) / w.
TEST(MemberForces, AThirdSpringSharesAHeaveLoadWithTheSpringsByTheirRates) {
  const Model model = test::fsae_third_spring();
  const SolvedCar car = solved(model);
  const double F = 1000;
  const std::array<CornerForces, 4> f = car_forces(model, car, {WheelLoad{{0, 0, F}}, WheelLoad{{0, 0, F}},
                                                                WheelLoad{{0, 0, F}}, WheelLoad{{0, 0, F}}});
  for (Axle a : kAxles) {
    const AxleSpec& spec = model.spec.axle(a);
    const Corner l = corner_of(a, Side::Left), r = corner_of(a, Side::Right);
    const CornerModel& m = model.corner(l);
    const BumpStep b = bump_step(m, car, int(l));
    const BodyPoint end = m.body_point(Point::ROCK_3rdPnt);
    const Vec3 other = car.pose[int(r)].apply(model.corner(r).body_point(Point::ROCK_3rdPnt));
    const double ratio = ((b.pose[0].apply(end) - other).norm() - (b.pose[1].apply(end) - other).norm()) / (2 * b.h);
    double c = 0, s = 0, w = 0;
    if (spec.torsion_bar_rate) {
      w = b.angle_rate(kRocker);
      c = 1000 * *spec.torsion_bar_rate / (kPi / 180) * w * w;
    } else {
      const CornerStatics st = corner_statics(m);
      const CornerStatics::Member& sp = st.members.item[std::size_t(st.spring)];
      auto length = [&](const Pose& q) { return (q.apply(sp.pa) - q.apply(sp.pb)).norm(); };
      s = (length(b.pose[0]) - length(b.pose[1])) / (2 * b.h);
      c = *spec.spring_rate * s * s;
    }
    const double k3 = *spec.third_spring.rate, z = F / (c + 2 * k3 * ratio * ratio), third = 2 * k3 * ratio * z;
    EXPECT_LT(third, -0.2 * F) << axle_name(a) << ": it shortens in bump, so pushes";
    for (Corner k : {l, r}) {
      ASSERT_TRUE(f[int(k)].problem.empty()) << f[int(k)].problem;
      EXPECT_NEAR(f[int(k)].third_spring, third, 1e-6 * F) << corner_name(k);
      if (spec.torsion_bar_rate)
        EXPECT_NEAR(f[int(k)].torsion_bar_torque, -(F - third * ratio) / w / 1000, 1e-6 * F) << corner_name(k);
      else
        EXPECT_NEAR(member(f[int(k)], "spring"), (F - third * ratio) / s, 1e-6 * F) << corner_name(k);
    }
  }
}

// Virtual work over a small heave of each axle (both pads 0.01 mm up and down) under unequal
// loads: the loads' work on both corners equals the members' forces times their length changes,
// the third spring's between the two rockers included, less the torsion bars' torques times
// their turns.
TEST(MemberForces, VirtualWorkOverAHeaveOfTheAxleWithTheThirdSpring) {
  const Model model = test::fsae_third_spring();
  const SolvedCar car = solved(model);
  const std::array<WheelLoad, 4> loads{WheelLoad{{-300, 900, 1200}, {5, 0, 8}}, WheelLoad{{200, -700, 1500}, {-3, 2, 0}},
                                       WheelLoad{{100, 600, 1700}, {0, 4, -6}}, WheelLoad{{-50, -400, 900}, {2, 0, 3}}};
  const std::array<CornerForces, 4> f = car_forces(model, car, loads);
  for (Axle a : kAxles) {
    const Corner l = corner_of(a, Side::Left), r = corner_of(a, Side::Right);
    std::array<BumpStep, 2> b{bump_step(model.corner(l), car, int(l)), bump_step(model.corner(r), car, int(r))};
    double load_work = 0, member_work = 0, scale = 0;
    std::array<Vec3, 2> end_up, end_down;
    for (int k = 0; k < 2; ++k) {
      const Corner c = k == 0 ? l : r;
      const CornerModel& m = model.corner(c);
      ASSERT_TRUE(f[int(c)].problem.empty()) << f[int(c)].problem;
      const Wrench w = wheel_wrench(m, car.input[int(c)], car.pose[int(c)], car.body, loads[int(c)]);
      load_work += b[k].load_work(car.pose[int(c)], w);
      scale += w.force.norm();
      member_work += b[k].member_work(corner_statics(m), f[int(c)]) -
                     1000 * m.side * f[int(c)].torsion_bar_torque * b[k].angle_rate(kRocker);
      end_up[k] = b[k].pose[0].apply(m.body_point(Point::ROCK_3rdPnt));
      end_down[k] = b[k].pose[1].apply(m.body_point(Point::ROCK_3rdPnt));
    }
    const double h = b[0].h;
    member_work += f[int(l)].third_spring * ((end_up[0] - end_up[1]).norm() - (end_down[0] - end_down[1]).norm()) / (2 * h);
    EXPECT_NE(f[int(l)].third_spring, 0.0) << axle_name(a);
    EXPECT_NEAR(member_work, load_work, 1e-6 * scale) << axle_name(a);
  }
}

// A torsion bar's torque is signed as rocker_angle, flipped on the right: equal on both sides.
TEST(MemberForces, MirroredLoadsGiveMirroredForces) {
  for (const Model& model : {test::gt3(), test::fsae(), test::fsae_torsion_bars(20, 25), test::fsae_third_spring(),
                             io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/semi-trailing/model.yaml")}) {
    const SolvedCar car = solved(model);
    const WheelLoad left{{-900, 2600, 3900}, {12, -30, 45}};
    // The mirror image (y -> -y): a force's y and a moment's x and z change sign.
    const WheelLoad right{{-900, -2600, 3900}, {-12, -30, -45}};
    const std::array<CornerForces, 4> f = car_forces(model, car, {left, right, left, right});
    for (Axle a : kAxles) {
      const CornerForces &l = f[int(corner_of(a, Side::Left))], &r = f[int(corner_of(a, Side::Right))];
      ASSERT_EQ(l.members.count, r.members.count);
      for (std::size_t k = 0; k < l.members.count; ++k)
        EXPECT_NEAR(l.members.item[k].force, r.members.item[k].force, 1e-9 * 3900) << l.members.item[k].name;
      for (const PickupForce& p : l.pickups)
        EXPECT_LT((mirror(p.force) - r.pickup(p.point)->force).norm(), 1e-9 * 3900) << p.name;
      EXPECT_NEAR(l.torsion_bar_torque, r.torsion_bar_torque, 1e-12 * 3900);
      EXPECT_NEAR(l.third_spring, r.third_spring, 1e-9 * 3900);
    }
  }
}

// A force on the upright at a link's outer end along that link is carried by that link alone.
TEST(MemberForces, ALoadAlongALinkGivesThatLinksForceAndNoOther) {
  const Model model = test::gt3();
  const SolvedCar car = solved(model);
  const CornerModel& m = model.corner(Corner::FL);
  const CornerStatics s = corner_statics(m);
  for (std::size_t k = 0; k < s.members.count; ++k) {
    const CornerStatics::Member& along = s.members.item[k];
    if (along.row < 0 && int(k) != s.spring) continue;
    const Vec3 a = car.pose[0].apply(along.pa), b = along.b == Point::CHAS_TiePnt
                                                      ? Vec3(along.pb.p + car.input[0].rack * m.rack_direction)
                                                      : car.pose[0].apply(along.pb);
    const double pull = 1234;  // N, outward: the link holds it in tension
    const Wrench w{a, pull * (a - b).normalized(), Vec3::Zero()};
    const CornerForces f = corner_forces(m, s, car.input[0], car.pose[0], car.body, car.report[0], w);
    for (std::size_t j = 0; j < f.members.count; ++j)
      EXPECT_NEAR(f.members.item[j].force, j == k ? pull : 0.0, 1e-9 * pull)
          << "load along " << along.name << ", " << f.members.item[j].name;
  }
}

// The statics' transposed solve (solver.hpp Factors::solve_transposed) on each of its paths: the
// factors the Jacobian's own, a nearby matrix's (refined), a far one's (its own LU instead). The
// expected value is another decomposition's (full-pivoting LU) of the same J^T x = b.
template <int bodies>
void check_transposed_solve() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random = [&](double scale) { return MatB<bodies>(MatB<bodies>::NullaryExpr([&] { return scale * u(rng); })); };
  const MatB<bodies> J = random(1) + 4 * MatB<bodies>::Identity();
  const VecB<bodies> b = VecB<bodies>::NullaryExpr([&] { return 1000 * u(rng); });
  const VecB<bodies> expected = J.transpose().fullPivLu().solve(b);
  for (const double off : {0.0, 1e-7, 0.3}) {
    Factors<bodies> f;
    f.jacobian = J;
    f.lu.compute(J + random(off));
    f.exact = off == 0;
    const VecB<bodies> x = f.solve_transposed(b);
    EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm()) << 6 * bodies << " rows, factors off by " << off;
  }
}

TEST(MemberForces, TheTransposedSolveIsExactOnEveryPath) {
  check_transposed_solve<1>();
  check_transposed_solve<2>();
  check_transposed_solve<3>();
}

}  // namespace
}  // namespace hardpoint
