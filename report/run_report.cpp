#include "report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "report/channels.hpp"
#include "report/html.hpp"
#include "report/style.hpp"
#include "report/svg.hpp"
#include "report/view3d.hpp"

namespace hardpoint::report {
namespace {

using io::Convergence, io::Curve, io::Individuals, io::Objective, io::Polish, io::RunDir, io::Summary;

std::string duration(double seconds) {
  if (seconds < 60) return fmt::format("{:.1f} s", seconds);
  const auto s = static_cast<long long>(std::lround(seconds));
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min {:02} s", s / 3600, s / 60 % 60, s % 60);
}

std::string header(const Summary& s) {
  std::string out = fmt::format("<h1>Optimization report: {}</h1>\n", escape(s.study));
  if (!s.complete)
    out += fmt::format(
        "<div class=\"warning\"><b>Interrupted run</b> (stop reason: {}): the report shows the results so far; "
        "<code>hardpoint optimize --resume RUN_DIR</code> continues it.</div>\n",
        escape(s.stop_reason));
  const std::string change =
      s.baseline_overall_fitness != 0
          ? fmt::format(" ({:+.1f} %)", 100 * (s.best_overall_fitness / s.baseline_overall_fitness - 1))
          : "";
  out += html::facts({
      {"study", s.study},
      {"seed", std::to_string(s.seed)},
      {"evaluations", fmt::format("{} ({} failed)", s.evaluations, s.failed_evaluations)},
      {"wall time", duration(s.wall_seconds)},
      {"evaluations/s", fmt::format("{:.1f}", s.evaluations_per_second)},
      {"threads", std::to_string(s.threads)},
      {"population", std::to_string(s.population)},
      {"generations", std::to_string(s.generations)},
      {"convergence generation", std::to_string(s.convergence_generation)},
      {"overall fitness",
       fmt::format("baseline {:.4g}, optimized {:.4g}{}", s.baseline_overall_fitness, s.best_overall_fitness, change)},
      {"stop reason", s.stop_reason},
      {"hardpoint", s.hardpoint_version},
  });
  return out;
}

std::string convergence_section(const RunDir& run) {
  const Convergence& c = run.convergence;
  const Axis generation{"generation [-]"};
  Plot fitness{"Overall fitness", generation, Axis{"overall fitness [-]", Scale::log}};
  fitness.series = {
      Series{"best", c.generation, c.best, Style{style::optimized}},
      Series{"mean", c.generation, c.mean, Style{"#666666", 1.2}},
  };
  if (!c.generation.empty())
    fitness.series.push_back(Series{"baseline design",
                                    {c.generation.front(), c.generation.back()},
                                    {run.summary.baseline_overall_fitness, run.summary.baseline_overall_fitness},
                                    Style{style::baseline, 1.2, "4 3"}});
  Plot pressure{"Selection pressure", generation, Axis{"selection pressure [-]", Scale::linear, std::pair{0.0, 1.0}}};
  pressure.series = {Series{"", c.generation, c.selection_pressure, Style{style::optimized}}};
  Plot failed{"Failed evaluations", generation, Axis{"failed evaluations, running total [-]"}};
  failed.series = {Series{"", c.generation, c.failed_evaluations, Style{style::optimized}}};
  return "<h2>Convergence</h2>\n" + html::figures({render(fitness), render(pressure), render(failed)});
}

// The polish stage: how far the local refinement took the GA's best, and how fast.
std::string polish_section(const Polish& p) {
  if (!p.present) return "";
  std::string out = "<h2>Polish (local refinement)</h2>\n";
  const double change = p.ga_best_overall_fitness != 0 ? 100 * (p.best_overall_fitness / p.ga_best_overall_fitness - 1) : 0;
  out += html::facts({
      {"algorithm", "BOBYQA (NLopt) on the overall fitness, hard regions respected"},
      {"starts", std::to_string(p.starts)},
      {"evaluations", fmt::format("{} ({} failed)", p.evaluations, p.failed_evaluations)},
      {"wall time", duration(p.wall_seconds)},
      {"overall fitness", fmt::format("GA best {:.4g}, polished {:.4g} ({:+.1f} %)", p.ga_best_overall_fitness,
                                      p.best_overall_fitness, change)},
  });
  Plot best{"Polish: best overall fitness", Axis{"polish evaluation [-]"}, Axis{"overall fitness [-]", Scale::log}};
  best.series = {Series{"best of its start", p.evaluation, p.best, Style{style::optimized}}};
  return out + html::figures({render(best)});
}

// The automatic objective normalization: the factor each objective's fitness was multiplied by.
std::string normalization_section(const RunDir& run) {
  if (run.summary.normalization.empty()) return "";
  std::vector<std::vector<std::string>> rows;
  for (const auto& o : run.objectives)
    for (const auto& [name, factor] : run.summary.normalization)
      if (name == o.name) rows.push_back({o.motion, o.name, fmt::format("{:.4g}", factor), fmt::format("{:.4g}", o.scaling)});
  const std::string how = run.summary.normalize == "baseline" ? "1 / the baseline design's unscaled fitness"
                                                               : "1 / the spread of the unscaled fitness over the initial sample";
  return "<h2>Objective normalization</h2>\n" +
         html::facts({{"mode", run.summary.normalize}, {"factor", how}, {"scaling", "the study's scaling × the factor"}}) +
         html::table({"motion", "objective", "factor", "scaling used"}, rows);
}

// Infeasible designs of the GA by reason (which evaluation, step, corner and solver status), the
// most frequent first. A long run has many reasons (one per step that failed, ~90 in a GT3 run):
// the table shows the largest and sums the rest into one row, so the counts still add up.
constexpr std::size_t max_infeasible_rows = 15;

std::string infeasible_section(const io::Infeasible& f) {
  if (!f.present) return "";
  std::string out = "<h2>Infeasible designs</h2>\n";
  if (f.total == 0) return out + "<p>Every design the GA evaluated could be built and swept.</p>\n";
  const auto what = [](const io::Infeasible::Reason& r) -> std::string {
    if (r.kind == "model") return "the model cannot be built";
    if (r.kind == "non_finite") return "an objective is not finite";
    if (r.kind == "instant_axis") return "a step's instantaneous roll or pitch axis is undefined or does not settle";
    return "a step cannot be assembled";
  };
  const auto share = [&](long long count) { return fmt::format("{:.1f}", 100.0 * double(count) / double(f.total)); };
  auto reasons = f.reasons;
  std::stable_sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.count > b.count; });
  const std::size_t shown = reasons.size() > max_infeasible_rows ? max_infeasible_rows - 1 : reasons.size();
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < shown; ++i) {
    const auto& r = reasons[i];
    rows.push_back({what(r), r.evaluation,
                    r.step.empty() && !r.evaluation.empty() ? "not logged" : r.step,  // run directories before steps
                    r.corner, r.status, std::to_string(r.count), share(r.count)});
  }
  if (shown < reasons.size()) {
    long long rest = 0;
    for (std::size_t i = shown; i < reasons.size(); ++i) rest += reasons[i].count;
    rows.push_back({fmt::format("other {} reasons: {} evaluations", reasons.size() - shown, rest), "", "", "", "",
                    std::to_string(rest), share(rest)});
  }
  return out +
         fmt::format("<p>{} evaluations of the GA made a design infeasible; by reason, the most frequent first:</p>\n",
                     f.total) +
         html::table({"reason", "evaluation", "step", "corner", "solver status", "designs", "share [%]"}, rows) +
         fmt::format("<p>All {} reasons: summary.json's <code>infeasible</code> (over the run) and infeasible.csv "
                     "(per generation); convergence.csv counts them per generation by kind, evaluation, corner and "
                     "status.</p>\n",
                     reasons.size());
}

