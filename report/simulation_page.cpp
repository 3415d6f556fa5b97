#include "report/simulation_page.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "kinematics/channels.hpp"
#include "report/channels.hpp"
#include "report/html.hpp"
#include "report/style.hpp"
#include "report/svg.hpp"
#include "report/view3d.hpp"

namespace hardpoint::report {
namespace {

std::vector<double> column(const ChannelTable& t, size_t c) {
  std::vector<double> out;
  for (const auto& row : t.rows) out.push_back(row[c]);
  return out;
}

void check(const SimulationPage& page) {
  for (const auto& t : page.designs) {
    if (t.columns.empty()) throw std::invalid_argument(fmt::format("sweep of {} has no columns", t.label));
    if (t.columns[0].kind != Column::Kind::Input || !(t.columns[0] == page.designs[0].columns[0]))
      throw std::invalid_argument(fmt::format("cannot overlay {} over {} and {} over {}", t.label,
                                              column_name(t.columns[0]), page.designs[0].label,
                                              column_name(page.designs[0].columns[0])));
    for (const auto& row : t.rows)
      if (row.size() != t.columns.size())
        throw std::invalid_argument(fmt::format("sweep of {}: a row has {} values for {} columns", t.label, row.size(),
                                                t.columns.size()));
  }
}

// One plot per channel, in the order the channels first appear. Comparing two designs, the
// legend is factored: a colour per corner or axle, a line style per design.
std::vector<Plot> channel_plots(const SimulationPage& page) {
  const bool compare = page.designs.size() > 1;
  const std::string x_label = input_label(page.designs[0].columns[0].input);
  std::vector<Plot> plots;
  std::vector<std::vector<std::string>> wheres;   // per plot, the corners and axles drawn
  for (size_t d = 0; d < page.designs.size(); ++d) {
    const ChannelTable& t = page.designs[d];
    const std::vector<double> x = column(t, 0);
    for (size_t c = 1; c < t.columns.size(); ++c) {
      const Column& col = t.columns[c];
      if (col.kind != Column::Kind::Channel) continue;
      const ChannelInfo& info = col.info();
      auto plot = std::ranges::find(plots, info.name, &Plot::title);
      if (plot == plots.end()) {
        plots.push_back(Plot{std::string(info.name), Axis{x_label}, Axis{channel_label(info)}});
        wheres.emplace_back();
        plot = plots.end() - 1;
      }
      const std::string where(info.scope == Scope::Corner ? corner_name(col.corner)
                              : info.scope == Scope::Axle ? axle_name(col.axle)
                                                          : "");
      auto& drawn = wheres[plot - plots.begin()];
      if (!where.empty() && std::ranges::find(drawn, where) == drawn.end()) drawn.push_back(where);
      const std::string name = compare ? "" : where.empty() ? t.label : where;
      plot->series.push_back(Series{name, x, column(t, c), Style{style::corner_colour(where), 1.6, style::design_dash(d)}});
    }
  }
  if (compare)
    for (size_t p = 0; p < plots.size(); ++p) {
      // Series without points only add their legend entry.
      for (const auto& where : wheres[p]) plots[p].series.push_back(Series{where, {}, {}, Style{style::corner_colour(where)}});
      for (size_t d = 0; d < page.designs.size(); ++d)
        plots[p].series.push_back(
            Series{page.designs[d].label, {}, {}, Style{style::corner_colour(""), 1.6, style::design_dash(d)}});
    }
  return plots;
}

}  // namespace

std::string simulation_page_html(const SimulationPage& page) {
  if (page.designs.empty()) throw std::invalid_argument("a simulation page needs at least one sweep");
  check(page);
  std::string labels;
  for (size_t d = 0; d < page.designs.size(); ++d)
    labels += (d ? "; " : "") + page.designs[d].label + (page.designs.size() > 1 ? (d ? " (dashed)" : " (solid)") : "");
  std::string body = "<h1>" + escape(page.title) + "</h1>\n" +
                     html::facts({{"designs", labels},
                                  {"input", input_label(page.designs[0].columns[0].input)},
                                  {"steps", std::to_string(page.designs[0].rows.size())},
                                  {"hardpoint", page.version}});
  std::vector<std::string> svgs;
  for (const auto& plot : channel_plots(page)) svgs.push_back(render(plot));
  body += "<h2>Channels</h2>\n" + html::figures(svgs);
  if (!page.geometry.empty()) {
    svgs.clear();
    for (const auto& plot : three_views(page.geometry, {})) svgs.push_back(render(plot));
    body += "<h2>Suspension geometry</h2>\n<p class=\"note\">Static position; ISO 8855 axes (X forward, Y left, "
            "Z up), mm.</p>\n" + html::figures(svgs, 600);
    SweepScene scene{input_label(page.designs[0].columns[0].input), {}};
    for (size_t d = 0; d < page.geometry.size() && d < page.designs.size(); ++d)
      scene.designs.push_back(animation(page.geometry[d], page.designs[d]));
    body += "<h2>3-D view</h2>\n<p class=\"note\">The whole linkage at each step of the sweep (with position columns; "
            "otherwise at the static position).</p>\n" + view3d_html({scene});
  }
  return html::document(page.title, body);
}

void write_simulation_page(const SimulationPage& page, const std::filesystem::path& out) {
  io::write_file(out, simulation_page_html(page));
}

}  // namespace hardpoint::report
