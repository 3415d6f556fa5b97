// `hardpoint tire` and `hardpoint loads`.
#include "cli/tire_commands.hpp"

#include "cli/output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "base/numbers.hpp"
#include "cli/options.hpp"
#include "io/model_file.hpp"
#include "kinematics/sweep.hpp"
#include "report/html.hpp"
#include "report/svg.hpp"
#include "tire/load_transfer.hpp"
#include "tire/peaks.hpp"

namespace hardpoint::cli {
namespace {

using Rows = std::vector<std::vector<std::string>>;

// Right-aligned columns, as wide as their widest cell.
void print_table(const std::vector<std::string>& header, const Rows& rows, const People& say) {
  std::vector<std::size_t> width(header.size());
  for (std::size_t i = 0; i < header.size(); ++i) width[i] = header[i].size();
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i)
      out += fmt::format("{}{:>{}}", i ? "  " : "", cells[i], width[i]);
    say("{}\n", out);
  };
  line(header);
  for (const auto& row : rows) line(row);
}

std::string number(double value, int decimals, bool at_limit = false) {
  return fmt::format("{:.{}f}{}", value, decimals, at_limit ? " (limit)" : "");
}

struct TireArgs {
  std::string file;
  std::vector<double> loads;
  std::vector<double> cambers{0};
  std::string wheel = "outside";
  std::string plot, csv;
  bool quiet = false;
};

struct Summary {
  std::vector<std::string> peak_header{"load [N]", "camber [deg]", "peak Fy [N]", "slip at peak [deg]"};
  Rows peaks;
  std::vector<std::string> best_header{"load [N]", "best camber [deg]", "inclination [deg]", "peak Fy [N]",
                                       "slip at peak [deg]"};
  Rows best;
};

Summary summarize(const tire::Tire& t, tire::Wheel wheel, const TireArgs& a) {
  Summary s;
  for (double fz : a.loads) {
    for (double camber : a.cambers) {
      const tire::Peak p = tire::peak_cornering_force(t, wheel, fz, camber);
      s.peaks.push_back(
          {number(fz, 1), number(camber, 2), number(p.force, 1), number(p.slip_deg, 2, p.at_limit)});
    }
    const tire::BestCamber b = tire::best_camber(t, wheel, fz);
    s.best.push_back({number(fz, 1), number(b.camber_deg, 2, b.at_limit),
                      number(tire::inclination(wheel, b.camber_deg), 2), number(b.peak.force, 1),
                      number(b.peak.slip_deg, 2, b.peak.at_limit)});
  }
  return s;
}

std::string describe(const tire::Tire& t, tire::Wheel wheel) {
  return fmt::format("{} ({}, measured on the {}), {} wheel", t.name, t.format,
                     t.side == tire::TireSide::Left ? "left" : "right",
                     wheel == tire::Wheel::Outside ? "outside" : "inside");
}

// One row per point: the force curves over slip, then per camber the peak over load, then the
// best camber over load, all as (load, camber, slip angle, force).
std::string curves_csv(const tire::Curves& c) {
  std::string out = "curve,load_N,camber_deg,slip_deg,fy_N\n";
  for (const auto& f : c.force)
    for (std::size_t i = 0; i < c.slip_deg.size(); ++i)
      out += fmt::format("force,{:.6g},{:.6g},{:.6g},{:.6g}\n", f.fz, f.camber_deg, c.slip_deg[i], f.fy[i]);
  for (std::size_t j = 0; j < c.camber_deg.size(); ++j)
    for (std::size_t k = 0; k < c.load.size(); ++k)
      out += fmt::format("peak,{:.6g},{:.6g},{:.6g},{:.6g}\n", c.load[k], c.camber_deg[j],
                         c.peak[j][k].slip_deg, c.peak[j][k].force);
  for (std::size_t k = 0; k < c.load.size(); ++k)
    out += fmt::format("best,{:.6g},{:.6g},{:.6g},{:.6g}\n", c.load[k], c.best[k].camber_deg,
                       c.best[k].peak.slip_deg, c.best[k].peak.force);
  return out;
}

