#include "io/model_file.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <set>

#include "io/atomic_file.hpp"
#include "base/input_text.hpp"
#include "base/numbers.hpp"
#include "kinematics/compliance.hpp"
#include "kinematics/solid_axle.hpp"

namespace hardpoint::io {

std::string YamlContext::where(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? fmt::format("{}:{}", file, mark.line + 1) : file;
}

void YamlContext::fail(const YAML::Node& node, const std::string& what) const {
  throw InputError(fmt::format("{}: {}", where(node), what));
}

YAML::Node YamlContext::load() const {
  // yaml-cpp holds every node in memory (~200 bytes each), so a file far larger than any model
  // or study is refused before it is parsed, not after it has taken gigabytes.
  return parse(read_input(file, kMaxYamlBytes, kind));
}

YAML::Node YamlContext::parse(const std::string& text) const {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(fmt::format("{}: expected a YAML mapping at the top level", file));
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: invalid YAML: {}", file, e.mark.line + 1, e.msg));
  }
}

std::string YamlContext::found(const YAML::Node& n) {
  if (!n || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "'" + n.Scalar() + "'";
}

std::string YamlContext::key(const YAML::Node& key, std::string_view path) const {
  if (!key.IsScalar() || key.IsNull()) fail(key, fmt::format("{}: expected a name as the key, got {}", path, found(key)));
  return key.Scalar();
}

void YamlContext::check_keys(const YAML::Node& map, std::string_view name,
                             std::initializer_list<std::string_view> allowed) const {
  if (!map.IsMap()) fail(map, fmt::format("{} must be a mapping", name));
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string key = this->key(kv.first, name);
    if (!seen.insert(key).second) fail(kv.first, fmt::format("{}.{} is given twice", name, key));
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail(kv.first, fmt::format("unknown key {}.{} (expected one of: {})", name, key,
                                 fmt::join(allowed, ", ")));
  }
}

YAML::Node YamlContext::child(const YAML::Node& map, std::string_view key,
                              std::string_view path) const {
  const YAML::Node n = map[std::string(key)];
  if (!n) fail(map, fmt::format("missing key {}.{}", path, key));
  return n;
}

double YamlContext::value(const YAML::Node& n, std::string_view what) const {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
    fail(n, fmt::format("{}: expected a number, got {}", what, found(n)));
  if (const std::string problem = number_problem(v); !problem.empty())
    fail(n, fmt::format("{}: {}", what, number_error(n.Scalar(), problem)));
  return v;
}

double YamlContext::number(const YAML::Node& map, std::string_view key,
                           std::string_view path) const {
  return value(child(map, key, path), fmt::format("{}.{}", path, key));
}

double YamlContext::number_or(const YAML::Node& map, std::string_view key, std::string_view path,
                              double fallback) const {
  return map[std::string(key)] ? number(map, key, path) : fallback;
}

namespace {
// Well-formed UTF-8 (RFC 3629): no stray continuation bytes, overlong forms or surrogates.
bool valid_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    char32_t cp = n == 1 ? c : c & (0x7F >> n);
    for (std::size_t k = 1; k < n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    const char32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n;
  }
  return true;
}
}  // namespace

std::string YamlContext::text(const YAML::Node& map, std::string_view key, std::string_view path) const {
  const YAML::Node n = child(map, key, path);
  if (!n.IsScalar()) fail(n, fmt::format("{}.{}: expected a name", path, key));
  // Names end up in JSON and HTML, which take UTF-8 only.
  if (!valid_utf8(n.Scalar())) fail(n, fmt::format("{}.{}: not valid UTF-8", path, key));
  return n.Scalar();
}

Vec3 YamlContext::vec3(const YAML::Node& n, std::string_view path) const {
  if (!n.IsSequence() || n.size() != 3) fail(n, fmt::format("{}: expected [x, y, z] in mm", path));
  return {value(n[0], path), value(n[1], path), value(n[2], path)};
}

