// `hardpoint forces` (member forces at a pose for load cases) and `hardpoint kc` (the K&C rig):
// docs/forces.md.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "cli/commands.hpp"
#include "cli/load_cases.hpp"
#include "cli/options.hpp"
#include "cli/output.hpp"
#include "io/forces_table.hpp"
#include "io/kc_table.hpp"
#include "kinematics/drawing.hpp"
#include "io/table.hpp"
#include "report/forces_page.hpp"
#include "report/kc_page.hpp"

namespace hardpoint::cli {
namespace {

struct ForcesArgs {
  std::string model;
  CaseArgs load;
  std::vector<std::string> motions;
  bool quiet = false;
  std::string csv, json, plot;
};

// --motion NAME=VALUE, each motion at most once.
MotionState pose_from(const std::vector<std::string>& motions) {
  MotionState s;
  std::array<bool, 4> given{};
  for (const std::string& m : motions) {
    const auto eq = m.find('=');
    const auto motion = motion_from_name(m.substr(0, eq));
    if (!motion || eq == std::string::npos)
      throw std::invalid_argument(fmt::format("--motion {}: expected NAME=VALUE, NAME one of heave, roll, pitch, steer", m));
    if (given[int(*motion)]) throw std::invalid_argument(fmt::format("--motion {}: {} is given twice", m, motion_name(*motion)));
    given[int(*motion)] = true;
    s[*motion] = parse_number(m.substr(eq + 1), "--motion " + m);
  }
  return s;
}

std::string pose_text(const MotionState& s) {
  return fmt::format("heave {:g} mm, roll {:g} deg, pitch {:g} deg, steer {:g} deg", s[Motion::Heave],
                     s[Motion::Roll], s[Motion::Pitch], s[Motion::Steer]);
}

// A solid axle's members and pickups: the per-side ones under their corner, the central ones
// under the axle.
void print_solid_axle(const SolidAxleModel& m, const SolidAxleForces& f, const People& say) {
  const std::array<std::string_view, 3> where{axle_place(m.axle, Side::Left), axle_place(m.axle, Side::Right),
                                              axle_place(m.axle, std::nullopt)};
  std::vector<std::string> rows;
  std::map<std::string, std::array<std::string, 3>> cells;
  auto cell = [&](const std::string& row, std::string_view at, std::string text) {
    if (!cells.count(row)) rows.push_back(row);
    cells[row][std::size_t(std::find(where.begin(), where.end(), at) - where.begin())] = std::move(text);
  };
  for (const AxleMemberForce& x : f.members) cell(std::string(x.name), x.where, fmt::format("{:.1f}", x.force + 0.0));
  for (const AxlePickupForce& p : f.pickups)
    cell(fmt::format("|{}| [N]", axle_point_name(p.point)), p.where, fmt::format("{:.1f}", p.force.norm()));
  if (m.spec.lateral == LateralLocator::Watt) cell("|AXLE_WatPiv| [N]", where[2], fmt::format("{:.1f}", f.watt_pivot.norm()));
  say("\n{} axle, {} [N, tension +]\n{:<26}{:>12}{:>12}{:>12}\n", axle_name(m.axle), axle_layout_name(m.spec.links, m.spec.lateral),
      "member", where[0], where[1], where[2]);
  for (const std::string& r : rows) {
    const auto& v = cells[r];
    say("{:<26}{:>12}{:>12}{:>12}\n", r, v[0].empty() ? "-" : v[0], v[1].empty() ? "-" : v[1], v[2].empty() ? "-" : v[2]);
  }
}

// A table per case: members (tension +) and pickup reactions' sizes by corner.
void print_case(const Model& model, const CaseForces& c, const People& say) {
  std::vector<std::string> rows;
  std::map<std::string, std::array<std::string, 4>> cells;
  auto cell = [&](const std::string& row, Corner k, std::string text) {
    if (!cells.count(row)) rows.push_back(row);
    cells[row][std::size_t(k)] = std::move(text);
  };
  for (Corner k : kCorners) {
    if (!model.has(axle_of(k))) continue;
    const CornerForces& f = c.corner[std::size_t(k)];
    for (const MemberForce& m : f.members) cell(std::string(m.name), k, fmt::format("{:.1f}", m.force + 0.0));
    if (model.spec.axle(axle_of(k)).bar.type == BarSpec::Type::UBar)
      cell("bar torque [N*m]", k, fmt::format("{:.2f}", f.bar_torque + 0.0));
    if (model.spec.axle(axle_of(k)).actuation.torsion_bar)
      cell("torsion bar [N*m]", k, fmt::format("{:.2f}", f.torsion_bar_torque + 0.0));
    if (model.spec.axle(axle_of(k)).third_spring.kind() == ThirdSpring::Rockers)
      cell("third_spring", k, fmt::format("{:.1f}", f.third_spring + 0.0));
  }
  for (Corner k : kCorners)
    if (model.has(axle_of(k)))
      for (const PickupForce& p : c.corner[std::size_t(k)].pickups)
        cell(fmt::format("|{}| [N]", p.name), k, fmt::format("{:.1f}", p.force.norm()));
  say("\ncase {}\n", c.load.name);
  if (!rows.empty()) say("{:<26}{:>12}{:>12}{:>12}{:>12}\n", "member [N, tension +]", "fl", "fr", "rl", "rr");
  for (const std::string& r : rows) {
    const auto& v = cells[r];
    say("{:<26}{:>12}{:>12}{:>12}{:>12}\n", r, v[0].empty() ? "-" : v[0], v[1].empty() ? "-" : v[1],
               v[2].empty() ? "-" : v[2], v[3].empty() ? "-" : v[3]);
  }
  for (Axle x : kAxles)
    if (const auto& f = c.solid[std::size_t(x)]) print_solid_axle(*model.solid_axle(x), *f, say);
}

// An element the forces do not carry is refused before anything runs, naming the file.
void refuse_unsupported(const Model& model, const std::string& file) {
  for (Axle x : kAxles)
    if (model.has(x))
      if (const std::string why = forces_refusal(model.corner(corner_of(x, Side::Left)).layout, x); !why.empty())
        throw InputError(fmt::format("{}: {}", file, why));
}

void run_forces(const ForcesArgs& a) {
  const Model model = io::load_model(a.model);
  refuse_unsupported(model, a.model);
  const MotionState state = pose_from(a.motions);
  const std::vector<LoadCase> cases = study::load_cases(model, a.model, a.load);
  const SolvedCar car = solve_car(model, state);
  if (car.failure)
    throw InputError(fmt::format("{}: the pose ({}) cannot be solved: {}", a.model, pose_text(state),
                                 !car.failure->solid_axle.empty()
                                     ? car.failure->solid_axle
                                     : fmt::format("corner {} could not be assembled: {}", corner_name(car.failure->corner),
                                                   describe(car.failure->status))));
  std::vector<CaseForces> out;
  for (const LoadCase& lc : cases) {
    CaseForces c{lc, car_forces(model, car, lc.wheel), {}};
    for (Corner k : kCorners)
      if (model.has(axle_of(k)) && !c.corner[std::size_t(k)].problem.empty())
        throw InputError(fmt::format("{}: case {}, corner {}: the pose cannot carry the load: {}", a.model, lc.name,
                                     corner_name(k), c.corner[std::size_t(k)].problem));
    for (Axle x : kAxles)
      if (model.solid_axle(x)) {
        c.solid[std::size_t(x)] = solid_axle_forces(model, x, car, lc.wheel);
        if (!c.solid[std::size_t(x)]->problem.empty())
          throw InputError(fmt::format("{}: case {}: the pose cannot carry the load: {}", a.model, lc.name,
                                       c.solid[std::size_t(x)]->problem));
      }
    out.push_back(std::move(c));
  }
  const People say({a.csv, a.json, a.plot}, a.quiet);
  say("{}: member forces at {} (docs/forces.md)\n", model.spec.name, pose_text(state));
  for (const CaseForces& c : out) print_case(model, c, say);
  if (!a.csv.empty()) io::write_forces_csv(model, out, a.csv);
  if (!a.json.empty()) io::write_json(io::forces_json(model, state, out), a.json);
  if (!a.plot.empty()) {
    report::ForcesPage page{fmt::format("{}: member forces", model.spec.name), HARDPOINT_VERSION,
                            {{"model", a.model}, {"pose", pose_text(state)}},
                            *geometry_at(model, a.model, state), out, {}, &model};
    for (Corner k : kCorners) page.corners[std::size_t(k)] = model.has(axle_of(k));
    report::write_forces_page(page, a.plot);
  }
}

struct KcArgs {
  std::string model;
  bool quiet = false;
  std::map<KcEvent, std::string> ranges;  // RANGE:STEP per event option
  std::string csv, summary_csv, json, plot;
};

// --bump 50:5 and the like: the range either way and the step.
void set_range(KcOptions& o, KcEvent e, const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw std::invalid_argument(fmt::format("{} {}: expected RANGE:STEP", option, text));
  const double range = parse_number(text.substr(0, colon), option + " range"), step = parse_number(text.substr(colon + 1), option + " step");
  auto set = [&](double& r, double& s) { r = range, s = step; };
  switch (e) {
    case KcEvent::Bump: set(o.bump, o.bump_step); break;
    case KcEvent::Roll: set(o.roll, o.roll_step); break;
    case KcEvent::LateralInPhase:
    case KcEvent::LateralOpposed: set(o.lateral, o.lateral_step); break;
    case KcEvent::Braking:
    case KcEvent::Traction: set(o.longitudinal, o.longitudinal_step); break;
    case KcEvent::Aligning: set(o.aligning, o.aligning_step); break;
    case KcEvent::Steering: set(o.steer, o.steer_step); break;
  }
}

void print_summary(const Model& model, const KcResult& r, const People& say) {
  say("{}: K&C rig, gradients at the design position (docs/forces.md)\n\n{:<31}{:<15}{:>11}{:>11}{:>11}{:>11}\n",
             model.spec.name, "gradient", "unit", "fl", "fr", "rl", "rr");
  auto cell = [](double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v + 0.0) : std::isinf(v) ? "rigid" : "-"; };
  for (const KcGradient& g : r.summary) {
    if (g.axle) continue;
    std::array<std::string, 4> v;
    for (Corner c : kCorners) v[std::size_t(c)] = model.has(axle_of(c)) ? cell(g.value[std::size_t(c)]) : "-";
    say("{:<31}{:<15}{:>11}{:>11}{:>11}{:>11}\n", g.name, g.unit, v[0], v[1], v[2], v[3]);
  }
  say("\n{:<31}{:<15}{:>11}{:>11}\n", "axle", "unit", "front", "rear");
  for (const KcGradient& g : r.summary)
    if (g.axle)
      say("{:<31}{:<15}{:>11}{:>11}\n", g.name, g.unit, model.has(Axle::Front) ? cell(g.value[0]) : "-",
                 model.has(Axle::Rear) ? cell(g.value[1]) : "-");
}

void run_kc(const KcArgs& a) {
  const Model model = io::load_model(a.model);
  refuse_unsupported(model, a.model);
  KcOptions opt;
  for (const auto& [event, text] : a.ranges) set_range(opt, event, text, fmt::format("--{}", kc_event_name(event)));
  opt.validate();
  const KcResult r = kc_rig(model, opt);
  if (r.failure)
    throw InputError(fmt::format("{}: the K&C rig cannot hold {}: lower that event's range", a.model, r.failure->message()));
  print_summary(model, r, People({a.csv, a.summary_csv, a.json, a.plot}, a.quiet));
  if (const std::string left_out = io::kc_left_out(model); !left_out.empty()) fmt::print(stderr, "warning: {}: {}\n", a.model, left_out);
  if (!a.csv.empty()) io::write_kc_csv(r, a.csv);
  if (!a.summary_csv.empty()) io::write_kc_summary_csv(r, a.summary_csv);
  if (!a.json.empty()) io::write_json(io::kc_json(model, r), a.json);
  if (!a.plot.empty()) report::write_kc_page(model, r, fmt::format("{}: K&C rig", model.spec.name), HARDPOINT_VERSION, a.plot);
}

}  // namespace

