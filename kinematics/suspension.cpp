#include "kinematics/suspension.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

namespace hardpoint {

namespace {

using P = Point;

// Double A-arm, direct-acting coil-over (the thesis's suspension).
constexpr TypePoint kWishbonePoints[] = {
    {P::CHAS_LowFor, kChassis}, {P::CHAS_LowAft, kChassis}, {P::CHAS_UppFor, kChassis},
    {P::CHAS_UppAft, kChassis}, {P::UPRI_LowPnt, kUpright}, {P::UPRI_UppPnt, kUpright},
    {P::CHAS_TiePnt, kChassis}, {P::UPRI_TiePnt, kUpright}, {P::NSMA_AttPnt, kUpright},
    {P::CHAS_AttPnt, kChassis}};
constexpr std::pair<P, P> kWishboneDistinct[] = {
    {P::CHAS_LowFor, P::CHAS_LowAft}, {P::CHAS_UppFor, P::CHAS_UppAft},
    {P::UPRI_LowPnt, P::UPRI_UppPnt}, {P::UPRI_LowPnt, P::UPRI_TiePnt},
    {P::UPRI_UppPnt, P::UPRI_TiePnt}, {P::CHAS_TiePnt, P::UPRI_TiePnt},
    {P::NSMA_AttPnt, P::CHAS_AttPnt}, {P::CHAS_LowFor, P::UPRI_LowPnt},
    {P::CHAS_LowAft, P::UPRI_LowPnt}, {P::CHAS_UppFor, P::UPRI_UppPnt},
    {P::CHAS_UppAft, P::UPRI_UppPnt}};
constexpr OffAxis kWishboneOffAxis[] = {
    {P::UPRI_TiePnt, P::UPRI_LowPnt, P::UPRI_UppPnt,
     "UPRI_TiePnt lies on the kingpin axis (UPRI_LowPnt-UPRI_UppPnt): steering is undefined"},
    {P::UPRI_LowPnt, P::CHAS_LowFor, P::CHAS_LowAft, "UPRI_LowPnt lies on the lower arm's pivot axis"},
    {P::UPRI_UppPnt, P::CHAS_UppFor, P::CHAS_UppAft, "UPRI_UppPnt lies on the upper arm's pivot axis"}};
constexpr std::pair<P, P> kWishboneLinks[] = {
    {P::CHAS_LowFor, P::UPRI_LowPnt}, {P::CHAS_LowAft, P::UPRI_LowPnt}, {P::CHAS_UppFor, P::UPRI_UppPnt},
    {P::CHAS_UppAft, P::UPRI_UppPnt}, {P::CHAS_TiePnt, P::UPRI_TiePnt}, {P::UPRI_LowPnt, P::UPRI_UppPnt},
    {P::UPRI_LowPnt, P::UPRI_TiePnt}, {P::UPRI_UppPnt, P::UPRI_TiePnt}, {P::NSMA_AttPnt, P::CHAS_AttPnt}};
constexpr TypeLink kWishboneLegs[] = {{P::UPRI_LowPnt, P::CHAS_LowFor, "lower_front_leg"},
                                      {P::UPRI_LowPnt, P::CHAS_LowAft, "lower_rear_leg"},
                                      {P::UPRI_UppPnt, P::CHAS_UppFor, "upper_front_leg"},
                                      {P::UPRI_UppPnt, P::CHAS_UppAft, "upper_rear_leg"}};

// MacPherson strut: lower A-arm, the strut rigid with the upright from UPRI_StrPnt up through
// the top mount CHAS_StrPnt (which slides along it), tie rod.
constexpr TypePoint kStrutPoints[] = {
    {P::CHAS_LowFor, kChassis}, {P::CHAS_LowAft, kChassis}, {P::UPRI_LowPnt, kUpright},
    {P::CHAS_TiePnt, kChassis}, {P::UPRI_TiePnt, kUpright}, {P::CHAS_StrPnt, kChassis},
    {P::UPRI_StrPnt, kUpright}};
constexpr std::pair<P, P> kStrutDistinct[] = {
    {P::CHAS_LowFor, P::CHAS_LowAft}, {P::UPRI_LowPnt, P::UPRI_TiePnt},
    {P::UPRI_LowPnt, P::CHAS_StrPnt}, {P::CHAS_TiePnt, P::UPRI_TiePnt},
    {P::UPRI_StrPnt, P::CHAS_StrPnt}, {P::CHAS_LowFor, P::UPRI_LowPnt},
    {P::CHAS_LowAft, P::UPRI_LowPnt}};
constexpr OffAxis kStrutOffAxis[] = {
    {P::UPRI_TiePnt, P::UPRI_LowPnt, P::CHAS_StrPnt,
     "UPRI_TiePnt lies on the steering axis (UPRI_LowPnt-CHAS_StrPnt): steering is undefined"},
    {P::UPRI_LowPnt, P::CHAS_LowFor, P::CHAS_LowAft, "UPRI_LowPnt lies on the lower arm's pivot axis"}};
constexpr std::pair<P, P> kStrutLinks[] = {
    {P::CHAS_LowFor, P::UPRI_LowPnt}, {P::CHAS_LowAft, P::UPRI_LowPnt}, {P::CHAS_TiePnt, P::UPRI_TiePnt},
    {P::UPRI_LowPnt, P::UPRI_StrPnt}, {P::UPRI_LowPnt, P::UPRI_TiePnt}, {P::UPRI_StrPnt, P::UPRI_TiePnt},
    {P::UPRI_StrPnt, P::CHAS_StrPnt}};
constexpr TypeLink kStrutLegs[] = {{P::UPRI_LowPnt, P::CHAS_LowFor, "lower_front_leg"},
                                   {P::UPRI_LowPnt, P::CHAS_LowAft, "lower_rear_leg"}};

constexpr SuspensionTypeInfo kWishboneType{
    SuspensionType::DoubleWishbone, "double_wishbone", kWishbonePoints, kWishboneDistinct,
    kWishboneOffAxis, P::UPRI_LowPnt, P::UPRI_UppPnt, P::NSMA_AttPnt, P::CHAS_AttPnt,
    {InstantPlane{P::CHAS_LowFor, P::CHAS_LowAft, P::UPRI_LowPnt},
     InstantPlane{P::CHAS_UppFor, P::CHAS_UppAft, P::UPRI_UppPnt}},
    kWishboneLinks, true, kWishboneLegs};
constexpr SuspensionTypeInfo kStrutType{
    SuspensionType::MacPherson, "macpherson", kStrutPoints, kStrutDistinct, kStrutOffAxis,
    P::UPRI_LowPnt, P::CHAS_StrPnt, P::UPRI_StrPnt, P::CHAS_StrPnt,
    {InstantPlane{P::CHAS_LowFor, P::CHAS_LowAft, P::UPRI_LowPnt},
     InstantPlane{P::CHAS_StrPnt, P::UPRI_StrPnt, P::CHAS_StrPnt, true}},
    kStrutLinks, false, kStrutLegs};

// By SuspensionType.
constexpr const SuspensionTypeInfo* kTypes[] = {&kWishboneType, &kStrutType, &kFiveLinkType, &kSemiTrailingArmType};

constexpr std::array<std::string_view, 3> kActuationNames{"direct", "push_rod", "pull_rod"};
constexpr std::array<std::string_view, 4> kMountNames{"rocker", "lower_arm", "upper_arm", "upright"};
constexpr std::array<int, 4> kMountBody{kRocker, kLowerArm, kUpperArm, kUpright};
constexpr std::array<std::string_view, 3> kBarNames{"none", "u_bar", "t_bar"};

// Where a drawing attaches a rod's or drop link's end to the body it is on.
Point anchor(Mount m) {
  constexpr std::array<Point, 4> a{P::CHAS_RocAx1, P::UPRI_LowPnt, P::UPRI_UppPnt, P::UPRI_LowPnt};
  return a[std::size_t(m)];
}

bool has_mount(const SuspensionTypeInfo& type, const ActuationSpec& a, Mount m) {
  switch (m) {
    case Mount::Rocker: return a.rocker();
    // An A-arm: its pivots and its ball joint (a five-link's links have no ball joint in common).
    case Mount::LowerArm: return type.has(P::CHAS_LowFor) && type.has(P::UPRI_LowPnt);
    case Mount::UpperArm: return type.has(P::CHAS_UppFor) && type.has(P::UPRI_UppPnt);
    case Mount::Upright: return true;
  }
  return false;
}

std::string mounts(const SuspensionTypeInfo& type, const ActuationSpec& a) {
  std::vector<std::string_view> names;
  for (std::size_t i = 0; i < kMountNames.size(); ++i)
    if (has_mount(type, a, Mount(i))) names.push_back(kMountNames[i]);
  return fmt::format("{}", fmt::join(names, ", "));
}

constexpr OffAxis kRockerOffAxis{P::ROCK_RodPnt, P::CHAS_RocAx1, P::CHAS_RocAx2,
                                 "ROCK_RodPnt lies on the rocker axis (CHAS_RocAx1-CHAS_RocAx2): the rod cannot turn the rocker"};

constexpr OffAxis kTBarShaftOffAxis{P::TBAR_Junc, P::CHAS_TbrPiv, P::CHAS_TbrAxs,
                                    "TBAR_Junc lies on the T-bar's pivot axis (CHAS_TbrPiv-CHAS_TbrAxs): its shaft must leave the axis"};
constexpr OffAxis kTBarLeverOffAxis{P::TBAR_LnkPnt, P::CHAS_TbrPiv, P::TBAR_Junc,
                                    "TBAR_LnkPnt lies on the T-bar's shaft (CHAS_TbrPiv-TBAR_Junc): the lever has no length"};

}  // namespace

std::string_view actuation_name(Actuation a) { return kActuationNames[std::size_t(a)]; }
std::string_view mount_name(Mount m) { return kMountNames[std::size_t(m)]; }
std::optional<Mount> find_mount(std::string_view name) {
  for (std::size_t i = 0; i < kMountNames.size(); ++i)
    if (kMountNames[i] == name) return Mount(i);
  return std::nullopt;
}

std::string_view bar_name(BarSpec::Type t) { return kBarNames[std::size_t(t)]; }
std::optional<BarSpec::Type> find_bar(std::string_view name) {
  for (std::size_t i = 1; i < kBarNames.size(); ++i)
    if (kBarNames[i] == name) return BarSpec::Type(i);
  return std::nullopt;
}

Point mount_point(Mount m, bool rod) {
  constexpr std::array<Point, 4> rods{P::ROCK_RodPnt, P::LOWA_RodPnt, P::UPPA_RodPnt, P::UPRI_RodPnt};
  constexpr std::array<Point, 4> bars{P::ROCK_BarPnt, P::LOWA_BarPnt, P::UPPA_BarPnt, P::UPRI_BarPnt};
  return (rod ? rods : bars)[std::size_t(m)];
}

Point spring_point(Mount m) {
  constexpr std::array<Point, 4> springs{P::ROCK_SprPnt, P::LOWA_SprPnt, P::UPPA_SprPnt, P::UPRI_SprPnt};
  return springs[std::size_t(m)];
}

std::string layout_problem(SuspensionType t, const ActuationSpec& a, const BarSpec& b, bool third_spring) {
  const SuspensionTypeInfo& type = suspension_type(t);
  if (a.spring_on && a.rocker())
    return "actuation.spring_on: a rocker's spring is on the rocker (ROCK_SprPnt); spring_on is for a direct actuation";
  if (a.spring_on && (*a.spring_on == Mount::Rocker || !has_mount(type, a, *a.spring_on)))
    return fmt::format("actuation.spring_on: {}: a direct {} axle has no {} (it has: {})", mount_name(*a.spring_on),
                       type.name, mount_name(*a.spring_on), mounts(type, a));
  if (a.rocker() && a.rod_on == Mount::Rocker)
    return "actuation.rod_on: the rod cannot start on the rocker it drives (expected lower_arm, upper_arm or upright)";
  if (a.rocker() && !has_mount(type, a, a.rod_on))
    return fmt::format("actuation: a {} starts on the {}, which a {} axle does not have (it has: {})",
                       actuation_name(a.type), mount_name(a.rod_on), type.name, mounts(type, a));
  if (a.torsion_bar && !a.rocker())
    return "actuation.spring: a torsion bar lies on a rocker's axis; a direct actuation has no rocker";
  if (a.torsion_bar && !a.damper)
    return "actuation.spring: a torsion bar on the rocker axis needs a separate damper (ROCK_DmpPnt, CHAS_DmpPnt)";
  if (third_spring && !a.rocker())
    return "third_spring: it runs between the axle's two rockers; a direct actuation has none (give a push_rod or pull_rod)";
  if (b.type != BarSpec::Type::None && !has_mount(type, a, b.on))
    return fmt::format("anti_roll_bar.on: {}: this {} axle with actuation {} has no {} (it has: {})",
                       mount_name(b.on), type.name, actuation_name(a.type), mount_name(b.on), mounts(type, a));
  return {};
}

AxleLayout axle_layout(SuspensionType t, const ActuationSpec& a, const BarSpec& b, bool third_spring) {
  if (const std::string problem = layout_problem(t, a, b, third_spring); !problem.empty()) throw std::invalid_argument(problem);
  AxleLayout l;
  l.type = &suspension_type(t);
  l.actuation = a;
  l.bar = b;
  l.third_spring = third_spring;
  const bool rocker = a.rocker();
  const auto coilover = [&](Point p) {
    return rocker && l.type->element_only_spring && (p == l.type->element_moving || p == l.type->element_chassis);
  };
  for (const TypePoint& p : l.type->points)
    if (!coilover(p.point)) l.points.push(p);
  for (auto pair : l.type->distinct)
    if (!coilover(pair.first) && !coilover(pair.second)) l.distinct.push(pair);
  for (const OffAxis& o : l.type->off_axis) l.off_axis.push(o);
  for (auto pair : l.type->links)
    if (!coilover(pair.first) && !coilover(pair.second)) l.links.push(pair);
  l.spring = l.damper = {l.type->element_moving, l.type->element_chassis};
  auto add = [&](Point p, int body) { l.points.push({p, body}); };
  auto pair = [&](Point p, Point q) {
    l.distinct.push({p, q});
    l.links.push({p, q});
  };
  if (rocker) {
    const Point rod = mount_point(a.rod_on, true);
    add(P::CHAS_RocAx1, kChassis);
    add(P::CHAS_RocAx2, kChassis);
    add(P::ROCK_RodPnt, kRocker);
    add(rod, kMountBody[std::size_t(a.rod_on)]);
    const bool coil = !a.torsion_bar;  // a torsion bar is the rocker's axis: no spring points
    if (coil) {
      add(P::ROCK_SprPnt, kRocker);
      add(P::CHAS_SprPnt, kChassis);
    }
    pair(P::CHAS_RocAx1, P::CHAS_RocAx2);
    pair(rod, P::ROCK_RodPnt);
    if (coil) pair(P::ROCK_SprPnt, P::CHAS_SprPnt);
    l.off_axis.push(kRockerOffAxis);
    l.links.push({rod, anchor(a.rod_on)});
    if (coil) l.links.push({P::ROCK_RodPnt, P::ROCK_SprPnt});
    l.links.push({P::ROCK_RodPnt, P::CHAS_RocAx1});
    if (coil) {
      l.links.push({P::ROCK_SprPnt, P::CHAS_RocAx1});
      l.spring = l.damper = {P::ROCK_SprPnt, P::CHAS_SprPnt};
    }
    if (a.damper) {
      add(P::ROCK_DmpPnt, kRocker);
      add(P::CHAS_DmpPnt, kChassis);
      pair(P::ROCK_DmpPnt, P::CHAS_DmpPnt);
      l.links.push({P::ROCK_DmpPnt, P::CHAS_RocAx1});
      l.damper = {P::ROCK_DmpPnt, P::CHAS_DmpPnt};
      if (a.torsion_bar) l.spring = l.damper;
    }
  }
  if (a.spring_on) {  // the spring apart; the type's element stays, as the damper
    const Point end = spring_point(*a.spring_on);
    add(end, kMountBody[std::size_t(*a.spring_on)]);
    add(P::CHAS_SprPnt, kChassis);
    pair(end, P::CHAS_SprPnt);
    l.links.push({end, anchor(*a.spring_on)});
    l.spring = {end, P::CHAS_SprPnt};
  }
  if (third_spring) {  // its other end is the other side's: drawn across the car (drawing.cpp)
    add(P::ROCK_3rdPnt, kRocker);
    l.links.push({P::ROCK_3rdPnt, P::CHAS_RocAx1});
  }
  if (b.type == BarSpec::Type::UBar) {
    add(P::CHAS_BarPnt, kChassis);
    add(P::BARA_LnkPnt, kBarArm);
    pair(P::CHAS_BarPnt, P::BARA_LnkPnt);
  } else if (b.type == BarSpec::Type::TBar) {
    // The T turns about the pivot axis CHAS_TbrPiv-CHAS_TbrAxs; its lever twists about the
    // shaft CHAS_TbrPiv-TBAR_Junc.
    add(P::CHAS_TbrPiv, kChassis);
    add(P::CHAS_TbrAxs, kChassis);
    add(P::TBAR_Junc, kTBar);
    add(P::TBAR_LnkPnt, kTBar);
    pair(P::CHAS_TbrPiv, P::CHAS_TbrAxs);
    pair(P::CHAS_TbrPiv, P::TBAR_Junc);
    pair(P::TBAR_Junc, P::TBAR_LnkPnt);
    l.off_axis.push(kTBarShaftOffAxis);
    l.off_axis.push(kTBarLeverOffAxis);
  }
  if (b.type != BarSpec::Type::None) {
    const Point drop = mount_point(b.on, false), end = b.type == BarSpec::Type::UBar ? P::BARA_LnkPnt : P::TBAR_LnkPnt;
    add(drop, kMountBody[std::size_t(b.on)]);
    pair(end, drop);
    l.links.push({drop, anchor(b.on)});
  }
  return l;
}

namespace {
template <class Points>
const TypePoint* find_point(const Points& points, Point p) {
  for (const TypePoint& t : points)
    if (t.point == p) return &t;
  return nullptr;
}
}  // namespace

bool AxleLayout::has(Point p) const { return find_point(points, p); }

int AxleLayout::body(Point p) const {
  if (const TypePoint* t = find_point(points, p)) return t->body;
  throw std::logic_error(fmt::format("{} is not a point of a {}", point_name(p), what()));
}

std::string AxleLayout::point_names() const {
  std::vector<std::string_view> names;
  for (const TypePoint& t : points) names.push_back(point_name(t.point));
  return fmt::format("{}", fmt::join(names, ", "));
}

std::string AxleLayout::what() const {
  std::string s = fmt::format("{} suspension", type->name);
  if (actuation.rocker()) s += fmt::format(" with a {}", actuation_name(actuation.type));
  if (bar.type != BarSpec::Type::None) s += fmt::format(" {} a {}", actuation.rocker() ? "and" : "with", bar_name(bar.type));
  if (third_spring) s += " and a third spring";
  return s;
}

bool SuspensionTypeInfo::has(Point p) const { return find_point(points, p); }

Axis Twist::axis() const {
  // A rotation about the line through c moves `origin` by v = omega x (origin - c).
  const double w2 = omega.squaredNorm();
  return {origin + omega.cross(velocity) / w2, omega / std::sqrt(w2)};
}

Axis steering_axis(const SuspensionTypeInfo& type, const std::array<Vec3, kPointCount>& p) {
  if (!type.has_steering_axis()) throw std::logic_error(fmt::format("a {} has no steering axis", type.name));
  if (!type.link_axes) {
    const Vec3& low = p[std::size_t(type.kingpin_low)];
    return {low, (p[std::size_t(type.kingpin_high)] - low).normalized()};
  }
  Axis a = link_rotations(type, p).twist[0].axis();
  if (a.direction.z() < 0) a.direction = -a.direction;
  return a;
}

const SuspensionTypeInfo& suspension_type(SuspensionType t) { return *kTypes[int(t)]; }
std::span<const SuspensionTypeInfo* const> suspension_types() { return kTypes; }

const SuspensionTypeInfo* find_suspension_type(std::string_view name) {
  for (const SuspensionTypeInfo* t : kTypes)
    if (t->name == name) return t;
  return nullptr;
}

std::string suspension_type_names() {
  std::vector<std::string_view> names;
  for (const SuspensionTypeInfo* t : kTypes) names.push_back(t->name);
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace hardpoint
