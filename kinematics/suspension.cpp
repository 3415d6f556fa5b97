#include "kinematics/suspension.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hardpoint {

namespace {

using P = Point;

// Double A-arm, direct-acting coil-over (the thesis's suspension).
constexpr TypePoint kWishbonePoints[] = {
    {P::CHAS_LowFor, kChassis, "CHAS_LowFor"}, {P::CHAS_LowAft, kChassis, "CHAS_LowAft"},
    {P::CHAS_UppFor, kChassis, "CHAS_UppFor"}, {P::CHAS_UppAft, kChassis, "CHAS_UppAft"},
    {P::UPRI_LowPnt, kUpright, "UPRI_LowPnt"}, {P::UPRI_UppPnt, kUpright, "UPRI_UppPnt"},
    {P::CHAS_TiePnt, kChassis, "CHAS_TiePnt"}, {P::UPRI_TiePnt, kUpright, "UPRI_TiePnt"},
    {P::NSMA_AttPnt, kUpright, "NSMA_AttPnt"}, {P::CHAS_AttPnt, kChassis, "CHAS_AttPnt"}};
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
    {P::CHAS_LowFor, kChassis, "CHAS_LowFor"}, {P::CHAS_LowAft, kChassis, "CHAS_LowAft"},
    {P::UPRI_LowPnt, kUpright, "UPRI_LowPnt"}, {P::CHAS_TiePnt, kChassis, "CHAS_TiePnt"},
    {P::UPRI_TiePnt, kUpright, "UPRI_TiePnt"}, {P::CHAS_StrPnt, kChassis, "CHAS_StrPnt"},
    {P::UPRI_StrPnt, kUpright, "UPRI_StrPnt"}};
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
constexpr std::array<std::string_view, 3> kBarNames{"none", "u_bar", "t_bar"};

// The points each actuation, spring, bar and third spring adds to its type's, by the Mount
// they sit on where they have one.
// Push/pull rod and rocker: the rocker axis and the rod's end on the rocker.
constexpr TypePoint kRockerPoints[] = {
    {P::CHAS_RocAx1, kChassis, "CHAS_RocAx1"}, {P::CHAS_RocAx2, kChassis, "CHAS_RocAx2"},
    {P::ROCK_RodPnt, kRocker, "ROCK_RodPnt"}};
// The rod's other end.
constexpr TypePoint kRodEnds[] = {{P::ROCK_RodPnt, kRocker, "ROCK_RodPnt"},
                                  {P::LOWA_RodPnt, kLowerArm, "LOWA_RodPnt"},
                                  {P::UPPA_RodPnt, kUpperArm, "UPPA_RodPnt"},
                                  {P::UPRI_RodPnt, kUpright, "UPRI_RodPnt"}};
// A spring's moving end (a rocker's coil-over, or a direct actuation's spring apart from the
// type's element, then the damper) and its chassis end.
constexpr TypePoint kSpringEnds[] = {{P::ROCK_SprPnt, kRocker, "ROCK_SprPnt"},
                                     {P::LOWA_SprPnt, kLowerArm, "LOWA_SprPnt"},
                                     {P::UPPA_SprPnt, kUpperArm, "UPPA_SprPnt"},
                                     {P::UPRI_SprPnt, kUpright, "UPRI_SprPnt"}};
constexpr TypePoint kSpringChassis{P::CHAS_SprPnt, kChassis, "CHAS_SprPnt"};
// A rocker's separate damper.
constexpr TypePoint kDamperPoints[] = {{P::ROCK_DmpPnt, kRocker, "ROCK_DmpPnt"}, {P::CHAS_DmpPnt, kChassis, "CHAS_DmpPnt"}};
// The third (heave) spring's end on this side's rocker (its other end is the other side's).
constexpr TypePoint kThirdSpringEnd{P::ROCK_3rdPnt, kRocker, "ROCK_3rdPnt"};
// U-bar: the tube's bearing and the bar arm's end.
constexpr TypePoint kUBarPoints[] = {{P::CHAS_BarPnt, kChassis, "CHAS_BarPnt"}, {P::BARA_LnkPnt, kBarArm, "BARA_LnkPnt"}};
// T-bar: its chassis pivot axis, the junction of shaft and lever, the lever's end.
constexpr TypePoint kTBarPoints[] = {{P::CHAS_TbrPiv, kChassis, "CHAS_TbrPiv"},
                                     {P::CHAS_TbrAxs, kChassis, "CHAS_TbrAxs"},
                                     {P::TBAR_Junc, kTBar, "TBAR_Junc"},
                                     {P::TBAR_LnkPnt, kTBar, "TBAR_LnkPnt"}};
// The drop link's lower end, on the bar's mount.
constexpr TypePoint kDropEnds[] = {{P::ROCK_BarPnt, kRocker, "ROCK_BarPnt"},
                                   {P::LOWA_BarPnt, kLowerArm, "LOWA_BarPnt"},
                                   {P::UPPA_BarPnt, kUpperArm, "UPPA_BarPnt"},
                                   {P::UPRI_BarPnt, kUpright, "UPRI_BarPnt"}};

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

const TypePoint& mount_point(Mount m, bool rod) { return (rod ? kRodEnds : kDropEnds)[std::size_t(m)]; }
const TypePoint& spring_point(Mount m) { return kSpringEnds[std::size_t(m)]; }