// Loads take the colours, cambers the dash patterns.
const std::array<const char*, 6> kColours{"#1f5fa8", "#d6402b", "#2e9a4a", "#8a5cc2", "#e08a1e", "#333333"};
const std::array<const char*, 4> kDashes{"", "7 4", "2 3", "10 3 2 3"};

std::string curves_page(const tire::Tire& t, tire::Wheel wheel, const tire::Curves& c, const Summary& s) {
  using report::Plot;
  const std::size_t cambers = c.camber_deg.size();
  Plot force("Lateral force over slip angle (thesis Figures 62-63)", {"slip angle [deg]"},
             {"force toward the turn centre [N]"});
  for (std::size_t i = 0; i < c.force.size(); ++i)
    force.series.push_back(
        {fmt::format("{:g} N, {:g} deg", c.force[i].fz, c.force[i].camber_deg),
         c.slip_deg,
         c.force[i].fy,
         {kColours[i / cambers % kColours.size()], 1.6, kDashes[i % cambers % kDashes.size()]}});
  Plot slip("Slip angle of peak force over load (Figure 64)", {"vertical load [N]"},
            {"slip angle at peak [deg]"});
  Plot peak("Peak force over load (Figure 65)", {"vertical load [N]"}, {"peak force [N]"});
  for (std::size_t j = 0; j < cambers; ++j) {
    std::vector<double> at, force_at;
    for (const tire::Peak& p : c.peak[j]) at.push_back(p.slip_deg), force_at.push_back(p.force);
    const report::Style style(kColours[j % kColours.size()]);
    const std::string name = fmt::format("camber {:g} deg", c.camber_deg[j]);
    slip.series.push_back({name, c.load, at, style});
    peak.series.push_back({name, c.load, force_at, style});
  }
  Plot best("Camber of the largest peak force", {"vertical load [N]"}, {"camber [deg]"});
  std::vector<double> best_camber;
  for (const tire::BestCamber& b : c.best) best_camber.push_back(b.camber_deg);
  best.series.push_back({"best camber", c.load, best_camber, {}});

  const std::string body =
      "<h1>Tire " + report::escape(t.name) + "</h1>" +
      report::html::facts({{"format", t.format},
                           {"measured on the", t.side == tire::TireSide::Left ? "left" : "right"},
                           {"wheel", wheel == tire::Wheel::Outside ? "outside" : "inside"},
                           {"FNOMIN", fmt::format("{:g} N", t.fz_nominal)}}) +
      "<p>Camber in the chassis convention (negative: top of the wheel toward the car). Positive slip "
      "angle and force point toward the turn centre (docs/tire.md).</p>" +
      report::html::figures(
          {report::render(force), report::render(slip), report::render(peak), report::render(best)}) +
      report::html::table(s.peak_header, s.peaks) + report::html::table(s.best_header, s.best);
  return report::html::document("hardpoint tire " + t.name, body);
}

void run_tire(const TireArgs& a) {
  const tire::Tire t = tire::read_tire(a.file);
  const tire::Wheel wheel = a.wheel == "inside" ? tire::Wheel::Inside : tire::Wheel::Outside;
  const Summary s = summarize(t, wheel, a);
  const People say({a.csv, a.plot}, a.quiet);
  say("tire {}\n", describe(t, wheel));
  say("camber: chassis convention, negative = top of the wheel toward the car; "
      "thesis inclination = {}camber\n\n",
      wheel == tire::Wheel::Outside ? "-" : "");
  print_table(s.peak_header, s.peaks, say);
  say("\n");
  print_table(s.best_header, s.best, say);
  for (const std::string& n : t.notes) fmt::print(stderr, "note: {}\n", n);
  for (double fz : a.loads)
    if (t.fz_max > 0 && (fz < t.fz_min || fz > t.fz_max))
      fmt::print(stderr,
                 "note: {:g} N is outside the file's load range {:g}..{:g} N; the model extrapolates\n", fz,
                 t.fz_min, t.fz_max);
  for (double camber : a.cambers)
    if (const double gamma = tire::inclination(wheel, camber); std::abs(gamma) > t.inclination_limit)
      fmt::print(stderr,
                 "note: camber {:g} deg (inclination {:g} deg) is outside the file's inclination range "
                 "+-{:g} deg; the model extrapolates\n",
                 camber, gamma, t.inclination_limit);
  if (a.csv.empty() && a.plot.empty()) return;
  const tire::Curves c = tire::curves(t, wheel, a.loads, a.cambers);
  if (!a.csv.empty()) io::write_file(a.csv, curves_csv(c));
  if (!a.plot.empty()) io::write_file(a.plot, curves_page(t, wheel, c, s));
}