namespace {

// The axle's points (its type's, actuation's and bar's), each exactly once; a point of
// another type or actuation is unknown here.
Hardpoints read_hardpoints(const YamlContext& ctx, const YAML::Node& node, const std::string& path,
                           const AxleLayout& layout) {
  if (!node.IsMap()) ctx.fail(node, fmt::format("{} must map point names to [x, y, z]", path));
  Hardpoints h;
  for (const auto& kv : node) {
    const std::string name = ctx.key(kv.first, path);
    if (!layout.find(name))
      ctx.fail(kv.first, fmt::format("{}: unknown point {} for a {} (expected one of: {})", path, name,
                                     layout.what(), layout.point_names()));
    if (h.contains(name)) ctx.fail(kv.first, fmt::format("{}.{} is given twice", path, name));
    h[name] = ctx.vec3(kv.second, path + "." + name);
  }
  for (const TypePoint& t : layout.points)
    if (!h.contains(t.name))
      ctx.fail(node, fmt::format("{}: missing point {} (a {} has {})", path, t.name,
                                 layout.what(), layout.point_names()));
  return h;
}

Mount read_mount(const YamlContext& ctx, const YAML::Node& n, std::string_view key, const std::string& path) {
  const std::string name = ctx.text(n, key, path);
  const std::optional<Mount> m = find_mount(name);
  if (!m)
    ctx.fail(n[std::string(key)], fmt::format("{}.{}: unknown body '{}' (expected rocker, lower_arm, upper_arm or upright)",
                                              path, key, name));
  return *m;
}

// `actuation: {type: push_rod | pull_rod, rod_on: ...}`; a separate damper is there when the
// hardpoints give ROCK_DmpPnt or CHAS_DmpPnt.
ActuationSpec read_actuation(const YamlContext& ctx, const YAML::Node& n, const std::string& path,
                             const YAML::Node& hardpoints) {
  ctx.check_keys(n, path, {"type", "rod_on", "spring", "spring_on"});
  ActuationSpec a;
  const std::string type = ctx.text(n, "type", path);
  if (type == "push_rod") {
    a.type = Actuation::PushRod;
    a.rod_on = Mount::LowerArm;
  } else if (type == "pull_rod") {
    a.type = Actuation::PullRod;
    a.rod_on = Mount::UpperArm;
  } else if (type != "direct") {
    ctx.fail(n["type"], fmt::format("{}.type: unknown actuation '{}' (expected one of: direct, push_rod, pull_rod)",
                                    path, type));
  }
  if (n["rod_on"]) {
    if (!a.rocker()) ctx.fail(n["rod_on"], fmt::format("{}.rod_on: a direct actuation has no rod", path));
    a.rod_on = read_mount(ctx, n, "rod_on", path);
  }
  if (n["spring_on"]) a.spring_on = read_mount(ctx, n, "spring_on", path);
  a.damper = a.rocker() && hardpoints.IsMap() && (hardpoints["ROCK_DmpPnt"] || hardpoints["CHAS_DmpPnt"]);
  if (n["spring"]) {
    const std::string spring = ctx.text(n, "spring", path);
    if (spring != "coil" && spring != "torsion_bar")
      ctx.fail(n["spring"], fmt::format("{}.spring: unknown spring '{}' (expected coil or torsion_bar)", path, spring));
    a.torsion_bar = spring == "torsion_bar";
  }
  return a;
}

BarSpec read_bar(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  ctx.check_keys(n, path, {"type", "on", "stiffness"});
  BarSpec b;
  const std::string type = ctx.text(n, "type", path);
  const std::optional<BarSpec::Type> t = find_bar(type);
  if (!t) ctx.fail(n["type"], fmt::format("{}.type: unknown anti-roll bar '{}' (expected u_bar or t_bar)", path, type));
  b.type = *t;
  b.on = read_mount(ctx, n, "on", path);
  b.stiffness = ctx.number_or(n, "stiffness", path, 0);
  if (b.stiffness < 0) ctx.fail(n["stiffness"], fmt::format("{}.stiffness: must not be negative (N m/deg)", path));
  return b;
}

// `hardpoints:` of an axle's own element (a Pitman arm, a third spring on a T-bar): its points
// `names`, each exactly once, in hardpoint coordinates; `what` names the element in messages.
template <std::size_t N>
std::array<Vec3, N> read_element_points(const YamlContext& ctx, const YAML::Node& n, const std::string& path,
                                        const std::array<std::string_view, N>& names, std::string_view what) {
  const std::string where = path + ".hardpoints";
  const YAML::Node points = ctx.child(n, "hardpoints", path);
  if (!points.IsMap()) ctx.fail(points, fmt::format("{} must map point names to [x, y, z]", where));
  const std::string list = fmt::format("{}", fmt::join(names, ", "));
  std::array<bool, N> given{};
  std::array<Vec3, N> out{};
  for (const auto& kv : points) {
    const std::string name = ctx.key(kv.first, where);
    const auto* p = std::find(names.begin(), names.end(), name);
    if (p == names.end()) ctx.fail(kv.first, fmt::format("{}: unknown point {} for {} (expected one of: {})", where, name, what, list));
    const std::size_t i = std::size_t(p - names.begin());
    if (given[i]) ctx.fail(kv.first, fmt::format("{}.{} is given twice", where, name));
    given[i] = true;
    out[i] = ctx.vec3(kv.second, where + "." + name);
  }
  for (std::size_t i = 0; i < N; ++i)
    if (!given[i]) ctx.fail(points, fmt::format("{}: missing point {} ({} has {})", where, names[i], what, list));
  return out;
}

// `third_spring: {on: rockers | t_bar, rate: N/mm, hardpoints}` (docs/model.md).
ThirdSpringSpec read_third_spring(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  ThirdSpringSpec t;
  t.present = true;
  const std::string on = n["on"] ? ctx.text(n, "on", path) : "rockers";
  if (on != "rockers" && on != "t_bar")
    ctx.fail(n["on"], fmt::format("{}.on: unknown '{}' (expected rockers or t_bar)", path, on));
  if (on == "t_bar") {
    ctx.check_keys(n, path, {"on", "rate", "hardpoints"});
    t.on = ThirdSpring::TBar;
    t.tbar_points = read_element_points(ctx, n, path, kTBarThirdSpringPointNames, "a third spring on a T-bar");
  } else {
    ctx.check_keys(n, path, {"on", "rate"});
  }
  if (n["rate"]) {
    t.rate = ctx.number(n, "rate", path);
    if (!(*t.rate > 0)) ctx.fail(n["rate"], fmt::format("{}.rate: expected a positive rate (N/mm), got {}", path, *t.rate));
  }
  return t;
}

WheelSpec read_wheel(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  ctx.check_keys(n, path,
                 {"half_track", "longitudinal_offset", "lateral_offset", "vertical_offset",
                  "static_camber", "static_toe", "rim_diameter", "tire_diameter", "tire_width", "rim_width",
                  "rim_offset"});
  WheelSpec w;
  w.half_track = ctx.number(n, "half_track", path);
  w.longitudinal_offset = ctx.number_or(n, "longitudinal_offset", path, 0);
  w.lateral_offset = ctx.number_or(n, "lateral_offset", path, 0);
  w.vertical_offset = ctx.number_or(n, "vertical_offset", path, 0);
  w.static_camber = ctx.number_or(n, "static_camber", path, 0);
  w.static_toe = ctx.number_or(n, "static_toe", path, 0);
  w.rim_diameter = ctx.number(n, "rim_diameter", path);
  w.tire_diameter = ctx.number(n, "tire_diameter", path);
  w.tire_width = ctx.number(n, "tire_width", path);
  w.rim_width = ctx.number_or(n, "rim_width", path, 0);
  if (n["rim_width"] && !(w.rim_width > 0))
    ctx.fail(n["rim_width"], fmt::format("{}.rim_width: expected a positive width (mm), got {}", path, w.rim_width));
  w.rim_offset = ctx.number_or(n, "rim_offset", path, 0);
  return w;
}

// packaging: {rim_clearance: mm, link_distance: mm} (kinematics/packaging.hpp); the rim's
// width (and offset) must then be given for every wheel.
PackagingSpec read_packaging(const YamlContext& ctx, const YAML::Node& n, const YAML::Node& root, const ModelSpec& spec) {
  ctx.check_keys(n, "packaging", {"rim_clearance", "link_distance"});
  PackagingSpec p;
  p.present = true;
  p.rim_clearance = ctx.number_or(n, "rim_clearance", "packaging", p.rim_clearance);
  p.link_distance = ctx.number_or(n, "link_distance", "packaging", p.link_distance);
  for (const char* key : {"rim_clearance", "link_distance"})
    if (n[key] && !(ctx.number(n, key, "packaging") >= 0))
      ctx.fail(n[key], fmt::format("packaging.{}: expected a distance >= 0 (mm), got {}", key, ctx.number(n, key, "packaging")));
  for (Axle a : kAxles)
    if (const SolidAxleSpec* s = spec.axle(a).solid_axle.get())
      ctx.fail(n, fmt::format("packaging: the {} axle is a {}, whose wheels and links packaging does not check yet: "
                              "remove packaging, or check the corner axles in a model without it",
                              axle_name(a), axle_layout_name(s->links, s->lateral)));
  for (Axle a : kAxles) {
    if (!spec.has(a)) continue;
    for (Side s : {Side::Left, Side::Right}) {
      const char* key = s == Side::Right && spec.axle(a).wheel_right ? "wheel_right" : "wheel";
      if (!(spec.axle(a).wheel(s).rim_width > 0))
        ctx.fail(root[std::string(axle_name(a))][key],
                 fmt::format("missing key {}.{}.rim_width (mm): packaging checks the rim, which needs its width "
                             "(and rim_offset, the mounting face outboard of the rim's centre plane, default 0)",
                             axle_name(a), key));
    }
  }
  return p;
}

// `steering: {type: rack, c_factor}`, `{type: fixed}` or `{type: pitman_arm, box_ratio, hardpoints}`
// (docs/model.md, "Pitman-arm steering": the linkage's points, each exactly once).
SteeringSpec read_steering(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  SteeringSpec s;
  const YAML::Node type = ctx.child(n, "type", path);
  const std::string t = ctx.text(n, "type", path);
  if (t == "rack") {
    ctx.check_keys(n, path, {"type", "c_factor"});
    s.type = SteeringSpec::Type::Rack;
    s.c_factor = ctx.number(n, "c_factor", path);
  } else if (t == "fixed") {
    ctx.check_keys(n, path, {"type"});
    s.type = SteeringSpec::Type::Fixed;
  } else if (t == "pitman_arm") {
    ctx.check_keys(n, path, {"type", "box_ratio", "hardpoints"});
    s.type = SteeringSpec::Type::PitmanArm;
    s.box_ratio = ctx.number_or(n, "box_ratio", path, 1);
    s.points = read_element_points(ctx, n, path, kPitmanPointNames, "a pitman_arm steering");
  } else {
    ctx.fail(type, fmt::format("{}.type: expected 'rack', 'pitman_arm' or 'fixed', got '{}'", path, t));
  }
  return s;
}

// The axle's rates (docs/model.md, "Rates"): spring_rate, N/mm, or with a torsion bar
// torsion_bar_rate, N m/deg.
void read_rates(const YamlContext& ctx, const YAML::Node& n, const std::string& path, AxleSpec& a) {
  const bool torsion = a.actuation.torsion_bar;
  const char* key = torsion ? "torsion_bar_rate" : "spring_rate";
  const char* other = torsion ? "spring_rate" : "torsion_bar_rate";
  if (n[other])
    ctx.fail(n[other], torsion ? fmt::format("{}.spring_rate: this axle's spring is a torsion bar: give "
                                             "torsion_bar_rate (N m/deg) instead", path)
                               : fmt::format("{}.torsion_bar_rate: this axle has no torsion bar "
                                             "(actuation.spring: torsion_bar); its spring's rate is spring_rate (N/mm)", path));
  if (!n[key]) return;
  const double rate = ctx.number(n, key, path);
  if (!(rate > 0))
    ctx.fail(n[key], fmt::format("{}.{}: expected a positive rate ({}), got {}", path, key, torsion ? "N m/deg" : "N/mm", rate));
  (torsion ? a.torsion_bar_rate : a.spring_rate) = rate;
}

// A stiffness in N/mm: positive, or `rigid`.
double read_stiffness(const YamlContext& ctx, const YAML::Node& n, const std::string& what) {
  if (n.IsScalar() && n.Scalar() == "rigid") return std::numeric_limits<double>::infinity();
  const double k = ctx.value(n, what);
  if (!(k > 0)) ctx.fail(n, fmt::format("{}: expected a positive stiffness (N/mm) or rigid, got {}", what, n.Scalar()));
  return k;
}

// `tire: {vertical_stiffness, lateral_stiffness}` and `bushings: {POINT: {stiffness: [kx, ky,
// kz], x_axis, z_axis}}` (docs/model.md, "Compliance").
void read_compliance(const YamlContext& ctx, const YAML::Node& n, const std::string& path, AxleSpec& a) {
  if (const YAML::Node t = n["tire"]) {
    ctx.check_keys(t, path + ".tire", {"vertical_stiffness", "lateral_stiffness"});
    if (t["vertical_stiffness"]) a.tire.vertical = read_stiffness(ctx, t["vertical_stiffness"], path + ".tire.vertical_stiffness");
    if (t["lateral_stiffness"]) a.tire.lateral = read_stiffness(ctx, t["lateral_stiffness"], path + ".tire.lateral_stiffness");
  }
  const YAML::Node b = n["bushings"];
  if (!b) return;
  if (!b.IsMap()) ctx.fail(b, fmt::format("{}.bushings must map point names to {{stiffness: [kx, ky, kz]}}", path));
  const std::vector<Point> allowed = bushing_points(a.layout());
  std::vector<std::string_view> names;
  const AxleLayout layout = a.layout();
  for (Point p : allowed) names.push_back(layout.name(p));
  std::set<std::string> seen;
  for (const auto& kv : b) {
    const std::string name = ctx.key(kv.first, path + ".bushings"), where = path + ".bushings." + name;
    const auto p = layout.find(name);
    if (!p || std::find(allowed.begin(), allowed.end(), *p) == allowed.end())
      ctx.fail(kv.first, fmt::format("{}: a bushing must sit at an end of a link holding the upright of this {} (one of: {})",
                                     where, a.layout().what(), fmt::join(names, ", ")));
    if (!seen.insert(name).second) ctx.fail(kv.first, fmt::format("{} is given twice", where));
    ctx.check_keys(kv.second, where, {"stiffness", "rotational", "x_axis", "z_axis"});
    BushingSpec s;
    s.point = name;
    const YAML::Node k = ctx.child(kv.second, "stiffness", where);
    if (!k.IsSequence() || k.size() != 3) ctx.fail(k, fmt::format("{}.stiffness: expected [kx, ky, kz] in N/mm (or rigid)", where));
    for (int i = 0; i < 3; ++i) s.stiffness[i] = read_stiffness(ctx, k[i], where + ".stiffness");
    if (const YAML::Node r = kv.second["rotational"]) {
      if (!arm_pivot(layout, *p)) {
        std::vector<std::string_view> pivots;
        for (Point q : allowed)
          if (arm_pivot(layout, q)) pivots.push_back(layout.name(q));
        ctx.fail(r, fmt::format("{}.rotational: only an arm's pivot turns in its bushing (here: {}); a link's end "
                                "carries no moment",
                                where, pivots.empty() ? "none" : fmt::format("{}", fmt::join(pivots, ", "))));
      }
      if (!r.IsSequence() || r.size() != 3) ctx.fail(r, fmt::format("{}.rotational: expected [krx, kry, krz] in N m/deg", where));
      for (int i = 0; i < 3; ++i) {
        s.rotational[i] = ctx.value(r[i], where + ".rotational");
        if (!(s.rotational[i] >= 0))
          ctx.fail(r[i], fmt::format("{}.rotational: expected a stiffness of zero or more (N m/deg), got {}", where, r[i].Scalar()));
      }
    }
    const Vec3 x = kv.second["x_axis"] ? ctx.vec3(kv.second["x_axis"], where + ".x_axis") : Vec3::UnitX();
    const Vec3 z = kv.second["z_axis"] ? ctx.vec3(kv.second["z_axis"], where + ".z_axis") : Vec3::UnitZ();
    if (!(x.norm() > 0) || !(z.norm() > 0) || std::abs(x.normalized().dot(z.normalized())) > 1e-6)
      ctx.fail(kv.second, fmt::format("{}: x_axis and z_axis must be non-zero and perpendicular", where));
    s.axes.col(0) = x.normalized();
    s.axes.col(2) = z.normalized();
    s.axes.col(1) = s.axes.col(2).cross(s.axes.col(0));
    a.bushings.push_back(s);
  }
}

// `type: solid_axle` (docs/model.md, "solid_axle"): its links, lateral locator, points and wheel.
AxleSpec read_solid_axle(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  ctx.check_keys(n, path, {"type", "links", "lateral", "hardpoints", "wheel", "spring_rate"});
  SolidAxleSpec s;
  const std::string links = ctx.text(n, "links", path), lateral = ctx.text(n, "lateral", path);
  const auto l = find_axle_links(links);
  if (!l) ctx.fail(n["links"], fmt::format("{}.links: unknown locating linkage '{}' (expected four_link or three_link)", path, links));
  const auto lat = find_lateral_locator(lateral);
  if (!lat) ctx.fail(n["lateral"], fmt::format("{}.lateral: unknown lateral locator '{}' (expected none, panhard or watt)", path, lateral));
  s.links = *l;
  s.lateral = *lat;
  const auto points = axle_points(s.links, s.lateral);
  std::vector<std::string_view> names;
  for (AxlePoint p : points) names.push_back(axle_point_name(p));
  const std::string what = axle_layout_name(s.links, s.lateral), at = path + ".hardpoints";
  const YAML::Node h = ctx.child(n, "hardpoints", path);
  if (!h.IsMap()) ctx.fail(h, fmt::format("{} must map point names to [x, y, z]", at));
  for (const auto& kv : h) {
    const std::string name = ctx.key(kv.first, at);
    const auto p = find_axle_point(name);
    if (!p && std::ranges::any_of(template_points(), [&](const TypePoint& t) { return t.name == name; }))
      ctx.fail(kv.first, fmt::format("{}: {} is a corner's point; a solid axle is one body with both wheels and its own "
                                     "points (a {} has: {})", at, name, what, fmt::join(names, ", ")));
    if (!p || std::find(points.begin(), points.end(), *p) == points.end())
      ctx.fail(kv.first, fmt::format("{}: unknown point {} for a {} (expected one of: {})", at, name, what, fmt::join(names, ", ")));
    if (s.point[std::size_t(*p)]) ctx.fail(kv.first, fmt::format("{}.{} is given twice", at, name));
    s.set(*p, ctx.vec3(kv.second, at + "." + name));
  }
  for (AxlePoint p : points)
    if (!s.point[std::size_t(p)])
      ctx.fail(h, fmt::format("{}: missing point {} (a {} has {})", at, axle_point_name(p), what, fmt::join(names, ", ")));
  s.wheel = read_wheel(ctx, ctx.child(n, "wheel", path), path + ".wheel");
  if (n["spring_rate"]) {
    const double rate = ctx.number(n, "spring_rate", path);
    if (!(rate > 0)) ctx.fail(n["spring_rate"], fmt::format("{}.spring_rate: expected a positive rate (N/mm), got {}", path, rate));
    s.spring_rate = rate;
  }
  AxleSpec a;
  a.solid_axle = std::make_shared<const SolidAxleSpec>(std::move(s));
  return a;
}

AxleSpec read_axle(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  if (n.IsMap() && n["type"] && n["type"].IsScalar() && n["type"].Scalar() == "solid_axle") return read_solid_axle(ctx, n, path);
  ctx.check_keys(n, path, {"type", "actuation", "anti_roll_bar", "hardpoints", "hardpoints_right", "wheel",
                           "wheel_right", "steering", "spring_rate", "torsion_bar_rate", "third_spring", "tire", "bushings"});
  AxleSpec a;
  if (n["type"]) {
    const SuspensionTypeInfo* type = find_suspension_type(ctx.text(n, "type", path));
    if (!type)
      ctx.fail(n["type"], fmt::format("{}.type: unknown suspension type '{}' (expected one of: {}, solid_axle)", path,
                                      n["type"].Scalar(), suspension_type_names()));
    a.type = type->type;
  }
  const YAML::Node points = ctx.child(n, "hardpoints", path);
  if (n["actuation"]) a.actuation = read_actuation(ctx, n["actuation"], path + ".actuation", points);
  if (n["anti_roll_bar"]) a.bar = read_bar(ctx, n["anti_roll_bar"], path + ".anti_roll_bar");
  if (n["third_spring"]) a.third_spring = read_third_spring(ctx, n["third_spring"], path + ".third_spring");
  if (const std::string problem = layout_problem(a.type, a.actuation, a.bar, a.third_spring.kind()); !problem.empty()) {
    const std::string_view key = problem.substr(0, problem.find_first_of(":."));
    ctx.fail(n[std::string(key)], fmt::format("{}.{}", path, problem));
  }
  read_rates(ctx, n, path, a);  // before the points: a rate of the wrong spring says so first
  const AxleLayout layout = a.layout();
  a.left = read_hardpoints(ctx, points, path + ".hardpoints", layout);
  if (n["hardpoints_right"])
    a.right = read_hardpoints(ctx, n["hardpoints_right"], path + ".hardpoints_right", layout);
  a.wheel_left = read_wheel(ctx, ctx.child(n, "wheel", path), path + ".wheel");
  if (n["wheel_right"]) a.wheel_right = read_wheel(ctx, n["wheel_right"], path + ".wheel_right");
  a.steering = read_steering(ctx, ctx.child(n, "steering", path), path + ".steering");
  read_compliance(ctx, n, path, a);
  return a;
}

}  // namespace