// The sensitivities of the best design as a heat map: each cell shaded by its magnitude
// relative to the largest of its column (red: the fitness rises with the coordinate, blue:
// it falls), so each objective's important coordinates stand out.
std::string sensitivity_section(const io::Sensitivity& s) {
  if (!s.present || s.coordinates.empty()) return "";
  std::vector<std::vector<double>> columns{s.overall};
  for (std::size_t i = 0; i < s.objectives.size(); ++i) {
    columns.emplace_back();
    for (const auto& row : s.values) columns.back().push_back(row[i]);
  }
  std::vector<double> largest;
  for (const auto& c : columns) {
    double m = 0;
    for (double v : c) m = std::isfinite(v) ? std::max(m, std::abs(v)) : m;
    largest.push_back(m);
  }
  std::string table = "<div style=\"overflow-x: auto\"><table>\n<tr><th>coordinate</th><th>overall</th>";
  for (const auto& o : s.objectives) table += "<th>" + escape(o) + "</th>";
  table += "</tr>\n";
  std::vector<std::string> free;
  for (std::size_t r = 0; r < s.coordinates.size(); ++r) {
    table += "<tr><td>" + escape(s.coordinates[r]) + (s.difference[r] == "central" ? "" : " (" + s.difference[r] + ")") + "</td>";
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = columns[c][r];
      const double a = largest[c] > 0 && std::isfinite(v) ? std::abs(v) / largest[c] : 0;
      table += fmt::format("<td class=\"num\" style=\"background: rgba({}, {:.2f})\">{:.2g}</td>",
                           v >= 0 ? "214, 39, 40" : "31, 119, 180", 0.8 * a, v);
    }
    table += "</tr>\n";
    if (std::isfinite(s.overall[r]) && std::abs(s.overall[r]) < 0.01 * largest[0]) free.push_back(s.coordinates[r]);
  }
  table += "</table></div>\n";
  return fmt::format("<h2>Sensitivities of the best design</h2>\n<p>d(fitness)/d(coordinate) per mm, central "
                     "differences of &plusmn;{:g} mm (sensitivity.csv). Coordinates moving the overall fitness by "
                     "less than 1 % of the most sensitive one's rate (free for packaging): {}.</p>\n",
                     s.step, free.empty() ? std::string("none") : escape(fmt::format("{}", fmt::join(free, ", ")))) +
         table;
}

