// The compliant corner (kinematics/compliance.hpp): rigid is the kinematic pose bit for bit,
// doubling every stiffness halves the deflections, the equilibrium is the minimum of the total
// potential energy (NLopt on the same energy), a single bushing's compliance steer by hand, the
// A-arms' pivot bushings in torsion give the hand-computed wheel rate.
#include <gtest/gtest.h>
#include <nlopt.h>

#include <cmath>

#include "kinematics/compliance.hpp"
#include "kinematics/kc_rig.hpp"
#include "tests/kinematics/test_models.hpp"

namespace hardpoint {
namespace {

constexpr double kRigid = std::numeric_limits<double>::infinity();

// Bushings at every chassis pickup of the upright's links (and the tyre) of a spec's axles.
void add_bushings(ModelSpec& spec, double scale) {
  for (Axle a : kAxles) {
    AxleSpec& ax = spec.axle(a);
    ax.bushings.clear();
    for (Point p : bushing_points(ax.layout()))
      if (ax.layout().body(p) == kChassis) ax.bushings.push_back({std::string(ax.layout().name(p)), scale * Vec3(4000, 2500, 6000), Eigen::Matrix3d::Identity()});
    ax.tire = {scale * 300, scale * 200};
    if (ax.spring_rate) *ax.spring_rate *= scale;
    ax.bar.stiffness *= scale;
  }
}

struct Solved {
  Pose pose;
  SolveReport report;
  CompliantSolve compliant;
};

Solved compliant(const Model& model, Corner c, const CornerInput& in, const WheelLoad& load) {
  Solved s;
  s.report = solve_corner(model.corner(c), in, s.pose);
  EXPECT_TRUE(s.report.ok());
  const CornerCompliance k = corner_compliance(model, c);
  s.compliant = solve_compliant(model.corner(c), k, in, BodyPose{}, load, nullptr, s.pose, s.report);
  EXPECT_TRUE(s.compliant.converged) << s.compliant.problem;
  return s;
}

// Every number of the two poses equal (== on doubles: bit for bit but for the sign of zero).
bool same_bits(const Pose& a, const Pose& b) {
  auto same = [](const RigidPose& p, const RigidPose& q) {
    return p.rotation.coeffs() == q.rotation.coeffs() && p.translation == q.translation;
  };
  for (std::size_t i = 0; i < a.body.size(); ++i)
    if (!same(a.body[i], b.body[i])) return false;
  for (std::size_t i = 0; i < a.stage.size(); ++i)
    if (!same(a.stage[i], b.stage[i]) || a.angle[i] != b.angle[i]) return false;
  return true;
}

// With no bushing and a rigid tyre every row holds: along a heave sweep, solved step by step
// as a sweep does, the compliant equilibrium under a load is the kinematic pose itself.
// A spec's axles without their bushings and with rigid tyres.
ModelSpec rigid(ModelSpec spec) {
  for (Axle a : kAxles) {
    spec.axle(a).bushings.clear();
    spec.axle(a).tire = {};
  }
  return spec;
}

Model semi_trailing() { return io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/semi-trailing/model.yaml"); }

TEST(Compliance, RigidIsTheKinematicSweepBitForBit) {
  for (const auto& [model, corner] : {std::pair{test::gt3(), Corner::FL}, {build_model(rigid(test::fsae().spec)), Corner::FL},
                                      {build_model(rigid(semi_trailing().spec)), Corner::RL}}) {
    const CornerModel& m = model.corner(corner);
    const CornerCompliance k = corner_compliance(model, corner);
    ASSERT_TRUE(k.rigid);
    Pose pose;
    SolveReport rep = solve_corner(m, {}, pose);
    for (double z = -30; z <= 30; z += 5) {
      const CornerInput in{Vec3::UnitZ(), z, 0};
      rep = solve_corner(m, in, pose, {}, &rep);
      ASSERT_TRUE(rep.ok());
      Pose compliant = pose;
      const CompliantSolve s =
          solve_compliant(m, k, in, BodyPose{}, {{-2000, 3000, 500}, {0, 0, 40}, Vec3::Zero()}, nullptr, compliant, rep);
      EXPECT_TRUE(s.converged);
      EXPECT_EQ(s.iterations, 0);
      EXPECT_TRUE(same_bits(compliant, pose)) << "heave " << z;
    }
  }
}

// In the linear range (small loads) every deflection is the load over the stiffness: doubling
// every stiffness (bushings, tyre, spring, bar) halves the wheel's move and turn.
TEST(Compliance, DoublingEveryStiffnessHalvesEveryDeflection) {
  for (const auto& [file, corner] : {std::pair{"gt3/gt3.yaml", Corner::FL}, {"fsae/model.yaml", Corner::FL},
                                     {"macpherson/model.yaml", Corner::FL}, {"semi-trailing/model.yaml", Corner::RL}}) {
    const ModelSpec base = io::read_model_spec(std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + file);
    const WheelLoad load{{-30, 50, 40}, {0, 0, 2}, Vec3::Zero()};
    std::array<VecN, 2> move;
    for (int k = 0; k < 2; ++k) {
      ModelSpec spec = base;
      if (!spec.axle(axle_of(corner)).spring_rate) spec.axle(axle_of(corner)).spring_rate = 100;
      add_bushings(spec, k == 0 ? 1.0 : 2.0);
      const Model model = build_model(spec);
      Pose rigid;
      ASSERT_TRUE(solve_corner(model.corner(corner), {}, rigid).ok());
      const Solved s = compliant(model, corner, {}, load);
      // The upright's turn and its wheel centre's move from the kinematic pose.
      const Eigen::AngleAxisd turn(s.pose.upright().rotation * rigid.upright().rotation.inverse());
      const Vec3 c = model.corner(corner).wheel_centre;
      move[k] = VecN(6);
      move[k].head<3>() = turn.angle() * turn.axis();
      move[k].tail<3>() = s.pose.upright().apply(c) - rigid.upright().apply(c);
    }
    EXPECT_GT(move[0].tail<3>().norm(), 1e-3) << file;
    EXPECT_LT((move[1] - 0.5 * move[0]).norm(), 2e-3 * move[0].norm()) << file;
  }
}

// The total potential energy of the GT3 front-left corner with every row compliant (bushings at
// every link's chassis end, the tyre), a force at the wheel centre: the rows' elastic energy
// f^T C^-1 f / 2, the spring's k (L - L0)^2 / 2, the A-arms' pivot bushings' k a^2 / 2 (a the
// angle about the pivot axis between the planes through it and the ball joint, at design and
// now), less the load's work F.(c - c0); its minimum by NLopt (BOBYQA, no derivatives) over the
// upright's six freedoms from the kinematic pose.
struct Energy {
  const CornerModel* m;
  MatN stiffness;  // C^-1
  double spring, spring_length;
  Vec3 force;
  Pose start;
  struct Pivot {
    double k;  // N mm/rad
    Point pivot, aft, ball;
  };
  std::vector<Pivot> pivots;
  Eigen::Matrix3d turn = Eigen::Matrix3d::Zero();  // N mm/rad: a semi-trailing arm's bushings about every axis
  Pose at(const double* x) const {
    VecN d(6);
    for (int i = 0; i < 6; ++i) d[i] = x[i] * (i < 3 ? 1e-3 : 1.0);  // mrad and mm: one scale
    return perturbed(*m, start, d);
  }
  double operator()(const double* x) const {
    const Pose p = at(x);
    const VecN f = residual(*m, {}, p);
    const std::pair<Point, Point>& s = m->layout.spring;
    const double stretch = (p.apply(m->body_point(s.first)) - p.apply(m->body_point(s.second))).norm() - spring_length;
    const Vec3 moved = p.upright().apply(m->wheel_centre) - m->wheel_centre;
    double torsion = 0;
    for (const Pivot& a : pivots) {
      const Vec3 o = (*m)[a.pivot], axis = ((*m)[a.aft] - o).normalized();
      const Vec3 n0 = axis.cross((*m)[a.ball] - o), n = axis.cross(p.apply(m->body_point(a.ball)) - o);
      const double angle = std::atan2(axis.dot(n0.cross(n)), n0.dot(n));
      torsion += 0.5 * a.k * angle * angle;
    }
    const Eigen::AngleAxisd arm(p.upright().rotation);  // its turn from static: the static pose has none
    torsion += 0.5 * (arm.angle() * arm.axis()).dot(turn * (arm.angle() * arm.axis()));
    return 0.5 * f.dot(stiffness * f) + 0.5 * spring * stretch * stretch + torsion - force.dot(moved);
  }
};

// The corner's kinematic pose's neighbour of least energy by NLopt equals `equilibrium` to 1e-6
// of its move from the kinematic pose, in the wheel centre and the turn.
void expect_energy_minimum(Energy& e, const Pose& equilibrium) {
  ASSERT_TRUE(solve_corner(*e.m, {}, e.start).ok());
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, 6);
  nlopt_set_min_objective(
      opt, [](unsigned, const double* x, double*, void* data) { return (*static_cast<const Energy*>(data))(x); }, &e);
  nlopt_set_xtol_abs1(opt, 1e-11);
  nlopt_set_maxeval(opt, 200000);
  double x[6] = {0, 0, 0, 0, 0, 0}, value = 0;
  const nlopt_result result = nlopt_optimize(opt, x, &value);
  nlopt_destroy(opt);
  ASSERT_GT(result, 0);
  const Pose minimum = e.at(x);
  const Vec3 c = e.m->wheel_centre;
  const double deflection = (equilibrium.upright().apply(c) - c).norm();
  EXPECT_GT(deflection, 0.5);
  EXPECT_LT((minimum.upright().apply(c) - equilibrium.upright().apply(c)).norm(), 1e-6 * deflection);
  const double turn = equilibrium.upright().rotation.angularDistance(e.start.upright().rotation);
  EXPECT_GT(turn, 1e-4);
  EXPECT_LT(minimum.upright().rotation.angularDistance(equilibrium.upright().rotation), 1e-6 * turn);
}

TEST(Compliance, EquilibriumIsTheMinimumOfTheTotalPotentialEnergy) {
  ModelSpec spec = test::gt3().spec;
  spec.axle(Axle::Front).spring_rate = 120;
  add_bushings(spec, 1.0);
  // The same about every axis, so about the pivot axis too: N m/deg.
  const double lower = 50, upper = 30;
  for (BushingSpec& b : spec.axle(Axle::Front).bushings)
    if (b.point == "CHAS_LowFor" || b.point == "CHAS_UppAft")
      b.rotational = Vec3::Constant(b.point == "CHAS_LowFor" ? lower : upper);
  const Model model = build_model(spec);
  const WheelLoad load{Vec3::Zero(), Vec3::Zero(), {-1500, 2500, 1200}};
  const Solved s = compliant(model, Corner::FL, {}, load);
  const CornerCompliance k = corner_compliance(model, Corner::FL);
  const double per_rad = 1000 / rad(1);  // N mm/rad per N m/deg
  Energy e{&model.corner(Corner::FL), k.rows.inverse(), 120, k.spring_length, load.centre_force, {},
           {{lower * per_rad, Point::CHAS_LowFor, Point::CHAS_LowAft, Point::UPRI_LowPnt},
            {upper * per_rad, Point::CHAS_UppFor, Point::CHAS_UppAft, Point::UPRI_UppPnt}}};
  expect_energy_minimum(e, s.pose);
}

// The semi-trailing arm on translational bushings at both pivots (the second's stiffness along
// the axis unused: its point slides on it), turning in them against their rotational
// stiffness about every axis (both bushings' in hardpoint coordinates summed, the arm's turn
// from static as a rotation vector), and the tyre; a force at the wheel centre.
TEST(Compliance, SemiTrailingArmEquilibriumIsTheMinimumOfTheTotalPotentialEnergy) {
  ModelSpec spec = semi_trailing().spec;
  add_bushings(spec, 1.0);
  const Vec3 front(40, 60, 25), aft(30, 20, 50);  // N m/deg about x, y, z
  for (BushingSpec& b : spec.axle(Axle::Rear).bushings) b.rotational = b.point == "CHAS_ArmFor" ? front : aft;
  const Model model = build_model(spec);
  const WheelLoad load{Vec3::Zero(), Vec3::Zero(), {-1500, 2500, 1200}};
  const Solved s = compliant(model, Corner::RL, {}, load);
  const CornerCompliance k = corner_compliance(model, Corner::RL);
  const double per_rad = 1000 / rad(1);  // N mm/rad per N m/deg
  Energy e{&model.corner(Corner::RL), k.rows.inverse(), *spec.axle(Axle::Rear).spring_rate, k.spring_length,
           load.centre_force, {}, {}, Eigen::Matrix3d((front + aft).asDiagonal()) * per_rad};
  expect_energy_minimum(e, s.pose);
}

// The planar double wishbone with a vertical steering axis through (0, 700) (upper ball joint
// above the lower one): under a moment Mz the upright turns about it, held by the tie rod at
// x = 150 alone; its force 1000 Mz / 150 N stretches a bushing of k N/mm along the rod (y) at
// CHAS_TiePnt by t / k, turning the upright by t / (150 k) rad: toe out, so the compliance
// steer is -1000 / (150^2 k) rad per N m.
TEST(Compliance, ASingleBushingGivesTheHandComputedComplianceSteer) {
  test::Planar planar;
  planar.upper_ball_y = planar.lower_ball_y;
  ModelSpec spec = planar.spec();
  const double k = 800;  // N/mm
  spec.axle(Axle::Front).bushings = {{"CHAS_TiePnt", Vec3(kRigid, k, kRigid), Eigen::Matrix3d::Identity()}};
  const Model model = build_model(spec);
  const double mz = 2;  // N m
  std::array<double, 2> toe{};
  for (int i = 0; i < 2; ++i) {
    const Solved s = compliant(model, Corner::FL, {}, {Vec3::Zero(), {0, 0, i == 0 ? mz : -mz}, Vec3::Zero()});
    toe[i] = toe_deg(model.corner(Corner::FL), s.pose);
  }
  const double hand = -deg(1000.0 / (150.0 * 150.0 * k));  // deg per N m
  EXPECT_NEAR((toe[0] - toe[1]) / (2 * mz), hand, 1e-6 * std::abs(hand));
}

// A load the compliant linkage cannot hold is reported, not returned as an equilibrium.
TEST(Compliance, ALoadTooLargeIsReported) {
  ModelSpec spec = test::gt3().spec;
  add_bushings(spec, 1e-3);  // 4 N/mm bushings
  const Model model = build_model(spec);
  Pose pose;
  const SolveReport rep = solve_corner(model.corner(Corner::FL), {}, pose);
  const CompliantSolve s = solve_compliant(model.corner(Corner::FL), corner_compliance(model, Corner::FL), {},
                                           BodyPose{}, {{0, 5e7, 0}, Vec3::Zero(), Vec3::Zero()}, nullptr, pose, rep);
  EXPECT_FALSE(s.converged);
  EXPECT_FALSE(s.problem.empty());
}

const KcGradient& gradient(const KcResult& r, std::string_view name) {
  for (const KcGradient& g : r.summary)
    if (g.name == name) return g;
  throw std::logic_error(std::string(name));
}

KcOptions small_steps() {
  KcOptions o;
  o.bump = 0.2, o.bump_step = 0.1, o.roll = 0.02, o.roll_step = 0.01;
  return o;
}

// Pads raised by z give the corner the input a body lowered by z does: the rig's bump steer on
// the rigid GT3 is the heave sweep's toe over the wheel's travel relative to the body; nothing
// gives under lateral force, and the contact patch is rigid sideways.
TEST(KcRig, RigidBumpSteerIsTheKinematicSweepsAndNothingGives) {
  for (const Model& model : {test::gt3(), build_model(rigid(test::fsae().spec))}) {
    const KcResult r = kc_rig(model, small_steps());
    ASSERT_FALSE(r.failure) << r.failure->message();
    const SweepResult s = run_sweep(model, {Motion::Heave, -0.1, 0.1, 0.1, {}, {}, {}});
    ASSERT_EQ(s.rows, 3u);
    for (Corner c : kCorners) {
      const std::string k(corner_name(c));
      auto travel = [&](std::size_t i) { return test::value(s, i, "wheel_centre_z_" + k) - test::value(s, i, "heave_mm"); };
      const double sweep = (test::value(s, 2, "toe_" + k) - test::value(s, 0, "toe_" + k)) / (travel(2) - travel(0));
      EXPECT_NEAR(gradient(r, "kc_bump_steer").value[std::size_t(c)], sweep, 1e-9) << k;
      EXPECT_EQ(gradient(r, "kc_lateral_steer").value[std::size_t(c)], 0) << k;
      EXPECT_TRUE(std::isinf(gradient(r, "kc_lateral_stiffness").value[std::size_t(c)])) << k;
    }
  }
}

// With rigid links the rig's rates are the kinematic ones in series with the tyres. The
// channels' wheel rate W = k MR^2 takes the spring's force to the wheel centre (MR per mm of its
// rise); the pad pushes at the contact patch, and the centre rises `rise` mm per mm of the patch's
// rise, so the pad's force per mm of the wheel centre's travel is W rise, per mm of the pad's
// own travel W rise^2, and with the tyre 1 / (1 / (W rise^2) + 1 / k_tyre). The axle's roll
// stiffness likewise: 1 / (1 / (K rise^2) + 1 / K_tyres), K_tyres = k_tyre track^2 / 2 per rad
// (both tyres at half the track). `rise` from a heave sweep: the wheel centre's travel relative
// to the body per mm of the ground's. FSAE, whose K includes its U-bars (docs/channels.md),
// FSAE with T-bars, whose K includes the T's twist (its heave is free: nothing in heave), and
// FSAE with torsion bars on the rockers, whose W is 1000 k_t (pi/180) (d rocker/d wheel)^2, and
// FSAE with third springs between the rockers (and torsion bars at the front), whose W in heave
// has the third spring's share k3 a (a_l + a_r) and whose K in roll none (symmetric car).
TEST(KcRig, RideAndRollRatesAreTheKinematicRatesInSeriesWithTheTyres) {
  for (const Model& base : {test::fsae(), test::fsae_tbar(), test::fsae_torsion_bars(20, 25), test::fsae_third_spring()}) {
    ModelSpec spec = rigid(base.spec);
    const double k_tyre = 110;
    for (Axle a : kAxles) spec.axle(a).tire.vertical = k_tyre;
    const Model model = build_model(spec);
    const std::string name = model.spec.name;
    const KcResult r = kc_rig(model, small_steps());
    ASSERT_FALSE(r.failure) << r.failure->message();
    const SweepResult s = run_sweep(model, {Motion::Heave, -0.01, 0.01, 0.01, {}, {}, {}});
    ASSERT_EQ(s.rows, 3u);
    std::array<double, 4> rise{};
    for (Corner c : kCorners) {
      const std::string k(corner_name(c));
      auto travel = [&](std::size_t i) { return test::value(s, i, "wheel_centre_z_" + k) - test::value(s, i, "heave_mm"); };
      rise[std::size_t(c)] = -(travel(2) - travel(0)) / 0.02;
      const double wheel = test::value(s, 1, "wheel_rate_heave_" + k), x = rise[std::size_t(c)];
      EXPECT_NEAR(gradient(r, "kc_wheel_rate").value[std::size_t(c)], wheel * x, 1e-4 * wheel) << name << " " << k;
      EXPECT_NEAR(gradient(r, "kc_ride_rate").value[std::size_t(c)], 1 / (1 / (wheel * x * x) + 1 / k_tyre), 1e-4 * wheel)
          << name << " " << k;
    }
    for (Axle a : kAxles) {
      const double x = rise[std::size_t(corner_of(a, Side::Left))];
      const double roll = test::value(s, 1, fmt::format("roll_stiffness_{}", axle_name(a)));
      const double track = model.track(a), tyres = k_tyre * track * track / 2 / 1000 * (kPi / 180);  // N m/deg
      EXPECT_NEAR(gradient(r, "kc_roll_stiffness").value[std::size_t(a)], 1 / (1 / (roll * x * x) + 1 / tyres), 1e-4 * roll)
          << name << " " << axle_name(a);
    }
  }
}

// A parallelogram double wishbone (both arms 500 mm, level and parallel): the upright moves
// without turning, its contact patch rising L cos(a) da as the arms turn by a together. With no
// spring, a rigid tyre and pivot bushings resisting the arms' turn by k_t (N mm/rad, both arms
// summed), virtual work gives the pad force F = k_t a / (L cos a): F per mm of wheel travel at the
// design position k_t / L^2. A bushing's stiffness about the pivot axis X is krx cos^2 b +
// kry sin^2 b for a frame turned by b about z: lower 60 + 40 N m/deg, upper 20 cos^2 30 +
// 30 sin^2 30 = 22.5 N m/deg.
TEST(Compliance, ArmPivotBushingsInTorsionGiveTheHandComputedWheelRate) {
  test::Planar planar;
  planar.upper_pivot_y = 150, planar.upper_ball_y = 650;
  ModelSpec spec = planar.spec();
  const Vec3 rigid = Vec3::Constant(kRigid);
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(rad(30), Vec3::UnitZ()).toRotationMatrix();
  for (Axle a : kAxles)
    spec.axle(a).bushings = {{"CHAS_LowFor", rigid, Eigen::Matrix3d::Identity(), Vec3(60, 0, 0)},
                             {"CHAS_LowAft", rigid, Eigen::Matrix3d::Identity(), Vec3(40, 7, 9)},
                             {"CHAS_UppFor", rigid, turned, Vec3(20, 30, 0)}};
  const Model model = build_model(spec);
  const KcResult r = kc_rig(model, small_steps());
  ASSERT_FALSE(r.failure) << r.failure->message();
  const double k_t = (60 + 40 + 22.5) * 1000 / rad(1), hand = k_t / (500.0 * 500.0);  // N/mm
  for (Corner c : kCorners) {
    EXPECT_NEAR(gradient(r, "kc_wheel_rate").value[std::size_t(c)], hand, 1e-6 * hand) << corner_name(c);
    EXPECT_NEAR(gradient(r, "kc_ride_rate").value[std::size_t(c)], hand, 1e-6 * hand) << corner_name(c);
    EXPECT_NEAR(gradient(r, "kc_bump_camber").value[std::size_t(c)], 0, 1e-12) << corner_name(c);
  }
}

// The semi-trailing example's rear, no spring, a rigid tyre, its arm turning in pivot bushings
// stiff only in torsion about the pivot axis (their x axes along it): k_t = 60 + 40 N m/deg. The
// arm turns by theta about a = (P2 - P1) / |P2 - P1|, P1 = CHAS_ArmFor (-2250, 560, 310), P2 =
// CHAS_ArmAft (-2370, 210, 290), |P2 - P1| = 370.54; the wheel centre W = (-2565, 710, 304)
// rises at (a x (W - P1)).z = ((-120) 150 - (-350)(-315)) / 370.54 = -346.11 mm/rad, and so
// does the contact patch (zero camber at design: the lowest point's height changes only with
// the centre's). Virtual work: F dz = k_t theta dtheta, so F per mm of wheel travel at the
// design position is k_t / 346.11^2 (k_t in N mm/rad): 47.8 N/mm.
TEST(Compliance, SemiTrailingArmPivotBushingsInTorsionGiveTheHandComputedWheelRate) {
  ModelSpec spec = rigid(semi_trailing().spec);
  AxleSpec& rear = spec.axle(Axle::Rear);
  rear.spring_rate.reset();
  const Vec3 P1(-2250, 560, 310), P2(-2370, 210, 290), W(-2565, 710, 304), a = (P2 - P1).normalized();
  Eigen::Matrix3d along;  // x along the axis, z across it: (0, -20, 350) . (-120, -350, -20) = 0
  along.col(0) = a;
  along.col(2) = Vec3(0, -20, 350).normalized();
  along.col(1) = along.col(2).cross(along.col(0));
  const Vec3 rigid_translation = Vec3::Constant(kRigid);
  rear.bushings = {{"CHAS_ArmFor", rigid_translation, along, Vec3(60, 0, 0)},
                   {"CHAS_ArmAft", rigid_translation, along, Vec3(40, 0, 0)}};
  const Model model = build_model(spec);
  const KcResult r = kc_rig(model, small_steps());
  ASSERT_FALSE(r.failure) << r.failure->message();
  const double rise = a.cross(W - P1).z();
  EXPECT_NEAR(rise, -128250 / 370.54, 0.01);
  const double k_t = 100 * 1000 / rad(1), hand = k_t / (rise * rise);  // N/mm
  for (Corner c : {Corner::RL, Corner::RR}) {
    EXPECT_NEAR(gradient(r, "kc_wheel_rate").value[std::size_t(c)], hand, 1e-6 * hand) << corner_name(c);
    EXPECT_NEAR(gradient(r, "kc_ride_rate").value[std::size_t(c)], hand, 1e-6 * hand) << corner_name(c);
  }
}

// The model file carries the compliance keys both ways (an optimizer writes its best design).
TEST(Compliance, TheModelFileWritesAndReadsBushingsAndTyre) {
  ModelSpec spec = test::gt3().spec;
  spec.axle(Axle::Front).bushings = {{"CHAS_LowFor", Vec3(3000, kRigid, 1500),
                                      Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix(), Vec3(12.5, 0, 0.3)}};
  spec.axle(Axle::Rear).tire = {280, kRigid};
  const std::string file = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/compliance.yaml";
  io::write_model_spec(spec, file);
  const ModelSpec back = io::read_model_spec(file);
  ASSERT_EQ(back.axle(Axle::Front).bushings.size(), 1u);
  const BushingSpec& b = back.axle(Axle::Front).bushings[0];
  EXPECT_EQ(b.point, "CHAS_LowFor");
  EXPECT_EQ(b.stiffness, Vec3(3000, kRigid, 1500));
  EXPECT_EQ(b.rotational, Vec3(12.5, 0, 0.3));
  EXPECT_LT((b.axes - spec.axle(Axle::Front).bushings[0].axes).norm(), 1e-15);
  EXPECT_EQ(back.axle(Axle::Rear).tire.vertical, 280);
  EXPECT_EQ(back.axle(Axle::Rear).tire.lateral, kRigid);
  EXPECT_TRUE(back.axle(Axle::Rear).bushings.empty());
  EXPECT_EQ(back.axle(Axle::Front).tire.vertical, kRigid);
}

}  // namespace
}  // namespace hardpoint
