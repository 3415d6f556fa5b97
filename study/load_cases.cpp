#include "study/load_cases.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "base/errors.hpp"
#include "io/load_case_file.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint::study {
namespace {

// The named cases' accelerations (G): lateral (positive: a left-hand turn), longitudinal
// (negative: braking), vertical.
struct Named {
  std::string_view name;
  double lateral, longitudinal, vertical;
};
constexpr Named kNamed[] = {{"cornering", 1.5, 0, 1}, {"braking", 0, -1.5, 1}, {"combined", 1.0, -1.0, 1}, {"bump", 0, 0, 3}};

// A named case from the steady-state loads (tire/load_transfer.hpp): braking at the contact
// patches (at the wheel centres with inboard brakes), traction at the wheel centres.
LoadCase named_case(const Model& model, const std::string& model_file, const Named& n, const LoadCaseRequest& a) {
  for (Axle ax : kAxles)
    if (!model.has(ax))
      throw InputError(fmt::format("{}: --case {}: a named case needs both axles (their tracks); give a load-case file",
                                   model_file, n.name));
  tire::Manoeuvre m = a.manoeuvre;
  m.lateral_g = a.lateral_g.value_or(n.lateral);
  m.longitudinal_g = a.longitudinal_g.value_or(n.longitudinal);
  m.vertical_g = a.vertical_g.value_or(n.vertical);
  if (a.lltd_front) m.lltd_front = *a.lltd_front;
  else if (m.lateral_g != 0) lltd_from_model(model, model_file, m.lltd_front);
  else m.lltd_front = 0.5;  // no lateral transfer to share
  const VehicleSpec& v = model.vehicle();
  const tire::Vehicle vehicle{v.mass, v.front_mass_fraction, v.cg_height, model.track(Axle::Front),
                              model.track(Axle::Rear), model.wheelbase()};
  const tire::Loads loads = [&] {
    try {
      return tire::steady_state_loads(vehicle, m);
    } catch (const std::domain_error& e) {
      throw InputError(fmt::format("--case {}: {}", n.name, e.what()));
    }
  }();
  const bool braking = m.longitudinal_g < 0;
  const tire::TireForces f =
      tire::steady_state_forces(vehicle, m, loads, braking ? v.brake_front_fraction : v.drive_front_fraction);
  const bool at_centre = !braking || a.inboard_brakes;
  LoadCase lc;
  lc.name = std::string(n.name);
  for (std::size_t i = 0; i < 4; ++i) {
    WheelLoad& w = lc.wheel[i];
    w.force = {at_centre ? 0.0 : f.fx[i], f.fy[i], f.fz[i]};
    if (at_centre) w.centre_force = {f.fx[i], 0, 0};
  }
  return lc;
}

}  // namespace

std::string named_load_cases() {
  std::vector<std::string_view> names;
  for (const Named& n : kNamed) names.push_back(n.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

std::vector<LoadCase> load_cases(const Model& model, const std::string& model_file, const LoadCaseRequest& a) {
  for (const Named& n : kNamed)
    if (a.cases == n.name) return {named_case(model, model_file, n, a)};
  std::error_code ec;
  if (!std::filesystem::exists(a.cases, ec))
    throw InputError(fmt::format("--case {}: no such file, and not a named case ({})", a.cases, named_load_cases()));
  return io::read_load_cases(a.cases, model.spec);
}

std::string lltd_from_model(const Model& model, const std::string& file, double& lltd) {
  for (Axle ax : kAxles)
    if (!model.spec.axle(ax).has_rates())
      throw InputError(fmt::format("{}: no {}.spring_rate: give --lltd-front, or spring rates on both axles for "
                                   "the LLTD from the roll stiffnesses",
                                   file, axle_name(ax)));
  SweepOptions opt;
  opt.columns = {"roll_stiffness_front", "roll_stiffness_rear"};
  const SweepResult r = static_position(model, opt);
  if (!r.complete() || r.rows == 0)
    throw InputError(fmt::format("{}: the static position cannot be solved: {}", file, r.failures[0].message()));
  const double front = r.at(0, *r.layout.find(opt.columns[0])), rear = r.at(0, *r.layout.find(opt.columns[1]));
  lltd = front / (front + rear);
  return fmt::format("the roll stiffnesses, front {:.1f} and rear {:.1f} N*m/deg", front, rear);
}

}  // namespace hardpoint::study
