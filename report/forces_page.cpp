#include "report/forces_page.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/atomic_file.hpp"
#include "report/html.hpp"
#include "report/svg.hpp"

namespace hardpoint::report {
namespace {

// Tension solid, compression dashed: told apart without colour too.
const std::string kTension = "#1b7a3a", kCompression = "#c0392b", kCompressionDash = "6 3";
constexpr std::array<double, 3> kWidths{1.6, 3.2, 5.0};  // by thirds of the case's largest force

std::string number(double v, int decimals = 1) { return fmt::format("{:.{}f}", std::abs(v) < 0.05 ? 0.0 : v, decimals); }

std::vector<Overlay> force_lines(const ForcesPage& page, const CaseForces& c) {
  double largest = 0;
  for (Corner k : kCorners)
    if (page.corners[std::size_t(k)])
      for (const MemberForce& m : c.corner[std::size_t(k)].members) largest = std::max(largest, std::abs(m.force));
  std::vector<Overlay> out;  // tension by width class, then compression
  for (int compression = 0; compression < 2; ++compression)
    for (std::size_t w = 0; w < kWidths.size(); ++w)
      out.push_back({fmt::format("{} up to {:.1f} kN", compression ? "compression" : "tension", largest * double(w + 1) / 3000),
                     Style{compression ? kCompression : kTension, kWidths[w], compression ? kCompressionDash : ""},
                     {}});
  for (Corner k : kCorners) {
    if (!page.corners[std::size_t(k)]) continue;
    const std::string corner(corner_name(k));
    for (const MemberForce& m : c.corner[std::size_t(k)].members) {
      const auto a = page.geometry.points.find(fmt::format("{}_{}", m.ends[0], corner));
      const auto b = page.geometry.points.find(fmt::format("{}_{}", m.ends[1], corner));
      if (m.force == 0 || a == page.geometry.points.end() || b == page.geometry.points.end()) continue;
      const std::size_t w = std::min<std::size_t>(2, std::size_t(3 * std::abs(m.force) / largest));
      out[(m.force < 0 ? 3 : 0) + w].lines.push_back({corner, a->second, b->second});
    }
  }
  std::erase_if(out, [](const Overlay& o) { return o.lines.empty(); });
  return out;
}

std::string corner_tables(const CaseForces& c, Corner k) {
  const CornerForces& f = c.corner[std::size_t(k)];
  const WheelLoad& w = c.load.wheel[std::size_t(k)];
  std::vector<std::vector<std::string>> members, pickups;
  for (const MemberForce& m : f.members)
    members.push_back({std::string(m.name), fmt::format("{}–{}", m.ends[0], m.ends[1]), number(m.force),
                       m.force >= 0 ? "tension" : "compression"});
  for (const PickupForce& p : f.pickups)
    pickups.push_back({std::string(p.name), number(p.force.x()), number(p.force.y()), number(p.force.z()),
                       number(p.force.norm())});
  std::string out = fmt::format("<h3>{}</h3>", corner_name(k));
  out += html::facts({{"contact patch force [N]", fmt::format("{} {} {}", number(w.force.x()), number(w.force.y()), number(w.force.z()))},
                      {"moment [N·m]", fmt::format("{} {} {}", number(w.moment.x()), number(w.moment.y()), number(w.moment.z()))},
                      {"wheel centre force [N]",
                       fmt::format("{} {} {}", number(w.centre_force.x()), number(w.centre_force.y()), number(w.centre_force.z()))}});
  if (f.bar_torque != 0) out += html::facts({{"anti-roll bar torque [N·m]", number(f.bar_torque)}});
  if (f.torsion_bar_torque != 0) out += html::facts({{"torsion bar torque on the rocker [N·m]", number(f.torsion_bar_torque)}});
  out += html::table({"member", "ends", "force [N]", ""}, members);
  out += html::table({"chassis pickup", "Fx [N]", "Fy [N]", "Fz [N]", "|F| [N]"}, pickups);
  return out;
}

}  // namespace

std::string forces_page_html(const ForcesPage& page) {
  std::string body = "<h1>" + escape(page.title) + "</h1>" + html::facts(page.facts) +
                     "<p>Member forces at the pose (docs/forces.md): tension positive, drawn solid in green; "
                     "compression negative, drawn dashed in red; the wider a line, the larger its force. Pickup "
                     "reactions are the forces on the chassis, in the ground frame (ISO 8855).</p>";
  for (const CaseForces& c : page.cases) {
    body += "<h2>Load case " + escape(c.load.name) + "</h2>";
    std::vector<std::string> svgs;
    for (const Plot& p : three_views({page.geometry}, {}, force_lines(page, c))) svgs.push_back(render(p));
    body += html::figures(svgs, 520);
    for (Corner k : kCorners)
      if (page.corners[std::size_t(k)]) body += corner_tables(c, k);
  }
  body += "<p>hardpoint " + escape(page.version) + "</p>";
  return html::document(page.title, body);
}

void write_forces_page(const ForcesPage& page, const std::filesystem::path& out) {
  io::write_file(out, forces_page_html(page));
}

}  // namespace hardpoint::report