struct LoadsArgs {
  std::string model;
  tire::Manoeuvre m;
  const CLI::Option* lltd = nullptr;  // --lltd-front, if given
  bool json = false;
};

void run_loads(LoadsArgs a) {
  const Model model = io::load_model(a.model);
  for (Axle ax : {Axle::Front, Axle::Rear})
    if (!model.has(ax))
      throw io::InputError(fmt::format("{}: no {} axle: loads need both axles' tracks", a.model, axle_name(ax)));
  const std::string lltd_from = a.lltd->count() ? "--lltd-front" : lltd_from_model(model, a.model, a.m.lltd_front);
  const VehicleSpec& v = model.vehicle();
  const tire::Loads l =
      tire::steady_state_loads({v.mass, v.front_mass_fraction, v.cg_height, model.track(Axle::Front),
                                model.track(Axle::Rear), model.wheelbase()},
                               a.m);
  const double front_downforce = a.m.downforce_front * l.downforce;
  if (a.json) {
    const nlohmann::json j{
        {"downforce_N",
         {{"total", l.downforce}, {"front", front_downforce}, {"rear", l.downforce - front_downforce}}},
        {"axle_load_N", {{"front", l.front_axle}, {"rear", l.rear_axle}}},
        {"longitudinal_transfer_N", l.longitudinal_transfer},
        {"lateral_transfer_N",
         {{"total", l.lateral_transfer}, {"front", l.front_transfer}, {"rear", l.rear_transfer}}},
        {"lltd_front", a.m.lltd_front},
        {"lltd_from", lltd_from},
        {"tire_load_N", {{"fl", l.tire[0]}, {"fr", l.tire[1]}, {"rl", l.tire[2]}, {"rr", l.tire[3]}}}};
    fmt::print("{}\n", j.dump(2));
    return;
  }
  fmt::print("{}: {:g} km/h, {:g} G lateral{}\n", model.spec.name, a.m.speed, a.m.lateral_g,
             a.m.longitudinal_g == 0 ? "" : fmt::format(", {:g} G longitudinal", a.m.longitudinal_g));
  fmt::print("downforce              {:.1f} N (front {:.1f}, rear {:.1f})\n", l.downforce, front_downforce,
             l.downforce - front_downforce);
  fmt::print("axle loads             front {:.1f} N, rear {:.1f} N\n", l.front_axle, l.rear_axle);
  if (a.m.longitudinal_g != 0)
    fmt::print("longitudinal transfer  {:.1f} N to the rear axle\n", l.longitudinal_transfer);
  fmt::print("lateral transfer       {:.1f} N: front {:.1f} N (LLTD {:.2f} %), rear {:.1f} N\n",
             l.lateral_transfer, l.front_transfer, 100 * a.m.lltd_front, l.rear_transfer);
  fmt::print("LLTD from              {}\n", lltd_from);
  fmt::print("tire loads [N]         fl {:.1f}  fr {:.1f}  rl {:.1f}  rr {:.1f}\n", l.tire[0], l.tire[1],
             l.tire[2], l.tire[3]);
}


}  // namespace