std::string objective_title(const Objective& o) { return o.motion + ": " + o.name; }

std::string objectives_section(const std::vector<Objective>& objectives) {
  std::vector<std::vector<std::string>> rows;
  BarChart shares{"Share of each objective in the overall fitness", "share of the overall fitness [%]"};
  shares.bars = {Bars{"baseline", {}, style::baseline}, Bars{"optimized", {}, style::optimized}};
  for (const auto& o : objectives) {
    rows.push_back({o.motion, o.name, o.channel, fmt::format("{:g}", o.scaling), fmt::format("{:.4g}", o.baseline_fitness),
                    fmt::format("{:.3f}", o.baseline_share), fmt::format("{:.4g}", o.best_fitness),
                    fmt::format("{:.3f}", o.best_share)});
    shares.categories.push_back(objective_title(o));
    shares.bars[0].values.push_back(o.baseline_share);
    shares.bars[1].values.push_back(o.best_share);
  }
  return "<h2>Objectives</h2>\n" +
         html::table({"motion", "objective", "channel", "scaling", "baseline fitness", "baseline share [%]",
                      "optimized fitness", "optimized share [%]"},
                     rows) +
         html::figures({render(shares)}, 700);
}

Plot curve_plot(const Objective& o) {
  const Curve& c = o.curve;
  Plot p{fmt::format("{} ({:.2f} % of the optimized fitness)", o.name, o.best_share), Axis{input_label(o.input_column.input)},
         Axis{column_label(o.channel_column)}};
  const double top = std::max(1.0, c.weight.empty() ? 1.0 : *std::ranges::max_element(c.weight));
  p.y2 = Axis{"weight [-]", Scale::linear, std::pair{0.0, top}};
  // The weight as a shaded area down to zero, behind the curves.
  std::vector<double> wx = c.x, wy = c.weight;
  if (!wx.empty()) {
    wx.insert(wx.end(), {wx.back(), wx.front()});
    wy.insert(wy.end(), {0.0, 0.0});
  }
  p.series = {
      Series{"weight", std::move(wx), std::move(wy), Style{style::weight, 0.8, "", style::weight_fill}, Mark::area, true},
      Series{"baseline", c.x, c.baseline, Style{style::baseline}},
      Series{"optimized", c.x, c.best, Style{style::optimized}},
      Series{"target", c.x, c.target, Style{style::target, 1.4, style::target_dash}},   // dashed, so on top
  };
  return p;
}

std::string curves_section(const std::vector<Objective>& objectives) {
  std::vector<std::string> motions;
  for (const auto& o : objectives)
    if (std::ranges::find(motions, o.motion) == motions.end()) motions.push_back(o.motion);
  std::string out = "<h2>Objective curves</h2>\n<p class=\"note\">Baseline, optimized and target curves over each "
                    "motion; the weight of each step on the right-hand axis.</p>\n";
  for (const auto& motion : motions) {
    std::vector<std::string> svgs;
    for (const auto& o : objectives)
      if (o.motion == motion) svgs.push_back(render(curve_plot(o)));
    out += "<h3>" + escape(motion) + "</h3>\n" + html::figures(svgs);
  }
  return out;
}

// Log axes where the fitness spans more than two decades, as it often does.
Scale fitness_scale(const std::vector<double>& a, const std::vector<double>& b) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const auto* v : {&a, &b})
    for (double f : *v) lo = std::min(lo, f), hi = std::max(hi, f);
  return lo > 0 && hi / lo > 100 ? Scale::log : Scale::linear;
}

// The feasible individuals' fitness of two objectives; rank1_only keeps the Pareto set.
std::pair<std::vector<double>, std::vector<double>> scatter(const Individuals& set, const std::string& a,
                                                            const std::string& b, bool rank1_only) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (size_t i = 0; i < set.rank.size(); ++i)
    if (set.feasible[i] && (!rank1_only || set.rank[i] == 1)) {
      out.first.push_back(set.fitness.at(a)[i]);
      out.second.push_back(set.fitness.at(b)[i]);
    }
  return out;
}