namespace {

ModelSpec model_spec(const YamlContext& ctx, const YAML::Node& root, const std::string& default_name) {
  ctx.check_keys(root, "model", {"name", "vehicle", "front", "rear", "packaging"});
  ModelSpec spec;
  spec.name = root["name"] ? ctx.text(root, "name", "model") : default_name;
  const YAML::Node v = ctx.child(root, "vehicle", "model");
  ctx.check_keys(v, "vehicle", {"mass", "front_mass_fraction", "cg_height",
                                "brake_front_fraction", "drive_front_fraction", "wheelbase"});
  spec.vehicle.mass = ctx.number(v, "mass", "vehicle");
  spec.vehicle.front_mass_fraction = ctx.number(v, "front_mass_fraction", "vehicle");
  spec.vehicle.cg_height = ctx.number(v, "cg_height", "vehicle");
  spec.vehicle.brake_front_fraction = ctx.number(v, "brake_front_fraction", "vehicle");
  spec.vehicle.drive_front_fraction = ctx.number(v, "drive_front_fraction", "vehicle");
  spec.vehicle.wheelbase = ctx.number_or(v, "wheelbase", "vehicle", 0);
  for (Axle a : kAxles) {
    const std::string name(axle_name(a));
    spec.present[int(a)] = bool(root[name]);
    if (spec.has(a)) spec.axle(a) = read_axle(ctx, root[name], name);
  }
  if (!spec.has(Axle::Front) && !spec.has(Axle::Rear))
    ctx.fail(root, "model: missing key model.front or model.rear (at least one axle)");
  if (!(spec.has(Axle::Front) && spec.has(Axle::Rear)) && !v["wheelbase"])
    ctx.fail(v, "missing key vehicle.wheelbase (mm): a model with one axle must give it");
  if (root["packaging"]) spec.packaging = read_packaging(ctx, root["packaging"], root, spec);
  return spec;
}

}  // namespace

