#include "io/exchange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "io/model_file.hpp"

namespace hardpoint::io {
namespace {

// Vehicle data no exchange format carries; reported whenever used.
constexpr VehicleSpec kDefaultVehicle{1000, 0.5, 400, 0.6, 0.0};
// The drawings' rim and tyre width when neither file nor options give them, as tyre fractions.
constexpr double kRimFraction = 0.7, kWidthFraction = 0.35;
// Two contact patches closer than this in height are on the same ground plane (mm).
constexpr double kGroundTolerance = 1e-6;

std::string where(Axle a, Side s) {
  return fmt::format("{} axle, {} side", axle_name(a), s == Side::Left ? "left" : "right");
}

AxleLayout layout(const ExchangeLayout& l) { return axle_layout(l.type, l.actuation, l.bar); }

// The layout's point names and kWheelCentre, sorted.
std::vector<std::string> names_of(const ExchangeLayout& l) {
  std::vector<std::string> names{std::string(kWheelCentre)};
  for (const TypePoint& t : layout(l).points) names.emplace_back(t.name);
  std::ranges::sort(names);
  return names;
}

std::vector<std::string> names_of(const std::map<std::string, Vec3>& points) {
  std::vector<std::string> names;
  for (const auto& kv : points) names.push_back(kv.first);
  return names;  // a map's keys: sorted
}

// Every layout there is, once: the rod labelled a pull rod on the upper arm, else a push rod
// (the label changes nothing but the name); bars without their stiffness.
std::vector<ExchangeLayout> all_layouts() {
  std::vector<ActuationSpec> actuations{{}};
  for (Mount m : {Mount::LowerArm, Mount::UpperArm, Mount::Upright})
    for (auto [damper, torsion_bar] : {std::pair{false, false}, {true, false}, {true, true}})
      actuations.push_back(
          {m == Mount::UpperArm ? Actuation::PullRod : Actuation::PushRod, m, damper, torsion_bar, std::nullopt});
  std::vector<BarSpec> bars{{}};
  for (BarSpec::Type t : {BarSpec::Type::UBar, BarSpec::Type::TBar})
    for (Mount m : {Mount::Rocker, Mount::LowerArm, Mount::UpperArm, Mount::Upright}) bars.push_back({t, m, 0});
  std::vector<ExchangeLayout> out;
  for (const SuspensionTypeInfo* t : suspension_types())
    for (const ActuationSpec& a : actuations)
      for (const BarSpec& b : bars)
        if (layout_problem(t->type, a, b).empty()) out.push_back({t->type, a, b});
  return out;
}

// The axle's layout: the file's, else the template's where it has the points given, else the
// one the points make (said in a note). Without one, the nearest (fewest points missing or
// extra; the template's first) names what is missing and what does not belong.
ExchangeLayout layout_for(const ExchangeAxle& x, const AxleSpec* base, Axle a, std::vector<std::string>& notes) {
  if (x.layout) return *x.layout;
  const std::vector<std::string> given = names_of(x.left);
  if (base) {
    const ExchangeLayout from_base{base->type, base->actuation, base->bar};
    if (names_of(from_base) == given) return from_base;
  }
  if (const std::optional<ExchangeLayout> l = layout_of(given)) {
    if (!(*l == exchange_layouts().front()))
      notes.push_back(fmt::format("{} axle: a {}, as its points say (the file does not name its layout){}", axle_name(a),
                                  layout(*l).what(),
                                  l->bar.type == BarSpec::Type::None
                                      ? ""
                                      : "; the anti-roll bar's stiffness is not in the file: 0 N m/deg (no bar rates; "
                                        "give it in the model file or with --template)"));
    return *l;
  }
  std::vector<ExchangeLayout> candidates(exchange_layouts().begin(), exchange_layouts().end());
  if (base) candidates.insert(candidates.begin(), ExchangeLayout{base->type, base->actuation, base->bar});
  const auto distance = [&](const ExchangeLayout& l) {
    std::vector<std::string> differ;
    std::ranges::set_symmetric_difference(names_of(l), given, std::back_inserter(differ));
    return differ.size();
  };
  return *std::ranges::min_element(candidates, {}, distance);
}

Hardpoints points_of(const std::map<std::string, Vec3>& given, const ExchangeLayout& l, const std::string& source,
                     Axle a, Side s) {
  const std::vector<std::string> want = names_of(l), have = names_of(given);
  std::vector<std::string> missing, extra;
  std::ranges::set_difference(want, have, std::back_inserter(missing));
  std::ranges::set_difference(have, want, std::back_inserter(extra));
  if (!missing.empty() || !extra.empty())
    throw InputError(fmt::format("{}: {}: {}{}{} (a {} has {})", source, where(a, s),
                                 missing.empty() ? "" : fmt::format("missing points {}", fmt::join(missing, ", ")),
                                 missing.empty() || extra.empty() ? "" : "; ",
                                 extra.empty() ? "" : fmt::format("not points of it: {}", fmt::join(extra, ", ")),
                                 layout(l).what(), fmt::join(want, ", ")));
  Hardpoints h;
  for (const TypePoint& t : layout(l).points) at(h, t.name) = given.at(std::string(t.name));
  return h;
}

// A Pitman arm's linkage from the axle's single points: each of them once, nothing else.
PitmanPoints pitman_points_of(const std::map<std::string, Vec3>& given, const std::string& source, Axle a) {
  PitmanPoints out{};
  std::vector<std::string> missing, extra;
  for (std::size_t i = 0; i < kPitmanPointCount; ++i) {
    const auto it = given.find(std::string(kPitmanPointNames[i]));
    if (it == given.end()) missing.emplace_back(kPitmanPointNames[i]);
    else out[i] = it->second;
  }
  for (const auto& kv : given)
    if (std::ranges::find(kPitmanPointNames, kv.first) == kPitmanPointNames.end()) extra.push_back(kv.first);
  if (!missing.empty() || !extra.empty())
    throw InputError(fmt::format("{}: {} axle, its steering's single points: {}{}{} (a pitman_arm steering has {})", source,
                                 axle_name(a), missing.empty() ? "" : fmt::format("missing {}", fmt::join(missing, ", ")),
                                 missing.empty() || extra.empty() ? "" : "; ",
                                 extra.empty() ? "" : fmt::format("not points of it: {}", fmt::join(extra, ", ")),
                                 fmt::join(kPitmanPointNames, ", ")));
  return out;
}

bool mirrors(const std::map<std::string, Vec3>& left, const std::map<std::string, Vec3>& right) {
  if (left.size() != right.size()) return false;
  for (const auto& [name, p] : left) {
    const auto it = right.find(name);
    if (it == right.end() || (mirror(p) - it->second).norm() > 1e-9) return false;
  }
  return true;
}

// 1000 or 25.4 times off the range of real cars: the unit mistake that gives the value.
std::string unit_hint(double v, double lo, double hi) {
  for (auto [factor, hint] : {std::pair{1000.0, "metres read as mm"}, {0.001, "mm read as metres"},
                              {25.4, "inches read as mm"}, {1 / 25.4, "mm read as inches"}})
    if (v * factor >= lo && v * factor <= hi) return fmt::format(": a file in {}?", hint);
  return "";
}

void plausible(double v, double lo, double hi, const std::string& source, const std::string& what) {
  if (!(v >= lo && v <= hi))
    throw InputError(fmt::format("{}: implausible car: {} is {:.6g} mm, expected {:g}-{:g} mm{}", source, what, v,
                                 lo, hi, unit_hint(v, lo, hi)));
}

}  // namespace

bool ExchangeLayout::operator==(const ExchangeLayout& o) const {
  const auto key = [](const ExchangeLayout& l) {
    const bool rod = l.actuation.rocker(), bar = l.bar.type != BarSpec::Type::None;
    return std::tuple(l.type, l.actuation.type, rod ? l.actuation.rod_on : Mount::Rocker, rod && l.actuation.damper,
                      rod && l.actuation.torsion_bar, l.bar.type, bar ? l.bar.on : Mount::Rocker,
                      bar ? l.bar.stiffness : 0.0);
  };
  return key(*this) == key(o);
}

std::span<const ExchangeLayout> exchange_layouts() {
  static const std::vector<ExchangeLayout> layouts = all_layouts();
  return layouts;
}

std::optional<ExchangeLayout> layout_of(const std::vector<std::string>& names) {
  std::vector<std::string> sorted = names;
  std::ranges::sort(sorted);
  if (std::ranges::find(sorted, kWheelCentre) == sorted.end()) {
    sorted.emplace_back(kWheelCentre);
    std::ranges::sort(sorted);
  }
  for (const ExchangeLayout& l : exchange_layouts())
    if (names_of(l) == sorted) return l;
  return std::nullopt;
}

std::vector<std::string> exchange_point_names() {
  std::vector<TypePoint> points;
  for (const ExchangeLayout& l : exchange_layouts())
    for (const TypePoint& t : layout(l).points)
      if (std::ranges::find(points, t.name, &TypePoint::name) == points.end()) points.push_back(t);
  std::ranges::sort(points, {}, &TypePoint::point);
  std::vector<std::string> names;
  for (const TypePoint& p : points) names.emplace_back(p.name);
  names.emplace_back(kWheelCentre);
  return names;
}

std::vector<std::string> not_exchanged(const ModelSpec& spec) {
  const VehicleSpec& v = spec.vehicle;
  std::vector<std::string> out{fmt::format(
      "the vehicle data (mass {} kg, front_mass_fraction {}, cg_height {} mm, brake_front_fraction {}, "
      "drive_front_fraction {})",
      v.mass, v.front_mass_fraction, v.cg_height, v.brake_front_fraction, v.drive_front_fraction)};
  for (Axle a : kAxles) {
    if (!spec.has(a)) continue;
    const AxleSpec& ax = spec.axle(a);
    std::vector<std::string> what;
    if (ax.spring_rate) what.push_back(fmt::format("spring_rate {} N/mm", *ax.spring_rate));
    if (ax.torsion_bar_rate) what.push_back(fmt::format("torsion_bar_rate {} N m/deg", *ax.torsion_bar_rate));
    if (!ax.bushings.empty()) what.push_back(fmt::format("{} bushings", ax.bushings.size()));
    if (std::isfinite(ax.tire.vertical) || std::isfinite(ax.tire.lateral)) what.push_back("the tyre's stiffness");
    if (!what.empty()) out.push_back(fmt::format("{} axle: {}", axle_name(a), fmt::join(what, ", ")));
  }
  if (spec.packaging.present) out.push_back("the packaging solids");
  return out;
}

std::vector<std::string> not_carried_by_points(const Exchange& ex) {
  std::vector<std::string> out;
  for (Axle a : kAxles) {
    const ExchangeAxle& x = ex.axle(a);
    if (!x.layout) continue;
    const std::optional<ExchangeLayout> read_back = layout_of(names_of(x.left));
    ExchangeLayout labels = *x.layout;
    labels.bar.stiffness = 0;
    if (!read_back || !(*read_back == labels))
      out.push_back(fmt::format("{} axle: that it is a {} (read back without --template as {})", axle_name(a),
                                layout(*x.layout).what(), read_back ? layout(*read_back).what() : "nothing"));
    if (x.layout->bar.type != BarSpec::Type::None && x.layout->bar.stiffness != 0)
      out.push_back(fmt::format("{} axle: the anti-roll bar's stiffness, {} N m/deg", axle_name(a), x.layout->bar.stiffness));
    if (x.box_ratio)
      out.push_back(fmt::format("{} axle: the Pitman arm's box_ratio, {} (steering-wheel deg per arm deg)", axle_name(a),
                                *x.box_ratio));
  }
  return out;
}

void ImportOptions::validate() const {
  for (Axle a : kAxles) {
    const ExchangeAxle& o = overrides[int(a)];
    for (auto [v, name] : {std::pair{o.tire_diameter, "tire_diameter"}, {o.rim_diameter, "rim_diameter"},
                           {o.tire_width, "tire_width"}, {o.c_factor, "c_factor"}})
      if (v && !(*v > 0))
        throw std::invalid_argument(fmt::format("{} axle: {} must be positive, got {}", axle_name(a), name, *v));
  }
}

void check_plausible(const ModelSpec& spec, const std::string& source) {
  for (Axle a : kAxles) {
    const AxleSpec& ax = spec.axle(a);
    const std::string name(axle_name(a));
    double track = 0;
    for (Side s : {Side::Left, Side::Right}) track += ax.wheel(s).half_track + ax.wheel(s).lateral_offset;
    plausible(track, 500, 3500, source, name + " track");
    plausible(ax.wheel_left.tire_diameter, 200, 2500, source, name + " tyre diameter");
  }
  auto x = [&](Axle a) {
    return 0.5 * (spec.axle(a).wheel(Side::Left).longitudinal_offset + spec.axle(a).wheel(Side::Right).longitudinal_offset);
  };
  const double wheelbase = x(Axle::Front) - x(Axle::Rear);
  if (wheelbase <= 0)
    throw InputError(fmt::format(
        "{}: implausible car: the front wheels (x = {:.6g} mm) are not ahead of the rear ones (x = {:.6g} mm): does "
        "the file's X axis point rearward? (ISO 8855: X forward)",
        source, x(Axle::Front), x(Axle::Rear)));
  plausible(wheelbase, 500, 8000, source, "the wheelbase");
}

ModelSpec to_model_spec(const Exchange& ex, const ImportOptions& opt, const std::string& source,
                        std::vector<std::string>& notes) {
  ModelSpec spec;
  spec.name = ex.name;
  spec.vehicle = opt.base ? opt.base->vehicle : kDefaultVehicle;
  if (!opt.base)
    notes.push_back(fmt::format("vehicle data are not in the file: mass {} kg, front_mass_fraction {}, cg_height {} mm, "
                                "brake_front_fraction {}, drive_front_fraction {} assumed (--template takes them from a model)",
                                kDefaultVehicle.mass, kDefaultVehicle.front_mass_fraction, kDefaultVehicle.cg_height,
                                kDefaultVehicle.brake_front_fraction, kDefaultVehicle.drive_front_fraction));
  std::array<std::array<Vec3, 2>, 2> centre;  // [axle][side], file coordinates
  for (Axle a : kAxles) {
    const ExchangeAxle& x = ex.axle(a);
    const ExchangeAxle& o = opt.overrides[int(a)];
    const AxleSpec* b = opt.base ? &opt.base->axle(a) : nullptr;
    const std::string name(axle_name(a));
    AxleSpec& ax = spec.axle(a);
    const ExchangeLayout l = layout_for(x, b, a, notes);
    ax.type = l.type;
    ax.actuation = l.actuation;
    ax.bar = l.bar;
    ax.left = points_of(x.left, l, source, a, Side::Left);
    centre[int(a)][0] = x.left.at(std::string(kWheelCentre));
    const bool asymmetric = !x.right.empty() && !mirrors(x.left, x.right);
    if (asymmetric) ax.right = points_of(x.right, l, source, a, Side::Right);
    centre[int(a)][1] = asymmetric ? x.right.at(std::string(kWheelCentre)) : mirror(centre[int(a)][0]);
    if (centre[int(a)][0].y() <= 0)
      throw InputError(fmt::format("{}: {} axle: the left wheel centre is at y = {:.6g} mm: does the file's Y axis point "
                                   "right? (ISO 8855: Y left)",
                                   source, name, centre[int(a)][0].y()));

    // Options, then the file, then the base model, then a default (reported) or an error.
    auto value = [&](std::optional<double> ExchangeAxle::*field, double WheelSpec::*base_field, const char* key,
                     std::optional<double> fallback, const char* how) {
      if (o.*field) return *(o.*field);
      if (x.*field) return *(x.*field);
      if (b) return b->wheel_left.*base_field;
      if (!fallback)
        throw InputError(fmt::format("{}: {} axle: the file gives no {}: {}", source, name, key, how));
      notes.push_back(fmt::format("{} axle: {} not in the file, {:g} assumed", name, key, *fallback));
      return *fallback;
    };
    WheelSpec& w = ax.wheel_left;
    w.tire_diameter = value(&ExchangeAxle::tire_diameter, &WheelSpec::tire_diameter, "tyre diameter", std::nullopt,
                            "give --tire-diameter, --tire or --template");
    w.rim_diameter = value(&ExchangeAxle::rim_diameter, &WheelSpec::rim_diameter, "rim_diameter (drawings only)",
                           kRimFraction * w.tire_diameter, "");
    w.tire_width = value(&ExchangeAxle::tire_width, &WheelSpec::tire_width, "tire_width (drawings only)",
                         kWidthFraction * w.tire_diameter, "");
    w.static_camber = value(&ExchangeAxle::static_camber, &WheelSpec::static_camber, "static_camber", 0.0, "");
    w.static_toe = value(&ExchangeAxle::static_toe, &WheelSpec::static_toe, "static_toe", 0.0, "");
    if (asymmetric) ax.wheel_right = w;

    if (!x.single.empty()) {
      // A Pitman arm: its linkage from the file, its box ratio from the file or the base.
      ax.steering.type = SteeringSpec::Type::PitmanArm;
      ax.steering.points = pitman_points_of(x.single, source, a);
      if (x.box_ratio) ax.steering.box_ratio = *x.box_ratio;
      else if (b && b->steering.type == SteeringSpec::Type::PitmanArm) ax.steering.box_ratio = b->steering.box_ratio;
      else
        notes.push_back(fmt::format("{} axle: the Pitman arm's box_ratio is not in the file: 1 assumed (the steering "
                                    "input is the arm's angle; give it in the model file or with --template)", name));
      continue;
    }
    const bool rack = o.rack   ? *o.rack
                      : x.rack ? *x.rack
                      : b      ? b->steering.type == SteeringSpec::Type::Rack
                               : a == Axle::Front;
    if (!o.rack && !x.rack && !b)
      notes.push_back(fmt::format("{} axle: the file does not say whether it steers: {} assumed", name,
                                  rack ? "a rack" : "a fixed toe link"));
    ax.steering.type = rack ? SteeringSpec::Type::Rack : SteeringSpec::Type::Fixed;
    if (rack) {
      if (o.c_factor) ax.steering.c_factor = *o.c_factor;
      else if (x.c_factor) ax.steering.c_factor = *x.c_factor;
      else if (b && b->steering.type == SteeringSpec::Type::Rack) ax.steering.c_factor = b->steering.c_factor;
      else throw InputError(fmt::format("{}: {} axle steers with a rack but the file gives no c-factor: give --c-factor "
                                        "(mm of rack travel per steering-wheel revolution) or --template", source, name));
    }
  }

  // The contact patch is one tyre radius below the centre inside the wheel plane; that offset
  // is build_model's, measured on a model whose contact patches sit under the centres.
  for (Corner c : kCorners) {
    WheelSpec& w = spec.axle(axle_of(c)).wheel_right && side_of(c) == Side::Right ? *spec.axle(axle_of(c)).wheel_right
                                                                                   : spec.axle(axle_of(c)).wheel_left;
    const Vec3& p = centre[int(axle_of(c))][int(side_of(c))];
    if (side_of(c) == Side::Left || spec.axle(axle_of(c)).wheel_right) w.half_track = std::abs(p.y()), w.longitudinal_offset = p.x();
  }
  // A file in other units than it says: said as such before build_model refuses its far points.
  check_plausible(spec, source);
  Model provisional;
  try {
    provisional = build_model(spec);
  } catch (const ModelError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  std::array<Vec3, 4> contact;
  for (Corner c : kCorners) {
    const CornerModel& m = provisional.corner(c);
    const WheelSpec& w = spec.axle(axle_of(c)).wheel(side_of(c));
    const Vec3 below_centre(w.longitudinal_offset, m.side * w.half_track, 0);
    contact[int(c)] = centre[int(axle_of(c))][int(side_of(c))] - (m.wheel_centre - below_centre);
  }
  const double ground = contact[int(Corner::FL)].z();
  const double x0 = 0.5 * (contact[int(Corner::FL)].x() + contact[int(Corner::FR)].x());
  // A file in other units than it says puts the wheel centres far off the tyres' radius.
  const double track = 2 * std::abs(centre[int(Axle::Front)][0].y());
  for (Corner c : kCorners)
    if (std::abs(contact[int(c)].z() - ground) > kGroundTolerance)
      throw InputError(fmt::format("{}: the static contact patches are not on one ground plane: {} at z = {:.6g} mm, "
                                   "{} at z = {:.6g} mm (wheel centre height minus tyre radius, with camber); check the "
                                   "tyre diameters and the wheel centres{}",
                                   source, corner_name(Corner::FL), ground, corner_name(c), contact[int(c)].z(),
                                   unit_hint(track, 500, 3500)));
  const Vec3 shift(x0, 0, ground);
  for (Axle a : kAxles) {
    AxleSpec& ax = spec.axle(a);
    for (const TypePoint& t : ax.layout().points) {
      at(ax.left, t.name) -= shift;
      if (ax.right) at(*ax.right, t.name) -= shift;
    }
    if (ax.steering.type == SteeringSpec::Type::PitmanArm)
      for (Vec3& q : ax.steering.points) q -= shift;
    for (Side s : {Side::Left, Side::Right}) {
      if (s == Side::Right && !ax.wheel_right) continue;
      WheelSpec& w = s == Side::Left ? ax.wheel_left : *ax.wheel_right;
      const Vec3& cp = contact[int(corner_of(a, s))];
      w.half_track = side_sign(s) * cp.y();
      w.longitudinal_offset = cp.x() - x0;
      w.vertical_offset = 0;
      w.lateral_offset = 0;
    }
  }
  check_plausible(spec, source);
  return spec;
}

Exchange from_model_spec(const ModelSpec& spec) {
  const Model model = build_model(spec);
  const double ground = spec.axle(Axle::Front).wheel(Side::Left).vertical_offset;
  Exchange ex;
  ex.name = spec.name;
  for (Axle a : kAxles) {
    if (!spec.has(a))
      throw ModelError(fmt::format("no {} axle: exchange files carry both axles", axle_name(a)));
    const AxleSpec& ax = spec.axle(a);
    if (ax.third_spring.present || ax.actuation.spring_on)
      throw ModelError(fmt::format("{} axle: a {}; exchange files do not carry a third spring or a direct spring "
                                   "apart from its damper yet",
                                   axle_name(a), ax.layout().what()));
    ExchangeAxle& x = ex.axle(a);
    x.layout = ExchangeLayout{ax.type, ax.actuation, ax.bar};
    const bool asymmetric = ax.right || ax.wheel_right;
    for (Side s : {Side::Left, Side::Right}) {
      if (s == Side::Right && !asymmetric) continue;
      auto& points = s == Side::Left ? x.left : x.right;
      const Hardpoints h = ax.hardpoints(s);
      for (const TypePoint& t : ax.layout().points) points[std::string(t.name)] = at(h, t.name);
      points[std::string(kWheelCentre)] = model.corner(corner_of(a, s)).wheel_centre + Vec3(0, 0, ground);
    }
    const WheelSpec& w = ax.wheel_left;
    if (ax.wheel_right && (ax.wheel_right->tire_diameter != w.tire_diameter || ax.wheel_right->rim_diameter != w.rim_diameter ||
                           ax.wheel_right->tire_width != w.tire_width || ax.wheel_right->static_camber != w.static_camber ||
                           ax.wheel_right->static_toe != w.static_toe))
      throw ModelError(fmt::format("{} axle: the right wheel's size, camber or toe differ from the left's: exchange "
                                   "files carry one set per axle", axle_name(a)));
    x.tire_diameter = w.tire_diameter;
    x.rim_diameter = w.rim_diameter;
    x.tire_width = w.tire_width;
    x.static_camber = w.static_camber;
    x.static_toe = w.static_toe;
    x.rack = ax.steering.type == SteeringSpec::Type::Rack;
    if (*x.rack) x.c_factor = ax.steering.c_factor;
    if (ax.steering.type == SteeringSpec::Type::PitmanArm) {
      for (std::size_t i = 0; i < kPitmanPointCount; ++i) x.single[std::string(kPitmanPointNames[i])] = ax.steering.points[i];
      x.box_ratio = ax.steering.box_ratio;
    }
  }
  return ex;
}

}  // namespace hardpoint::io