std::string pareto_section(const RunDir& run) {
  std::string out = "<h2>Pareto set</h2>\n";
  std::vector<const Objective*> chosen;
  for (const auto& o : run.objectives) chosen.push_back(&o);
  if (chosen.size() < 2) return out + "<p class=\"note\">A single objective has no Pareto set to show.</p>\n";
  std::ranges::stable_sort(chosen, [](auto* a, auto* b) { return a->best_share > b->best_share; });
  chosen.resize(std::min<size_t>(chosen.size(), 4));
  std::vector<std::string> svgs;
  for (size_t i = 0; i < chosen.size(); ++i)
    for (size_t j = i + 1; j < chosen.size(); ++j) {
      const std::string &a = chosen[i]->name, &b = chosen[j]->name;
      auto [px, py] = scatter(run.population, a, b, false);
      auto [rx, ry] = scatter(run.pareto, a, b, true);
      Plot p{a + " vs " + b, Axis{"f " + a + " [-]", fitness_scale(px, rx)}, Axis{"f " + b + " [-]", fitness_scale(py, ry)}};
      p.series = {Series{"final population", std::move(px), std::move(py), Style{style::population, 2.2}, Mark::points},
                  Series{"Pareto set (rank 1)", std::move(rx), std::move(ry), Style{style::optimized, 2.6}, Mark::points}};
      svgs.push_back(render(p));
    }
  const auto infeasible = std::ranges::count(run.population.feasible, false);
  return out +
         fmt::format("<p class=\"note\">Fitness of pairs of the {} objectives with the largest shares of the optimized "
                     "overall fitness; {} infeasible individuals of the population are not shown.</p>\n",
                     chosen.size(), infeasible) +
         html::figures(svgs);
}

std::string geometry_section(const RunDir& run) {
  // Named as in every other plot of the page, whatever geometry.json calls them.
  std::vector<Geometry> designs = run.designs;
  for (size_t d = 0; d < designs.size() && d < 2; ++d) designs[d].label = d == 0 ? "baseline" : "optimized";
  std::vector<std::string> svgs;
  for (const auto& plot : three_views(designs, run.regions)) svgs.push_back(render(plot));
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : run.points) {
    std::vector<std::string> row = {p.point, p.axle};
    for (const Vec3* v : {&p.baseline, &p.best, &p.delta})
      for (double c : *v) row.push_back(fmt::format("{:.1f}", c));
    row.push_back(fmt::format("{:.1f}", p.distance));
    rows.push_back(std::move(row));
  }
  // The 3-D view: each sweep of the study, baseline and optimized overlaid; without recorded
  // positions the static designs.
  std::vector<SweepScene> scenes;
  for (const auto& s : run.sweeps) {
    SweepScene scene{s.name + ": " + input_label(s.columns[0].input), {}};
    for (size_t d = 0; d < designs.size() && d < s.designs.size(); ++d)
      scene.designs.push_back(animation(designs[d], ChannelTable{designs[d].label, s.columns, s.designs[d]}));
    if (!scene.designs.empty() && !scene.designs[0].input.empty()) scenes.push_back(std::move(scene));
  }
  if (scenes.empty() && !designs.empty()) {
    scenes.push_back({"static position", {}});
    for (const auto& g : designs) scenes[0].designs.push_back(animation(g, {}));
  }
  return "<h2>Suspension geometry</h2>\n<p class=\"note\">ISO 8855 axes (X forward, Y left, Z up), mm. "
         "Design regions are drawn on the left corners.</p>\n" +
         html::figures(svgs, 600) + (scenes.empty() ? "" : "<h3>3-D view</h3>\n" + view3d_html(scenes)) +
         "<h3>Pickup points (mm)</h3>\n" +
         html::table({"point", "axle", "baseline X", "baseline Y", "baseline Z", "optimized X", "optimized Y",
                      "optimized Z", "ΔX", "ΔY", "ΔZ", "distance"},
                     rows);
}

}  // namespace

std::string run_report_html(const RunDir& run) {
  const std::string body = header(run.summary) + convergence_section(run) + infeasible_section(run.infeasible) +
                           polish_section(run.polish) + normalization_section(run) + sensitivity_section(run.sensitivity) +
                           objectives_section(run.objectives) +
                           curves_section(run.objectives) + pareto_section(run) + geometry_section(run);
  return html::document("hardpoint report: " + run.summary.study, body);
}

void write_run_report(const std::filesystem::path& run_dir, const std::filesystem::path& out) {
  io::write_file(out, run_report_html(io::read_run_dir(run_dir)));
}

}  // namespace hardpoint::report