ModelSpec read_model_spec(const std::filesystem::path& file) {
  const YamlContext ctx{file.string()};
  return model_spec(ctx, ctx.load(), file.stem().string());
}

ModelSpec read_model_text(const std::string& text, const std::string& name) {
  const YamlContext ctx{name};
  return model_spec(ctx, ctx.parse(text), name);
}

Model load_model(const std::filesystem::path& file) {
  ModelSpec spec = read_model_spec(file);
  try {
    return build_model(spec);
  } catch (const ModelError& e) {
    throw InputError(fmt::format("{}: {}", file.string(), e.what()));
  }
}

namespace {
// The shortest text that reads back to the same double (60.4, not 60.399999999999999).
std::string shortest(double v) { return fmt::format("{}", v); }

void emit_vec(YAML::Emitter& out, const Vec3& v) {
  out << YAML::Flow << YAML::BeginSeq << shortest(v.x()) << shortest(v.y()) << shortest(v.z()) << YAML::EndSeq;
}
void emit_points(YAML::Emitter& out, const Hardpoints& h, const AxleLayout& layout) {
  out << YAML::BeginMap;
  for (const TypePoint& t : layout.points) {
    out << YAML::Key << std::string(t.name) << YAML::Value;
    emit_vec(out, at(h, t.name));
  }
  out << YAML::EndMap;
}
// `hardpoints:` of an axle's own element, as read_element_points reads it.
template <std::size_t N>
void emit_element_points(YAML::Emitter& out, const std::array<Vec3, N>& points, const std::array<std::string_view, N>& names) {
  out << YAML::Key << "hardpoints" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < N; ++i) {
    out << YAML::Key << std::string(names[i]) << YAML::Value;
    emit_vec(out, points[i]);
  }
  out << YAML::EndMap;
}
void emit_wheel(YAML::Emitter& out, const WheelSpec& w) {
  out << YAML::BeginMap << YAML::Key << "half_track" << YAML::Value << shortest(w.half_track)
      << YAML::Key << "longitudinal_offset" << YAML::Value << shortest(w.longitudinal_offset)
      << YAML::Key << "lateral_offset" << YAML::Value << shortest(w.lateral_offset)
      << YAML::Key << "vertical_offset" << YAML::Value << shortest(w.vertical_offset)
      << YAML::Key << "static_camber" << YAML::Value << shortest(w.static_camber)
      << YAML::Key << "static_toe" << YAML::Value << shortest(w.static_toe)
      << YAML::Key << "rim_diameter" << YAML::Value << shortest(w.rim_diameter)
      << YAML::Key << "tire_diameter" << YAML::Value << shortest(w.tire_diameter)
      << YAML::Key << "tire_width" << YAML::Value << shortest(w.tire_width);
  if (w.rim_width > 0)
    out << YAML::Key << "rim_width" << YAML::Value << shortest(w.rim_width) << YAML::Key << "rim_offset"
        << YAML::Value << shortest(w.rim_offset);
  out << YAML::EndMap;
}
}  // namespace

