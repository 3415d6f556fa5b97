// `hardpoint simulate` and `hardpoint check`.
#include <fmt/format.h>

#include <algorithm>

#include <map>
#include <set>

#include "cli/commands.hpp"
#include "cli/load_cases.hpp"
#include "cli/options.hpp"
#include "cli/output.hpp"
#include "kinematics/drawing.hpp"
#include "io/model_file.hpp"
#include "base/numbers.hpp"
#include "io/table.hpp"
#include "kinematics/packaging.hpp"
#include "report/channels.hpp"
#include "report/simulation_page.hpp"

namespace hardpoint::cli {
namespace {

struct SimulateArgs {
  std::string model;
  std::vector<std::string> motions;
  std::string range;
  std::string roll_axis, pitch_axis;
  std::string csv, json, plot, compare;
  CaseArgs load;          // --case: the member-force columns under it
  std::string case_name;  // --case-name: one case of a file with several
  bool positions = false;
  bool quiet = false;
};

// The load of --case at every step, one case (--case-name among a file's several).
std::array<WheelLoad, 4> sweep_load(const Model& model, const SimulateArgs& a) {
  const std::vector<LoadCase> cases = study::load_cases(model, a.model, a.load);
  std::vector<std::string> names;
  for (const LoadCase& c : cases) {
    if (c.name == a.case_name || (a.case_name.empty() && cases.size() == 1)) return c.wheel;
    names.push_back(c.name);
  }
  throw InputError(fmt::format("--case {}: {} (it has: {})", a.load.cases,
                               a.case_name.empty() ? "give one of its cases with --case-name"
                                                   : fmt::format("no case '{}'", a.case_name),
                               fmt::join(names, ", ")));
}

// Splits at every `sep`.
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string::size_type start = 0, at;
  while ((at = text.find(sep, start)) != std::string::npos) {
    parts.push_back(text.substr(start, at - start));
    start = at + 1;
  }
  parts.push_back(text.substr(start));
  return parts;
}

// --roll-axis / --pitch-axis: instant, or X,Y,Z,DX,DY,DZ (a fixed axis).
void motion_axis(const std::string& text, const std::string& option, std::optional<Axis>& fixed, bool& instant) {
  if (text.empty()) return;
  if (text == "instant") {
    instant = true;
    return;
  }
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != 6)
    throw std::invalid_argument(fmt::format("{} {}: expected instant or X,Y,Z,DX,DY,DZ", option, text));
  std::array<double, 6> v{};
  for (std::size_t i = 0; i < 6; ++i) v[i] = parse_number(parts[i], option);
  fixed = Axis{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
}

// --motion NAME (the swept one, with --range FROM:TO:STEP) or NAME=VALUE (held).
SweepSpec sweep_from_args(const SimulateArgs& a) {
  SweepSpec spec;
  std::optional<Motion> swept;
  std::set<Motion> named;
  for (const std::string& m : a.motions) {
    const auto eq = m.find('=');
    const std::string name = m.substr(0, eq);
    const auto motion = motion_from_name(name);
    if (!motion)
      throw std::invalid_argument(
          fmt::format("--motion {}: unknown motion '{}' (expected heave, roll, pitch or steer)", m, name));
    if (!named.insert(*motion).second)
      throw std::invalid_argument(fmt::format("--motion {}: {} is given twice", m, name));
    if (eq == std::string::npos) {
      if (swept) throw std::invalid_argument("--motion: only one motion can be swept; hold the others with NAME=VALUE");
      swept = motion;
    } else {
      spec.held[*motion] = parse_number(m.substr(eq + 1), "--motion " + m);
    }
  }
  if (!swept) throw std::invalid_argument("--motion: name the swept motion (heave, roll, pitch or steer)");
  spec.swept = *swept;
  spec.held[*swept] = 0;
  const std::vector<std::string> parts = split(a.range, ':');
  if (parts.size() != 3) throw std::invalid_argument(fmt::format("--range {}: expected FROM:TO:STEP", a.range));
  spec.from = parse_number(parts[0], "--range from");
  spec.to = parse_number(parts[1], "--range to");
  spec.step = parse_number(parts[2], "--range step");
  motion_axis(a.roll_axis, "--roll-axis", spec.roll_axis, spec.instant_roll);
  motion_axis(a.pitch_axis, "--pitch-axis", spec.pitch_axis, spec.instant_pitch);
  spec.validate();
  return spec;
}

std::string failures(const SweepResult& r) {
  std::vector<std::string> msgs;
  for (const auto& f : r.failures) msgs.push_back(f.message());
  return fmt::format("{}", fmt::join(msgs, "; "));
}

// The static position with every corner assembled; a model that cannot be is bad input.
SweepResult solved_static(const Model& model, const std::string& file) {
  SweepResult r = static_position(model);
  if (!r.complete() || r.rows == 0)
    throw InputError(fmt::format("{}: the static position cannot be solved: {}", file, failures(r)));
  return r;
}

// Static values as three small tables: corners, axles, vehicle.
void print_static(const Model& model, const SweepResult& r, const People& say) {
  // Per channel (in column order) its value per corner or axle.
  std::vector<std::pair<const ChannelInfo*, std::array<std::optional<double>, 4>>> corner, axle;
  std::vector<std::pair<const ChannelInfo*, double>> vehicle;
  // A solid axle's columns come in a block of their own: its values join the corners' rows.
  auto row = [](auto& table, const ChannelInfo& c) -> auto& {
    const auto it = std::find_if(table.begin(), table.end(), [&](const auto& r) { return r.first == &c; });
    if (it != table.end()) return it->second;
    table.push_back({&c, {}});
    return table.back().second;
  };
  for (std::size_t i = 1; i < r.layout.ids.size(); ++i) {
    const Column& col = r.layout.ids[i];
    if (col.kind != Column::Kind::Channel) continue;  // a position column
    const ChannelInfo& c = col.info();
    if (c.scope == Scope::Corner) row(corner, c)[int(col.corner)] = r.at(0, i);
    else if (c.scope == Scope::Axle) row(axle, c)[int(col.axle)] = r.at(0, i);
    else vehicle.emplace_back(&c, r.at(0, i));
  }
  say("{} — static position\n\n{:<26}{:>12}{:>12}{:>12}{:>12}\n", model.spec.name, "corner",
             "fl", "fr", "rl", "rr");
  // The row label carries the unit from the channel registry.
  auto label = [](const ChannelInfo* c) { return fmt::format("{} [{}]", c->name, c->unit); };
  auto cell = [](const std::optional<double>& v) {
    // + 0.0 and the rounding guard keep "-0.000" out of the table.
    return !v ? std::string("-") : fmt::format("{:.3f}", std::abs(*v) < 5e-4 ? 0.0 : *v);
  };
  for (const auto& [c, v] : corner)
    say("{:<26}{:>12}{:>12}{:>12}{:>12}\n", label(c), cell(v[0]), cell(v[1]), cell(v[2]), cell(v[3]));
  say("\n{:<32}{:>12}{:>12}\n", "axle", "front", "rear");
  for (const auto& [c, v] : axle) say("{:<32}{:>12}{:>12}\n", label(c), cell(v[0]), cell(v[1]));
  say("\n");
  for (const auto& [c, v] : vehicle) say("{:<32}{:>12.3f}\n", label(c), v + 0.0);
  say("\nChannel definitions: docs/channels.md.\n");
}

// The model's packaging checks (docs/model.md "Packaging") through a sweep of `motion` with
// every position (none: the static position): each part or pair beyond its limit, at its worst
// step, or that every check is kept.
void print_packaging(const Model& model, const SweepResult& r, std::optional<Motion> motion, const People& say) {
  if (!model.spec.packaging.present) return;
  const Packaging packaging(model);
  const auto violations = packaging.violations(model, r);
  const PackagingSpec& p = model.spec.packaging;
  const std::string limits = fmt::format("upright and links {:g} mm inside the rim{}", p.rim_clearance,
                                         p.link_distance > 0 ? fmt::format(", links {:g} mm apart", p.link_distance) : "");
  if (violations.empty()) {
    say("\npackaging: kept ({})\n", limits);
    return;
  }
  say("\npackaging: {} part{} beyond the limits ({}):\n", violations.size(), violations.size() == 1 ? "" : "s", limits);
  for (const PackagingViolation& v : violations) {
    const std::string step = !v.step ? "at every step"
                             : motion  ? "at " + motion_step_name(*motion, r.at(*v.step, 0))
                                       : "at the static position";
    say("  {}: {} by {:.2f} mm {}\n", corner_name(v.corner), v.parts, v.by, step);
  }
}

report::ChannelTable channel_table(const std::string& label, const SweepResult& r) {
  report::ChannelTable t{label, r.layout.ids, {}};
  const std::size_t width = r.layout.columns.size();
  for (std::size_t i = 0; i < r.rows; ++i)
    t.rows.emplace_back(r.values.begin() + i * width, r.values.begin() + (i + 1) * width);
  return t;
}

void simulate(const SimulateArgs& a) {
  const SweepSpec spec = sweep_from_args(a);
  const Model model = io::load_model(a.model);
  const People say({a.csv, a.json, a.plot}, a.quiet);
  print_static(model, solved_static(model, a.model), say);
  SweepOptions opt;
  opt.positions = a.positions;
  if (!a.load.cases.empty()) opt.load = sweep_load(model, a);
  const SweepResult r = run_sweep(model, spec, opt);
  if (!a.csv.empty()) io::write_csv(r, a.csv);
  if (!a.json.empty()) io::write_json(io::to_json(r), a.json);
  std::string incomplete = r.complete() ? "" : failures(r);
  if (model.spec.packaging.present) {
    SweepOptions with_positions = opt;
    with_positions.positions = true;
    print_packaging(model, a.positions ? r : run_sweep(model, spec, with_positions), spec.swept, say);
  }
  if (!a.plot.empty()) {
    // The page's 3-D view needs every point at every step.
    SweepOptions with_positions = opt;
    with_positions.positions = true;
    report::SimulationPage page{fmt::format("{}: {} sweep", model.spec.name, motion_name(spec.swept)),
                                HARDPOINT_VERSION,
                                {channel_table(a.model, a.positions ? r : run_sweep(model, spec, with_positions))},
                                {static_geometry(model, a.model)}};
    if (!a.compare.empty()) {
      const Model other = io::load_model(a.compare);
      const SweepResult o = run_sweep(other, spec, with_positions);
      if (!o.complete()) incomplete += (incomplete.empty() ? "" : "; ") + a.compare + ": " + failures(o);
      page.designs.push_back(channel_table(a.compare, o));
      page.geometry.push_back(static_geometry(other, a.compare));
    }
    report::write_simulation_page(page, a.plot);
  }
  say("\n{} sweep: {} of {} steps solved{}{}{}\n", motion_name(spec.swept), r.rows,
             spec.count(), a.csv.empty() ? "" : ", written to " + a.csv,
             a.json.empty() ? "" : ", " + a.json, a.plot.empty() ? "" : ", plotted in " + a.plot);
  if (!incomplete.empty()) throw Incomplete(fmt::format("the sweep stopped early: {}", incomplete));
}

}  // namespace

