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
    for (std::size_t i = 0; i < r.layout.ids.size(); ++i) {
      const Column& col = r.layout.ids[i];
      if (col.kind != Column::Kind::Position || col.corner != c) continue;
      const std::string key = position_key(col);
      g.points[key][std::size_t(col.xyz)] = r.at(0, i);
      g.corners[key] = corner_name(c);
    }
    for (auto [a, b] : layout.links)
      g.links.emplace_back(fmt::format("{}_{}", layout.name(a), corner_name(c)),
                           fmt::format("{}_{}", layout.name(b), corner_name(c)));
    const auto element = [&](Element::Kind kind, std::pair<Point, Point> ends) {
      g.elements.push_back({kind, fmt::format("{}_{}", layout.name(ends.first), corner_name(c)),
                            fmt::format("{}_{}", layout.name(ends.second), corner_name(c))});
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
    Wheel& w = g.wheels[std::string(corner_name(c))];
    w = {g.points.at(fmt::format("TIRE_WheelCentre_{}", corner_name(c))),
         {m.spin_axis.x(), m.spin_axis.y(), m.spin_axis.z()},
         2 * m.wheel_radius,
         m.tire_width};
    for (const TypePoint& t : layout.points)
      if (t.body == kUpright) w.carrier.push_back(fmt::format("{}_{}", t.name, corner_name(c)));
  }
  // A U-bar's tube runs across the car, from one side's bearing to the other's (a T-bar's
  // lever halves meet at its junction: the layout's links draw it).
  for (Axle a : kAxles)
    if (model.has(a) && model.spec.axle(a).bar.type == BarSpec::Type::UBar)
      g.links.emplace_back(fmt::format("CHAS_BarPnt_{}", corner_name(corner_of(a, Side::Left))),
                           fmt::format("CHAS_BarPnt_{}", corner_name(corner_of(a, Side::Right))));
  // A third spring runs across the car between the two rockers.
  for (Axle a : kAxles)
    if (model.has(a) && model.spec.axle(a).third_spring.kind() == ThirdSpring::Rockers)
      g.elements.push_back({Element::Kind::spring, fmt::format("ROCK_3rdPnt_{}", corner_name(corner_of(a, Side::Left))),
                            fmt::format("ROCK_3rdPnt_{}", corner_name(corner_of(a, Side::Right)))});
  return g;
}

}  // namespace hardpoint
