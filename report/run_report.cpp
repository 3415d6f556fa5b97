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
      {"ranks", std::to_string(s.ranks)},
      {"population", std::to_string(s.population)},
      {"generations", std::to_string(s.generations)},
      {"convergence generation", std::to_string(s.convergence_generation)},
      {"overall fitness",
       fmt::format("baseline {:.4g}, optimized {:.4g}{}", s.baseline_overall_fitness, s.best_overall_fitness, change)},
      {"objectives combined by", s.overall == "mean" ? "mean (eq. 31)" : s.overall},
      {"best design evaluated at generation", s.best_generation ? std::to_string(*s.best_generation) : "-"},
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
      Series{"best ever", c.generation, c.best_ever, Style{style::optimized, 1.2, "2 2"}},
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

// Several islands: each one's best against the generation, and the migrants they took in.
std::string islands_section(const io::Islands& is) {
  if (!is.present) return "";
  static const char* palette[] = {"#1f5fa8", "#d6402b", "#2e9a4a", "#8a5cc2", "#e08a1e", "#17a2b8", "#6b4226", "#c2185b"};
  const Axis generation{"generation [-]"};
  Plot best{"Best overall fitness of each island", generation, Axis{"overall fitness [-]", Scale::log}};
  for (std::size_t k = 0; k < is.best.size(); ++k)
    best.series.push_back(Series{is.best.size() <= 16 ? fmt::format("island {}", k) : "", is.generation[k], is.best[k],
                                 Style{palette[k % std::size(palette)], 1.2}});
  // Per migration generation: the migrants sent and those taken in, over every island.
  std::vector<double> at, sent, taken;
  double all_sent = 0, all_taken = 0;
  for (const auto& m : is.migrations) {
    if (at.empty() || at.back() != m.generation) at.push_back(m.generation), sent.push_back(0), taken.push_back(0);
    sent.back() += m.sent, taken.back() += m.accepted;
    all_sent += m.sent, all_taken += m.accepted;
  }
  Plot moved{"Migrants sent and taken in", generation, Axis{"migrants, all islands [-]"}};
  moved.series = {Series{"sent", at, sent, Style{style::baseline, 1.2, "4 3"}},
                  Series{"taken in", at, taken, Style{style::optimized}, Mark::points}};
  return "<h2>Islands</h2>\n" +
         fmt::format("<p>{} islands, each its own population and seed; every {} generations each sent its {} best to "
                     "{} ({} topology). {} migrations: {} migrants sent, {} taken in (an arrival is taken when it "
                     "beats a member and is not a copy of one). islands.csv has each island's rows, migrations.csv "
                     "every migration.</p>\n",
                     is.count, is.migration_interval, is.migrants,
                     is.topology == "ring" ? "the next island" : "every other island", is.topology,
                     is.migrations.size(), all_sent, all_taken) +
         html::figures({render(best), render(moved)});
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

// The archive's designs in parallel coordinates: one vertical axis per objective (its fitness,
// scaled from the archive's least to its largest), each design a line, the one of least overall
// fitness drawn over the others; then each design's pickup points.
std::string parallel_coordinates(const RunDir& run) {
  const Individuals& a = run.archive;
  const std::size_t n = a.overall.size(), m = run.objectives.size();
  if (n == 0 || m < 2) return "";
  const double left = 60, right = 30, top = 36, height = 260, bottom = 160;
  const double step = std::max(44.0, 760.0 / double(m - 1)), width = left + right + step * double(m - 1);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<double, double>> range(m, {inf, -inf});
  for (std::size_t j = 0; j < m; ++j)
    for (double f : a.fitness.at(run.objectives[j].name)) range[j] = {std::min(range[j].first, f), std::max(range[j].second, f)};
  const auto x = [&](std::size_t j) { return left + step * double(j); };
  // Logarithmic where the archive spans more than a factor 100 (the fitness of one outlier would
  // flatten every other line), linear otherwise.
  std::vector<bool> log(m);
  for (std::size_t j = 0; j < m; ++j) log[j] = range[j].first > 0 && range[j].second > 100 * range[j].first;
  const auto y = [&](std::size_t j, double f) {
    const auto at = [&](double v) { return log[j] ? std::log(v) : v; };
    const double span = at(range[j].second) - at(range[j].first);
    return top + height * (span > 0 ? 1 - (at(f) - at(range[j].first)) / span : 0.5);
  };
  const std::size_t best = std::size_t(std::min_element(a.overall.begin(), a.overall.end()) - a.overall.begin());
  std::string svg = fmt::format(
      "<svg class=\"parallel\" xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {:.0f} {:.0f}\" width=\"{:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n",
      width, top + height + bottom, width);
  const auto line = [&](std::size_t i, const std::string& colour, double stroke, double opacity) {
    std::string points;
    for (std::size_t j = 0; j < m; ++j)
      points += fmt::format("{:.1f},{:.1f} ", x(j), y(j, a.fitness.at(run.objectives[j].name)[i]));
    return fmt::format(
        "<polyline data-design=\"{}\" points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
        "stroke-opacity=\"{}\"><title>design {}: overall fitness {:.5g}</title></polyline>\n",
        i, points, colour, stroke, opacity, i, a.overall[i]);
  };
  for (std::size_t i = 0; i < n; ++i)
    if (i != best) svg += line(i, style::baseline, 1.2, 0.35);
  svg += line(best, style::optimized, 3, 1);
  for (std::size_t j = 0; j < m; ++j) {
    svg += fmt::format("<line x1=\"{0:.1f}\" x2=\"{0:.1f}\" y1=\"{1:.1f}\" y2=\"{2:.1f}\" stroke=\"#333\"/>\n", x(j), top,
                       top + height);
    // The limits staggered on two rows, so that neighbours' do not overlap; "log" under a log axis.
    const double stagger = j % 2 ? 12 : 0;
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.3g}</text>\n", x(j), top - 6 - stagger,
                       range[j].second);
    svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{:.3g}{}</text>\n", x(j),
                       top + height + 14 + stagger, range[j].first, log[j] ? " log" : "");
    svg += fmt::format("<text transform=\"translate({:.1f},{:.1f}) rotate(-50)\" text-anchor=\"end\">{}</text>\n", x(j) + 4,
                       top + height + 40, escape(run.objectives[j].name));
  }
  svg += "</svg>\n";
  std::string out = fmt::format(
      "<h3>The archive in parallel coordinates</h3>\n<p class=\"note\">The {} non-dominated feasible designs kept from "
      "all those evaluated (archive.csv): one axis per objective, its fitness from the archive's least (bottom) to its "
      "largest (top), logarithmic where they differ more than 100 times; each design a line, design {} (the least overall fitness of the archive) in red. "
      "<code>hardpoint pick RUN --design N -o design.yaml</code> writes design N as a model file.</p>\n",
      n, best);
  out += "<div class=\"figure\">" + svg + "</div>\n";
  // Each design's overall fitness and pickup points (coordinates x, y, z of each varied point).
  std::string points;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::vector<std::string>> rows;
    for (std::size_t c = 0; c + 2 < a.coordinate_names.size(); c += 3) {
      const std::string& name = a.coordinate_names[c];
      rows.push_back({name.substr(0, name.size() - 2), fmt::format("{:.1f}", a.coordinates[i][c]),
                      fmt::format("{:.1f}", a.coordinates[i][c + 1]), fmt::format("{:.1f}", a.coordinates[i][c + 2])});
    }
    points += fmt::format("<details data-design=\"{}\"><summary>design {}{}: overall fitness {:.5g}</summary>\n{}</details>\n",
                          i, i, i == best ? " (least overall fitness)" : "", a.overall[i],
                          html::table({"point", "X", "Y", "Z"}, rows));
  }
  return out + points;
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
         html::figures(svgs) + parallel_coordinates(run);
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
  const std::string body = header(run.summary) + convergence_section(run) + islands_section(run.islands) +
                           infeasible_section(run.infeasible) +
                           polish_section(run.polish) + normalization_section(run) + sensitivity_section(run.sensitivity) +
                           objectives_section(run.objectives) +
                           curves_section(run.objectives) + pareto_section(run) + geometry_section(run);
  return html::document("hardpoint report: " + run.summary.study, body);
}

void write_run_report(const std::filesystem::path& run_dir, const std::filesystem::path& out) {
  io::write_file(out, run_report_html(io::read_run_dir(run_dir)));
}

}  // namespace hardpoint::report
