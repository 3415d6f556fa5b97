#include "report/kc_page.hpp"

#include <cmath>
#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "io/kc_table.hpp"
#include "report/html.hpp"
#include "report/style.hpp"
#include "report/svg.hpp"

namespace hardpoint::report {
namespace {

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : (std::isinf(v) ? "rigid" : "-"); }

}  // namespace

std::string kc_page_html(const Model& model, const KcResult& r, const std::string& title, const std::string& version) {
  std::vector<std::vector<std::string>> corner_rows, axle_rows;
  for (const KcGradient& g : r.summary) {
    std::vector<std::string> row{std::string(g.name), std::string(g.unit)};
    if (g.axle) {
      for (Axle a : kAxles) row.push_back(model.has(a) ? cell(g.value[std::size_t(a)]) : "-");
    } else {
      for (Corner c : kCorners) row.push_back(model.has(axle_of(c)) ? cell(g.value[std::size_t(c)]) : "-");
    }
    row.push_back(std::string(g.definition));
    (g.axle ? axle_rows : corner_rows).push_back(row);
  }
  std::string body = "<h1>" + escape(title) + "</h1>" +
                     "<p>The K&amp;C rig (docs/forces.md): the body clamped, the wheels on pads, the compliant corners "
                     "in equilibrium at every step. Gradients at the design position, from the first steps either "
                     "side. Toe positive toe-in, camber positive top out (docs/channels.md); loads in the ground frame "
                     "(ISO 8855).</p>" +
                     (io::kc_left_out(model).empty() ? std::string() : "<p class=\"warning\">" + escape(io::kc_left_out(model)) + "</p>") +
                     "<h2>Summary</h2>" +
                     html::table({"gradient", "unit", "fl", "fr", "rl", "rr", "definition"}, corner_rows) +
                     html::table({"gradient", "unit", "front", "rear", "definition"}, axle_rows);
  for (const KcCurve& c : r.curves) {
    body += "<h2>" + escape(std::string(kc_event_name(c.event))) + "</h2>";
    const std::string x = std::string(kc_event_input(c.event));
    std::vector<std::string> svgs;
    for (auto [what, unit] : {std::pair{"toe", "deg"}, {"camber", "deg"}, {"pad force", "N"}}) {
      Plot p(fmt::format("{}: {}", kc_event_name(c.event), what), Axis{x}, Axis{fmt::format("{} [{}]", what, unit)});
      for (Corner k : kCorners) {
        const auto& states = c.corner[std::size_t(k)];
        if (states.empty()) continue;
        std::vector<double> y;
        for (const KcState& s : states)
          y.push_back(std::string_view(what) == "toe" ? s.toe : std::string_view(what) == "camber" ? s.camber : s.pad_force);
        p.series.push_back({std::string(corner_name(k)), c.input, y, Style{style::corner_colour(corner_name(k))}});
      }
      svgs.push_back(render(p));
    }
    body += html::figures(svgs);
  }
  body += "<p>hardpoint " + escape(version) + "</p>";
  return html::document(title, body);
}

void write_kc_page(const Model& model, const KcResult& r, const std::string& title, const std::string& version,
                   const std::filesystem::path& out) {
  io::write_file(out, kc_page_html(model, r, title, version));
}

}  // namespace hardpoint::report