std::string lltd_from_model(const Model& model, const std::string& file, double& lltd) {
  for (Axle ax : kAxles)
    if (!model.spec.axle(ax).has_rates())
      throw io::InputError(fmt::format("{}: no {}.spring_rate: give --lltd-front, or spring rates on both axles for "
                                       "the LLTD from the roll stiffnesses",
                                       file, axle_name(ax)));
  SweepOptions opt;
  opt.columns = {"roll_stiffness_front", "roll_stiffness_rear"};
  const SweepResult r = static_position(model, opt);
  if (!r.complete() || r.rows == 0)
    throw io::InputError(fmt::format("{}: the static position cannot be solved: {}", file, r.failures[0].message()));
  const double front = r.at(0, *r.layout.find(opt.columns[0])), rear = r.at(0, *r.layout.find(opt.columns[1]));
  lltd = front / (front + rear);
  return fmt::format("the roll stiffnesses, front {:.1f} and rear {:.1f} N*m/deg", front, rear);
}

void add_tire_commands(CLI::App& app) {
  auto ta = std::make_shared<TireArgs>();
  CLI::App* t =
      app.add_subcommand("tire", "Peak lateral force, its slip angle and the best camber of a .tir tire");
  t->add_option("file", ta->file, "Tire property file (.tir: PAC2002, MF_05, MF_61, or USER with FITTYP)")
      ->required();
  t->add_option("--loads", ta->loads, "Vertical loads [N], comma-separated")
      ->required()
      ->delimiter(',')
      ->check(kPositive);
  t->add_option("--camber", ta->cambers,
                "Cambers [deg], comma-separated; negative: top of the wheel toward the car")
      ->delimiter(',')
      ->check(CLI::Range(-30.0, 30.0))
      ->capture_default_str();
  t->add_option("--wheel", ta->wheel, "The wheel in the turn: outside or inside")
      ->check(CLI::IsMember({"outside", "inside"}))
      ->capture_default_str();
  t->add_option("--plot", ta->plot, "Write the curves as a self-contained HTML page with SVG plots");
  t->add_option("--csv", ta->csv, "Write the curves as CSV");
  t->add_flag("--quiet", ta->quiet, "No tables (notes still on stderr)");
  t->callback([ta] { run_tire(*ta); });

  auto la = std::make_shared<LoadsArgs>();
  CLI::App* l = app.add_subcommand("loads", "Steady-state tire loads in a corner (thesis 5.3)");
  l->add_option("model", la->model, "Model file (YAML)")->required();
  l->add_option("--speed", la->m.speed, "Speed [km/h]")->required()->check(kNonNegative);
  l->add_option("--lateral-g", la->m.lateral_g, "Lateral acceleration [G]; positive: a left-hand turn")
      ->required()
      ->check(kAny);
  l->add_option("--longitudinal-g", la->m.longitudinal_g, "Longitudinal acceleration [G]; negative: braking")
      ->check(kAny)
      ->capture_default_str();
  l->add_option("--cla", la->m.cla, "Downforce coefficient times area [m^2]")
      ->required()
      ->check(kNonNegative);
  l->add_option("--downforce-front", la->m.downforce_front, "Share of the downforce on the front axle, 0..1")
      ->required()
      ->check(CLI::Range(0.0, 1.0));
  l->add_option("--air-density", la->m.air_density, "Air density [kg/m^3]")->required()->check(kNonNegative);
  la->lltd = l->add_option("--lltd-front", la->m.lltd_front,
                           "Share of the lateral load transfer on the front axle, 0..1; default: the front "
                           "share of the model's roll stiffness (needs spring_rate on both axles)")
                  ->check(CLI::Range(0.0, 1.0));
  l->add_option("--g", la->m.g, "Gravity [m/s^2]")->check(kPositive)->capture_default_str();
  l->add_flag("--json", la->json, "Print JSON instead of text");
  l->callback([la] { run_loads(*la); });
}

}  // namespace hardpoint::cli
