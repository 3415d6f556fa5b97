#include "kinematics/drawing.hpp"

#include <fmt/format.h>

#include "kinematics/solid_axle_forces.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint {

Geometry static_geometry(const Model& model, const std::string& label) {
  std::optional<Geometry> g = geometry_at(model, label, {});
  if (!g) throw std::invalid_argument("static_geometry: the static position cannot be solved");
  return *g;
}

namespace {

// A solid axle (which has no corners, so no position columns) at its solved pose: its points,
// a side's keyed by its corner and the central ones by the axle (drawn in the left corner's views), its
// links and springs, the axle tube between the wheel centres with its brackets, and its wheels.
void add_solid_axle(const SolidAxleModel& m, const Pose& pose, const BodyPose& body, Geometry& g) {
  auto key = [&](std::string_view point, std::optional<Side> side) {
    return fmt::format("{}_{}", point, axle_place(m.axle, side));
  };
  auto side_of = [&](AxlePoint p, Side s) { return per_side(p, m.spec.links) ? std::optional<Side>(s) : std::nullopt; };
  auto put = [&](const std::string& k, const Vec3& body_frame, std::optional<Side> side) {
    const Vec3 p = body.to_ground(body_frame);
    g.points[k] = {p.x(), p.y(), p.z()};
    g.corners[k] = corner_name(corner_of(m.axle, side.value_or(Side::Left)));
  };
  const std::string centre = key("AXLE_Centre", std::nullopt);
  put(centre, pose.body[0].apply(m.centre), std::nullopt);
  for (Side s : {Side::Left, Side::Right}) {
    const std::size_t i = std::size_t(s);
    const std::string wheel = key("TIRE_WheelCentre", s);
    put(wheel, pose.body[0].apply(m.wheel_centre[i]), s);
    g.links.emplace_back(centre, wheel);
    const Vec3 axis = body.rotation * (pose.body[0].rotation * m.spin_axis[i]);
    Wheel& w = g.wheels[std::string(corner_name(corner_of(m.axle, s)))];
    w = {g.points.at(wheel), {axis.x(), axis.y(), axis.z()}, 2 * m.wheel_radius, m.spec.wheel.tire_width};
  }
  for (AxlePoint p : axle_points(m.spec.links, m.spec.lateral)) {
    const std::string_view name = axle_point_name(p);
    const int on = name.starts_with("CHAS_") ? kChassis : name.starts_with("WATT_") ? 1 : 0;
    for (Side s : {Side::Left, Side::Right}) {
      const std::optional<Side> side = side_of(p, s);
      if (!side && s == Side::Right) continue;
      const std::string k = key(name, side);
      put(k, on == kChassis ? m(p, s) : pose.body[std::size_t(on)].apply(m(p, s)), side);
      // The axle's brackets: each of its points to its side's wheel centre, or to its centre.
      if (on == 0) g.links.emplace_back(side ? key("TIRE_WheelCentre", side) : centre, k);
      if (on == 0 && side) g.wheels[std::string(corner_name(corner_of(m.axle, s)))].carrier.push_back(k);
      if (on == 1) g.links.emplace_back(key("AXLE_WatPiv", std::nullopt), k);
    }
  }
  for (const AxleLink& l : m.links)
    g.links.emplace_back(key(axle_point_name(l.axle_end), l.side), key(axle_point_name(l.chassis_end), l.side));
  for (Side s : {Side::Left, Side::Right})
    g.elements.push_back({Element::Kind::coilover, key("AXLE_SprPnt", s), key("CHAS_SprPnt", s)});
}

}  // namespace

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
  for (Axle a : kAxles)
    if (model.solid_axle(a)) {
      const SolvedCar car = solve_car(model, state);
      if (car.failure) return std::nullopt;
      add_solid_axle(*model.solid_axle(a), car.solid_pose[std::size_t(a)], car.body, g);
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
