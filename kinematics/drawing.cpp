#include "kinematics/drawing.hpp"

#include <fmt/format.h>

#include "kinematics/sweep.hpp"

namespace hardpoint {

Geometry static_geometry(const Model& model, const std::string& label) {
  std::optional<Geometry> g = geometry_at(model, label, {});
  if (!g) throw std::invalid_argument("static_geometry: the static position cannot be solved");
  return *g;
}

std::optional<Geometry> geometry_at(const Model& model, const std::string& label, const MotionState& state) {
  SweepOptions opt;
  opt.positions = true;
  const SweepResult r =
      run_sweep(model, SweepSpec{Motion::Heave, state[Motion::Heave], state[Motion::Heave], 1, state, {}, {}}, opt);
  if (r.rows == 0) return std::nullopt;
  Geometry g;
  g.label = label;
  for (Corner c : kCorners) {
    if (!model.has(axle_of(c))) continue;
    const AxleLayout& layout = model.corner(c).layout;
    std::vector<std::string> names;
    for (const TypePoint& t : layout.points) names.emplace_back(point_name(t.point));
    names.insert(names.end(), {"TIRE_WheelCentre", "TIRE_ContactPatch"});
    for (const std::string& name : names) {
      const std::string key = fmt::format("{}_{}", name, corner_name(c));
      auto& p = g.points[key];
      for (int k = 0; k < 3; ++k) p[k] = r.at(0, *r.layout.find(fmt::format("{}_{}", key, "xyz"[k])));
    }
    for (auto [a, b] : layout.links)
      g.links.emplace_back(fmt::format("{}_{}", point_name(a), corner_name(c)),
                           fmt::format("{}_{}", point_name(b), corner_name(c)));
    const auto element = [&](Element::Kind kind, std::pair<Point, Point> ends) {
      g.elements.push_back({kind, fmt::format("{}_{}", point_name(ends.first), corner_name(c)),
                            fmt::format("{}_{}", point_name(ends.second), corner_name(c))});
    };
    if (!layout.coil_spring()) {  // a torsion bar on the rocker axis: the damper alone has ends
      element(Element::Kind::damper, layout.damper);
    } else if (layout.spring == layout.damper) {
      element(Element::Kind::coilover, layout.spring);
    } else {
      element(Element::Kind::spring, layout.spring);
      element(Element::Kind::damper, layout.damper);
    }
    const CornerModel& m = model.corner(c);
    g.wheels[std::string(corner_name(c))] = {g.points.at(fmt::format("TIRE_WheelCentre_{}", corner_name(c))),
                                             {m.spin_axis.x(), m.spin_axis.y(), m.spin_axis.z()},
                                             2 * m.wheel_radius,
                                             m.tire_width};
  }
  // A U-bar's tube runs across the car, from one side's bearing to the other's (a T-bar's
  // lever halves meet at its junction: the layout's links draw it).
  for (Axle a : kAxles)
    if (model.has(a) && model.spec.axle(a).bar.type == BarSpec::Type::UBar)
      g.links.emplace_back(fmt::format("CHAS_BarPnt_{}", corner_name(corner_of(a, Side::Left))),
                           fmt::format("CHAS_BarPnt_{}", corner_name(corner_of(a, Side::Right))));
  return g;
}

}  // namespace hardpoint