namespace {
void emit_compliance(YAML::Emitter& out, const AxleSpec& ax) {
  auto stiffness = [&](double k) {
    if (std::isinf(k)) out << "rigid";
    else out << shortest(k);
  };
  if (!std::isinf(ax.tire.vertical) || !std::isinf(ax.tire.lateral)) {
    out << YAML::Key << "tire" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "vertical_stiffness" << YAML::Value;
    stiffness(ax.tire.vertical);
    out << YAML::Key << "lateral_stiffness" << YAML::Value;
    stiffness(ax.tire.lateral);
    out << YAML::EndMap;
  }
  if (ax.bushings.empty()) return;
  out << YAML::Key << "bushings" << YAML::Value << YAML::BeginMap;
  for (const BushingSpec& b : ax.bushings) {
    out << YAML::Key << b.point << YAML::Value << YAML::BeginMap << YAML::Key << "stiffness"
        << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < 3; ++i) stiffness(b.stiffness[i]);
    out << YAML::EndSeq;
    if (b.rotational != Vec3::Zero())
      out << YAML::Key << "rotational" << YAML::Value << YAML::Flow << YAML::BeginSeq << shortest(b.rotational.x())
          << shortest(b.rotational.y()) << shortest(b.rotational.z()) << YAML::EndSeq;
    for (auto [key, col] : {std::pair{"x_axis", 0}, {"z_axis", 2}})
      out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << shortest(b.axes(0, col))
          << shortest(b.axes(1, col)) << shortest(b.axes(2, col)) << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}
}  // namespace