std::string layout_problem(SuspensionType t, const ActuationSpec& a, const BarSpec& b, ThirdSpring third_spring) {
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
  if (third_spring == ThirdSpring::TBar && b.type != BarSpec::Type::TBar)
    return "third_spring.on: t_bar: this axle has no T-bar (anti_roll_bar: {type: t_bar})";
  if (third_spring == ThirdSpring::Rockers && !a.rocker())
    return "third_spring: it runs between the axle's two rockers; a direct actuation has none (give a push_rod or pull_rod)";
  if (b.type != BarSpec::Type::None && !has_mount(type, a, b.on))
    return fmt::format("anti_roll_bar.on: {}: this {} axle with actuation {} has no {} (it has: {})",
                       mount_name(b.on), type.name, actuation_name(a.type), mount_name(b.on), mounts(type, a));
  return {};
}

AxleLayout axle_layout(SuspensionType t, const ActuationSpec& a, const BarSpec& b, ThirdSpring third_spring) {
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
  auto add = [&](const TypePoint& p) { l.points.push(p); };
  auto pair = [&](Point p, Point q) {
    l.distinct.push({p, q});
    l.links.push({p, q});
  };
  if (rocker) {
    const Point rod = mount_point(a.rod_on, true).point;
    for (const TypePoint& p : kRockerPoints) add(p);
    add(mount_point(a.rod_on, true));
    const bool coil = !a.torsion_bar;  // a torsion bar is the rocker's axis: no spring points
    if (coil) {
      add(spring_point(Mount::Rocker));
      add(kSpringChassis);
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
      for (const TypePoint& p : kDamperPoints) add(p);
      pair(P::ROCK_DmpPnt, P::CHAS_DmpPnt);
      l.links.push({P::ROCK_DmpPnt, P::CHAS_RocAx1});
      l.damper = {P::ROCK_DmpPnt, P::CHAS_DmpPnt};
      if (a.torsion_bar) l.spring = l.damper;
    }
  }
  if (a.spring_on) {  // the spring apart; the type's element stays, as the damper
    const Point end = spring_point(*a.spring_on).point;
    add(spring_point(*a.spring_on));
    add(kSpringChassis);
    pair(end, P::CHAS_SprPnt);
    l.links.push({end, anchor(*a.spring_on)});
    l.spring = {end, P::CHAS_SprPnt};
  }
  if (third_spring == ThirdSpring::Rockers) {  // its other end is the other side's: drawn across the car (drawing.cpp)
    add(kThirdSpringEnd);
    l.links.push({P::ROCK_3rdPnt, P::CHAS_RocAx1});
  }
  if (b.type == BarSpec::Type::UBar) {
    for (const TypePoint& p : kUBarPoints) add(p);
    pair(P::CHAS_BarPnt, P::BARA_LnkPnt);
  } else if (b.type == BarSpec::Type::TBar) {
    // The T turns about the pivot axis CHAS_TbrPiv-CHAS_TbrAxs; its lever twists about the
    // shaft CHAS_TbrPiv-TBAR_Junc.
    for (const TypePoint& p : kTBarPoints) add(p);
    pair(P::CHAS_TbrPiv, P::CHAS_TbrAxs);
    pair(P::CHAS_TbrPiv, P::TBAR_Junc);
    pair(P::TBAR_Junc, P::TBAR_LnkPnt);
    l.off_axis.push(kTBarShaftOffAxis);
    l.off_axis.push(kTBarLeverOffAxis);
  }
  if (b.type != BarSpec::Type::None) {
    const Point drop = mount_point(b.on, false).point, end = b.type == BarSpec::Type::UBar ? P::BARA_LnkPnt : P::TBAR_LnkPnt;
    add(mount_point(b.on, false));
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

const TypePoint& AxleLayout::point(Point p) const {
  if (const TypePoint* t = find_point(points, p)) return *t;
  throw std::logic_error(fmt::format("point {} is not one of a {}'s ({})", int(p), what(), point_names()));
}
int AxleLayout::body(Point p) const { return point(p).body; }
std::string_view AxleLayout::name(Point p) const { return point(p).name; }

std::optional<Point> AxleLayout::find(std::string_view name) const {
  for (const TypePoint& t : points)
    if (t.name == name) return t.point;
  return std::nullopt;
}

std::string AxleLayout::point_names() const {
  std::vector<std::string_view> names;
  for (const TypePoint& t : points) names.push_back(t.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

std::string AxleLayout::what() const {
  std::string s = fmt::format("{} suspension", type->name);
  if (actuation.rocker()) s += fmt::format(" with a {}", actuation_name(actuation.type));
  if (bar.type != BarSpec::Type::None) s += fmt::format(" {} a {}", actuation.rocker() ? "and" : "with", bar_name(bar.type));
  if (third_spring != ThirdSpring::None) s += third_spring == ThirdSpring::TBar ? " and a third spring on the T-bar" : " and a third spring";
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

std::span<const TypePoint> template_points() {
  static const std::vector<TypePoint> all = [] {
    std::vector<TypePoint> v;
    const auto add = [&](std::span<const TypePoint> points) {
      for (const TypePoint& p : points)
        if (std::none_of(v.begin(), v.end(), [&](const TypePoint& q) { return q.name == p.name; })) v.push_back(p);
    };
    for (const SuspensionTypeInfo* t : kTypes) add(t->points);
    for (std::span<const TypePoint> part : {std::span<const TypePoint>(kRockerPoints), {kRodEnds}, {kSpringEnds},
                                            {&kSpringChassis, 1}, {kDamperPoints}, {&kThirdSpringEnd, 1}, {kUBarPoints},
                                            {kTBarPoints}, {kDropEnds}})
      add(part);
    return v;
  }();
  return all;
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