void add_simulate_commands(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sim = app.add_subcommand("simulate", "Sweep a motion and write every channel per step");
  sim->add_option("model", args->model, "Model file (YAML, docs/model.md)")->required();
  sim->add_option("--motion", args->motions,
                  "Motion to sweep (heave, roll, pitch, steer); NAME=VALUE holds another one "
                  "(e.g. --motion roll --motion steer=90)")
      ->required();
  sim->add_option("--range", args->range, "FROM:TO:STEP of the swept motion (mm or deg)")->required();
  sim->add_option("--roll-axis", args->roll_axis,
                  "instant (the axis through the front and rear roll centres, every step) or X,Y,Z,DX,DY,DZ: "
                  "point and direction of a fixed roll axis");
  sim->add_option("--pitch-axis", args->pitch_axis,
                  "instant (the axis through the left and right side-view pitch centres, every step) or "
                  "X,Y,Z,DX,DY,DZ: point and direction of a fixed pitch axis");
  sim->add_option("--csv", args->csv, "Write the steps as CSV");
  sim->add_option("--json", args->json, "Write the steps as JSON");
  sim->add_flag("--positions", args->positions, "Add every point's coordinates per step");
  sim->add_option("--plot", args->plot, "Write an HTML page plotting every channel and the three views");
  sim->add_option("--compare", args->compare, "A second model to overlay on the --plot page")->needs("--plot");
  sim->add_flag("--quiet", args->quiet, "No static table or summary line (errors and warnings still on stderr)");
  add_case_options(sim, args->load,
                   "A load on the wheels at every step, adding the member-force columns (docs/channels.md, "
                   "\"Forces\"): a load-case file (docs/forces.md) or a named steady-state case");
  sim->add_option("--case-name", args->case_name, "The case of a --case file with several")->needs("--case");
  sim->callback([args] { simulate(*args); });

  auto model = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand("check", "Validate a model file and print its static values");
  check->add_option("model", *model, "Model file (YAML)")->required();
  check->callback([model] {
    const Model m = io::load_model(*model);
    const People say({}, false);
    print_static(m, solved_static(m, *model), say);
    SweepOptions with_positions;
    with_positions.positions = true;
    if (m.spec.packaging.present) print_packaging(m, static_position(m, with_positions), std::nullopt, say);
  });
}

}  // namespace hardpoint::cli