void write_model_spec(const ModelSpec& spec, const std::filesystem::path& file) {
  const std::string text = model_text(spec);
  write_atomically(file, [&](std::ostream& os) { os << text; });
}

std::string model_text(const ModelSpec& spec) {
  YAML::Emitter out;
  const VehicleSpec& v = spec.vehicle;
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << spec.name;
  out << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap
      << YAML::Key << "mass" << YAML::Value << shortest(v.mass)
      << YAML::Key << "front_mass_fraction" << YAML::Value << shortest(v.front_mass_fraction)
      << YAML::Key << "cg_height" << YAML::Value << shortest(v.cg_height)
      << YAML::Key << "brake_front_fraction" << YAML::Value << shortest(v.brake_front_fraction)
      << YAML::Key << "drive_front_fraction" << YAML::Value << shortest(v.drive_front_fraction);
  if (v.wheelbase > 0) out << YAML::Key << "wheelbase" << YAML::Value << shortest(v.wheelbase);
  out << YAML::EndMap;
  for (Axle a : kAxles) {
    if (!spec.has(a) && !spec.axle(a).solid_axle) continue;  // build_model hides a solid axle from has()
    const AxleSpec& ax = spec.axle(a);
    out << YAML::Key << std::string(axle_name(a)) << YAML::Value << YAML::BeginMap;
    if (const SolidAxleSpec* s = ax.solid_axle.get()) {
      out << YAML::Key << "type" << YAML::Value << "solid_axle" << YAML::Key << "links" << YAML::Value
          << std::string(axle_links_name(s->links)) << YAML::Key << "lateral" << YAML::Value
          << std::string(lateral_locator_name(s->lateral)) << YAML::Key << "hardpoints" << YAML::Value << YAML::BeginMap;
      for (AxlePoint p : axle_points(s->links, s->lateral)) {
        out << YAML::Key << std::string(axle_point_name(p)) << YAML::Value;
        emit_vec(out, *s->point[std::size_t(p)]);
      }
      out << YAML::EndMap << YAML::Key << "wheel" << YAML::Value;
      emit_wheel(out, s->wheel);
      if (s->spring_rate) out << YAML::Key << "spring_rate" << YAML::Value << shortest(*s->spring_rate);
      out << YAML::EndMap;
      continue;
    }
    const AxleLayout layout = ax.layout();
    if (ax.type != SuspensionType::DoubleWishbone)
      out << YAML::Key << "type" << YAML::Value << std::string(layout.type->name);
    if (ax.actuation.separate_damper()) {
      out << YAML::Key << "actuation" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
          << std::string(actuation_name(ax.actuation.type));
      if (ax.actuation.rocker()) out << YAML::Key << "rod_on" << YAML::Value << std::string(mount_name(ax.actuation.rod_on));
      if (ax.actuation.torsion_bar) out << YAML::Key << "spring" << YAML::Value << "torsion_bar";
      if (ax.actuation.spring_on) out << YAML::Key << "spring_on" << YAML::Value << std::string(mount_name(*ax.actuation.spring_on));
      out << YAML::EndMap;
    }
    if (ax.bar.type != BarSpec::Type::None)
      out << YAML::Key << "anti_roll_bar" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
          << std::string(bar_name(ax.bar.type)) << YAML::Key << "on" << YAML::Value << std::string(mount_name(ax.bar.on)) << YAML::Key
          << "stiffness" << YAML::Value << shortest(ax.bar.stiffness) << YAML::EndMap;
    out << YAML::Key << "hardpoints" << YAML::Value;
    emit_points(out, ax.left, layout);
    if (ax.right) {
      out << YAML::Key << "hardpoints_right" << YAML::Value;
      emit_points(out, *ax.right, layout);
    }
    out << YAML::Key << "wheel" << YAML::Value;
    emit_wheel(out, ax.wheel_left);
    if (ax.wheel_right) {
      out << YAML::Key << "wheel_right" << YAML::Value;
      emit_wheel(out, *ax.wheel_right);
    }
    const SteeringSpec& st = ax.steering;
    out << YAML::Key << "steering" << YAML::Value << YAML::BeginMap << YAML::Key << "type" << YAML::Value
        << (st.type == SteeringSpec::Type::Rack ? "rack" : st.type == SteeringSpec::Type::PitmanArm ? "pitman_arm" : "fixed");
    if (st.type == SteeringSpec::Type::Rack) out << YAML::Key << "c_factor" << YAML::Value << shortest(st.c_factor);
    if (st.type == SteeringSpec::Type::PitmanArm) {
      out << YAML::Key << "box_ratio" << YAML::Value << shortest(st.box_ratio);
      emit_element_points(out, st.points, kPitmanPointNames);
    }
    out << YAML::EndMap;
    if (ax.spring_rate) out << YAML::Key << "spring_rate" << YAML::Value << shortest(*ax.spring_rate);
    if (ax.torsion_bar_rate) out << YAML::Key << "torsion_bar_rate" << YAML::Value << shortest(*ax.torsion_bar_rate);
    if (ax.third_spring.present) {
      const bool tbar = ax.third_spring.on == ThirdSpring::TBar;
      out << YAML::Key << "third_spring" << YAML::Value << YAML::BeginMap << YAML::Key << "on" << YAML::Value
          << (tbar ? "t_bar" : "rockers");
      if (ax.third_spring.rate) out << YAML::Key << "rate" << YAML::Value << shortest(*ax.third_spring.rate);
      if (tbar) emit_element_points(out, ax.third_spring.tbar_points, kTBarThirdSpringPointNames);
      out << YAML::EndMap;
    }
    emit_compliance(out, ax);
    out << YAML::EndMap;
  }
  if (spec.packaging.present)
    out << YAML::Key << "packaging" << YAML::Value << YAML::BeginMap << YAML::Key << "rim_clearance" << YAML::Value
        << shortest(spec.packaging.rim_clearance) << YAML::Key << "link_distance" << YAML::Value
        << shortest(spec.packaging.link_distance)
        << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + '\n';
}

}  // namespace hardpoint::io
