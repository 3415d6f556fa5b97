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
  // Every member drawn: its end keys, the view's corner (none for one across the car), its force.
  struct Drawn {
    std::string a, b, corner;
    double force;
  };
  std::vector<Drawn> drawn;
  for (Corner k : kCorners) {
    if (!page.corners[std::size_t(k)]) continue;
    const std::string corner(corner_name(k));
    for (const MemberForce& m : c.corner[std::size_t(k)].members)
      drawn.push_back({fmt::format("{}_{}", m.ends[0], corner), fmt::format("{}_{}", m.ends[1], corner), corner, m.force});
  }
  for (Axle a : kAxles)
    if (const std::optional<SolidAxleForces>& f = c.solid[std::size_t(a)])
      for (const AxleMemberForce& m : f->members)  // one across the car in the left corner's views, as drawn
        drawn.push_back({fmt::format("{}_{}", axle_point_name(m.a), m.where), fmt::format("{}_{}", axle_point_name(m.b), m.where),
                         std::string(m.where == axle_name(a) ? corner_name(corner_of(a, Side::Left)) : m.where), m.force});
  double largest = 0;
  for (const Drawn& d : drawn) largest = std::max(largest, std::abs(d.force));
  std::vector<Overlay> out;  // tension by width class, then compression
  for (int compression = 0; compression < 2; ++compression)
    for (std::size_t w = 0; w < kWidths.size(); ++w)
      out.push_back({fmt::format("{} up to {:.1f} kN", compression ? "compression" : "tension", largest * double(w + 1) / 3000),
                     Style{compression ? kCompression : kTension, kWidths[w], compression ? kCompressionDash : ""},
                     {}});
  for (const Drawn& d : drawn) {
    const auto a = page.geometry.points.find(d.a), b = page.geometry.points.find(d.b);
    if (d.force == 0 || a == page.geometry.points.end() || b == page.geometry.points.end()) continue;
    const std::size_t w = std::min<std::size_t>(2, std::size_t(3 * std::abs(d.force) / largest));
    out[(d.force < 0 ? 3 : 0) + w].lines.push_back({d.corner, a->second, b->second});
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
  if (f.third_spring != 0) out += html::facts({{"third spring between the rockers [N, tension +]", number(f.third_spring)}});
  out += html::table({"member", "ends", "force [N]", ""}, members);
  out += html::table({"chassis pickup", "Fx [N]", "Fy [N]", "Fz [N]", "|F| [N]"}, pickups);
  return out;
}

// A solid axle's loads, members and pickups (docs/forces.md, "Solid axles").
std::string solid_axle_tables(const CaseForces& c, const Model& model, Axle a) {
  const SolidAxleForces& f = *c.solid[std::size_t(a)];
  const SolidAxleModel& m = *model.solid_axle(a);
  std::vector<std::vector<std::string>> members, pickups;
  for (const AxleMemberForce& x : f.members)
    members.push_back({std::string(x.name), std::string(x.where), fmt::format("{}–{}", axle_point_name(x.a), axle_point_name(x.b)),
                       number(x.force), x.force >= 0 ? "tension" : "compression"});
  for (const AxlePickupForce& p : f.pickups)
    pickups.push_back({std::string(axle_point_name(p.point)), std::string(p.where), number(p.force.x()), number(p.force.y()),
                       number(p.force.z()), number(p.force.norm())});
  std::string out = fmt::format("<h3>{} axle: {}</h3>", axle_name(a), escape(axle_layout_name(m.spec.links, m.spec.lateral)));
  std::vector<std::pair<std::string, std::string>> facts;
  for (Side s : {Side::Left, Side::Right}) {
    const Corner k = corner_of(a, s);
    const WheelLoad& w = c.load.wheel[std::size_t(k)];
    facts.push_back({fmt::format("{}: contact patch force [N], moment [N·m], wheel centre force [N]", corner_name(k)),
                     fmt::format("{} {} {}; {} {} {}; {} {} {}", number(w.force.x()), number(w.force.y()), number(w.force.z()),
                                 number(w.moment.x()), number(w.moment.y()), number(w.moment.z()), number(w.centre_force.x()),
                                 number(w.centre_force.y()), number(w.centre_force.z()))});
  }
  if (m.spec.lateral == LateralLocator::Watt)
    facts.push_back({"Watt's centre bar on the axle at AXLE_WatPiv [N]",
                     fmt::format("{} {} {}", number(f.watt_pivot.x()), number(f.watt_pivot.y()), number(f.watt_pivot.z()))});
  out += html::facts(facts);
  out += html::table({"member", "where", "ends", "force [N]", ""}, members);
  out += html::table({"chassis pickup", "where", "Fx [N]", "Fy [N]", "Fz [N]", "|F| [N]"}, pickups);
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
    for (Axle a : kAxles)
      if (c.solid[std::size_t(a)] && page.model) body += solid_axle_tables(c, *page.model, a);
  }
  body += "<p>hardpoint " + escape(page.version) + "</p>";
  return html::document(page.title, body);
}

void write_forces_page(const ForcesPage& page, const std::filesystem::path& out) {
  io::write_file(out, forces_page_html(page));
}

}  // namespace hardpoint::report
