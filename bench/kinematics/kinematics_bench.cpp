// corner_step_ns: one corner, one sweep step (solve from the previous step plus every
// channel); corner_step_macpherson_ns the same for a MacPherson strut corner;
// corner_step_pushrod_ns for the FSAE front corner (push rod, rocker, U-bar on the rocker);
// corner_step_fivelink_ns for the five-link rear corner of examples/five-link (its steering axis
// from the links' rotations at every step); solid_axle_step_ns a whole solid axle's step (below). vehicle_evaluation_us: the whole GT3 car through the four motions of the case
// study, every channel (steering ratios included). tbar_step_ns: one axle's T-bar solve.
// member_forces_step_ns: the member forces of the GT3 front-left corner at a solved pose
// (kinematics/forces.hpp), for a contact-patch load. compliant_step_us: one compliant
// equilibrium of that corner with bushings at its five chassis pickups and a compliant tyre,
// under cornering and braking loads, from its kinematic pose (kinematics/compliance.hpp).
// kc_rig_ms: the K&C rig's whole event set (kinematics/kc_rig.hpp) on the GT3 car with those
// bushings and tyres on both axles.
#include <benchmark/benchmark.h>

#include "io/model_file.hpp"
#include "kinematics/compliance.hpp"
#include "kinematics/kc_rig.hpp"
#include "kinematics/forces.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint {
namespace {

const Model& gt3() {
  static const Model m = io::load_model(HARDPOINT_SOURCE_DIR "/examples/gt3/gt3.yaml");
  return m;
}

void step_corner(benchmark::State& state, const Model& model, Corner corner = Corner::FL) {
  const CornerModel& m = model.corner(corner);
  Pose pose;
  const BodyPose body;
  SolveReport rep;
  double offset = 0;
  for (auto _ : state) {
    // Alternate between two heave steps 5 mm apart, so every solve starts one step away,
    // from the previous solve's tangent as in a sweep.
    offset = offset == 0 ? 5 : 0;
    const CornerInput in{Vec3::UnitZ(), offset, 0};
    rep = solve_corner(m, in, pose, {}, &rep);
    const CornerGeometry g = corner_geometry(m, in, pose, body, rep);
    CornerChannels ch = corner_channels(model, m, g, toe_deg(m, pose));
    benchmark::DoNotOptimize(ch);
  }
}

void corner_step(benchmark::State& state) { step_corner(state, gt3()); }
void corner_step_macpherson(benchmark::State& state) {
  static const Model m = io::load_model(HARDPOINT_SOURCE_DIR "/examples/macpherson/model.yaml");
  step_corner(state, m);
}
void corner_step_pushrod(benchmark::State& state) {
  static const Model m = io::load_model(HARDPOINT_SOURCE_DIR "/examples/fsae/model.yaml");
  step_corner(state, m);
}
void corner_step_fivelink(benchmark::State& state) {
  static const Model m = io::load_model(HARDPOINT_SOURCE_DIR "/examples/five-link/model.yaml");
  step_corner(state, m, Corner::RL);
}
BENCHMARK(corner_step_macpherson);
BENCHMARK(corner_step_pushrod);
BENCHMARK(corner_step_fivelink);
BENCHMARK(corner_step);

// solid_axle_step_ns: the truck's four-link rear with its Panhard rod (examples/truck, redundant
// links: least squares), one sweep step as step_corner's: the solve from the other step, 5 mm
// of heave away, and every channel (the rates included).
void solid_axle_step(benchmark::State& state) {
  static const Model model = io::load_model(HARDPOINT_SOURCE_DIR "/examples/truck/model.yaml");
  const SolidAxleModel& m = *model.solid_axle(Axle::Rear);
  Pose pose = solid_axle_static_pose(m);
  const BodyPose body;
  double offset = 0;
  for (auto _ : state) {
    offset = offset == 0 ? 5 : 0;
    const CornerInput in{Vec3::UnitZ(), offset, 0};
    const SolidAxleReport r = solve_solid_axle(m, in, pose);
    SolidAxleChannels ch = solid_axle_channels(m, in, pose, body, r, model.wheelbase(), model.vehicle());
    benchmark::DoNotOptimize(ch);
  }
}
BENCHMARK(solid_axle_step);

// One T-bar solve (the FSAE T-bar car's front axle, kinematics/tbar.hpp), its rates and
// points included, alternating between the corners solved at heave 0 and 5 mm as in a sweep.
void tbar_step(benchmark::State& state) {
  static const Model model = io::load_model(HARDPOINT_SOURCE_DIR "/examples/fsae/model-tbar.yaml");
  std::array<std::array<CornerGeometry, 2>, 2> at;  // [heave step][side]
  for (int k = 0; k < 2; ++k)
    for (Side s : {Side::Left, Side::Right}) {
      const CornerModel& m = model.corner(corner_of(Axle::Front, s));
      Pose pose;
      const CornerInput in{Vec3::UnitZ(), 5.0 * k, 0};
      const SolveReport rep = solve_corner(m, in, pose);
      at[k][int(s)] = corner_geometry(m, in, pose, BodyPose{}, rep);
    }
  TBarPose pose;
  Eigen::Vector2d misfit;
  int k = 0;
  for (auto _ : state) {
    k = 1 - k;
    std::array<CornerGeometry, 2> g = at[k];
    benchmark::DoNotOptimize(solve_axle_tbar(*model.tbar(Axle::Front), BodyPose{}, pose, g[0], g[1], misfit));
    benchmark::DoNotOptimize(g[0].bar_rate);
  }
}
BENCHMARK(tbar_step);

// Alternates between two poses 5 mm apart, each solved from the other as a sweep steps.
void member_forces_step(benchmark::State& state) {
  const CornerModel& m = gt3().corner(Corner::FL);
  const CornerStatics statics = corner_statics(m);
  std::array<Pose, 2> pose;
  std::array<SolveReport, 2> rep;
  std::array<CornerInput, 2> in{CornerInput{Vec3::UnitZ(), 0, 0}, CornerInput{Vec3::UnitZ(), 5, 0}};
  const SolveReport rest = solve_corner(m, in[0], pose[0]);
  pose[1] = pose[0];
  rep[1] = solve_corner(m, in[1], pose[1], {}, &rest);
  pose[0] = pose[1];
  rep[0] = solve_corner(m, in[0], pose[0], {}, &rep[1]);
  const BodyPose body;
  const WheelLoad load{{-1500, 4200, 6000}, {0, 0, 30}, Vec3::Zero()};
  int k = 0;
  for (auto _ : state) {
    k = 1 - k;
    const Wrench w = wheel_wrench(m, in[k], pose[k], body, load);
    const CornerForces f = corner_forces(m, statics, in[k], pose[k], body, rep[k], w);
    benchmark::DoNotOptimize(f.members.item[0].force);
  }
}
BENCHMARK(member_forces_step);

// GT3 with bushings at the chassis pickups of the links holding the uprights, tyres and springs.
const Model& compliant_gt3() {
  static const Model model = [] {
    ModelSpec spec = gt3().spec;
    for (Axle a : kAxles) {
      AxleSpec& axle = spec.axle(a);
      for (const char* p : {"CHAS_LowFor", "CHAS_LowAft", "CHAS_UppFor", "CHAS_UppAft", "CHAS_TiePnt"})
        axle.bushings.push_back({p, Vec3(4000, 2500, 6000), Eigen::Matrix3d::Identity()});
      axle.tire = {300, 200};
      axle.spring_rate = 120;
    }
    return build_model(spec);
  }();
  return model;
}

void compliant_step(benchmark::State& state) {
  const Model& model = compliant_gt3();
  const CornerModel& m = model.corner(Corner::FL);
  const CornerCompliance k = corner_compliance(model, Corner::FL);
  Pose rest;
  const SolveReport rep = solve_corner(m, {}, rest);
  const WheelLoad load{{-1500, 3000, 0}, {0, 0, 40}, Vec3::Zero()};
  for (auto _ : state) {
    Pose pose = rest;
    const CompliantSolve s = solve_compliant(m, k, {}, BodyPose{}, load, nullptr, pose, rep);
    benchmark::DoNotOptimize(s.iterations);
    benchmark::DoNotOptimize(pose.body[0].translation);
  }
}
BENCHMARK(compliant_step)->Unit(benchmark::kMicrosecond);

void kc_rig_events(benchmark::State& state) {
  for (auto _ : state) {
    const KcResult r = kc_rig(compliant_gt3());
    benchmark::DoNotOptimize(r.summary.data());
  }
}
BENCHMARK(kc_rig_events)->Unit(benchmark::kMillisecond);

void vehicle_evaluation(benchmark::State& state) {
  const Model& model = gt3();
  const SweepSpec sweeps[] = {{Motion::Heave, -50, 50, 5, {}, {}, {}},
                              {Motion::Roll, -1.5, 1.5, 0.25, {}, {}, {}},
                              {Motion::Pitch, -1, 1, 0.25, {}, {}, {}},
                              {Motion::Steer, -270, 270, 10, {}, {}, {}}};
  std::array<SweepResult, 4> out;
  const SweepOptions opt;
  for (auto _ : state)
    for (int i = 0; i < 4; ++i) {
      run_sweep(model, sweeps[i], opt, out[i]);
      benchmark::DoNotOptimize(out[i].values.data());
    }
}
BENCHMARK(vehicle_evaluation)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hardpoint

BENCHMARK_MAIN();