CLI::Option* add_case_options(CLI::App* f, CaseArgs& a, const std::string& what) {
  CLI::Option* option = f->add_option("--case", a.cases, fmt::format("{}: {}", what, study::named_load_cases()));
  f->add_option("--lateral-g", a.lateral_g, "Named case: lateral acceleration [G], positive a left-hand turn")->check(kAny);
  f->add_option("--longitudinal-g", a.longitudinal_g, "Named case: longitudinal acceleration [G], negative braking")
      ->check(kAny);
  f->add_option("--vertical-g", a.vertical_g, "Named case: vertical acceleration on the weight [G] (bump: 3)")
      ->check(kPositive);
  f->add_option("--speed", a.manoeuvre.speed, "Named case: speed [km/h] for the downforce")->check(kNonNegative);
  f->add_option("--cla", a.manoeuvre.cla, "Named case: downforce coefficient times area [m^2]")->check(kNonNegative);
  f->add_option("--downforce-front", a.manoeuvre.downforce_front, "Named case: front share of the downforce, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  f->add_option("--air-density", a.manoeuvre.air_density, "Named case: air density [kg/m^3]")->check(kNonNegative);
  f->add_option("--lltd-front", a.lltd_front,
                "Named case: front share of the lateral load transfer, 0..1; default: the front share of the "
                "model's roll stiffness")
      ->check(CLI::Range(0.0, 1.0));
  f->add_flag("--inboard-brakes", a.inboard_brakes, "Named case: braking forces at the wheel centres, not the contact patches");
  return option;
}

void add_forces_commands(CLI::App& app) {
  auto a = std::make_shared<ForcesArgs>();
  CLI::App* f = app.add_subcommand("forces", "Member forces and chassis pickup reactions at a pose for load cases");
  f->add_option("model", a->model, "Model file (YAML, docs/model.md)")->required();
  add_case_options(f, a->load, "Load-case file (YAML, docs/forces.md) or a named steady-state case")->required();
  f->add_option("--motion", a->motions, "NAME=VALUE: the pose (heave mm, roll deg, pitch deg, steer deg); default static");
  f->add_option("--csv", a->csv, "Write every member, pickup and bar of every case as CSV");
  f->add_option("--json", a->json, "Write the forces as JSON");
  f->add_option("--plot", a->plot, "Write an HTML page: the forces drawn on the linkage, and their tables");
  f->add_flag("--quiet", a->quiet, "No table (errors and warnings still on stderr)");
  f->callback([a] { run_forces(*a); });

  auto k = std::make_shared<KcArgs>();
  CLI::App* kc = app.add_subcommand("kc", "The K&C rig: bump, roll, lateral, longitudinal, aligning and steering events "
                                          "on the compliant car, their curves and gradients");
  kc->add_option("model", k->model, "Model file (YAML; tire: and bushings: make it compliant, docs/model.md)")->required();
  for (auto [event, option, what] :
       {std::tuple{KcEvent::Bump, "--bump", "pad travel [mm], default 50:5"}, {KcEvent::Roll, "--roll", "body roll [deg], default 3:0.5"},
        {KcEvent::LateralInPhase, "--lateral", "lateral force per contact patch [N], default 4000:1000"},
        {KcEvent::Braking, "--longitudinal", "longitudinal force per wheel [N], default 4000:1000"},
        {KcEvent::Aligning, "--aligning", "aligning moment per wheel [N m], default 200:50"},
        {KcEvent::Steering, "--steer", "steering-wheel angle [deg], default 180:15"}})
    kc->add_option_function<std::string>(
        option, [k, event](const std::string& v) { k->ranges[event] = v; }, fmt::format("RANGE:STEP of the {}", what));
  kc->add_option("--csv", k->csv, "Write every event's curves as CSV (one row per step and corner)");
  kc->add_option("--summary-csv", k->summary_csv, "Write the summary sheet of gradients as CSV");
  kc->add_option("--json", k->json, "Write the curves and the summary as JSON");
  kc->add_option("--plot", k->plot, "Write an HTML page: the summary sheet and every event's curves");
  kc->add_flag("--quiet", k->quiet, "No summary sheet on the terminal (errors and warnings still on stderr)");
  kc->callback([k] { run_kc(*k); });
}

}  // namespace hardpoint::cli
