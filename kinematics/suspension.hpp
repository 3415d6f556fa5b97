#pragma once
// Suspension types as data: per type, its named points and the body carrying each, the
// constraints built from them (model.cpp), and what the channels and drawings ask of it: the
// steering axis, the spring/damper element, the front-view instant-centre planes and the
// links to draw. docs/model.md describes each type.
#include <optional>
#include <span>
#include <string>

#include "kinematics/linkage.hpp"

namespace hardpoint {

enum class SuspensionType { DoubleWishbone, MacPherson, FiveLink, SemiTrailingArm };

// Body numbers: the upright is Newton's body 0; the A-arms, the rocker and the anti-roll-bar
// arm are stage bodies (rocker.hpp), solved after it where a rod, spring or drop link needs them.
// The T-bar is no corner's body: shared by both sides, it is solved per axle (tbar.hpp).
inline constexpr int kUpright = 0;
inline constexpr int kLowerArm = kMaxBodies, kUpperArm = kMaxBodies + 1, kRocker = kMaxBodies + 2,
                     kBarArm = kMaxBodies + 3, kTBar = kMaxBodies + kMaxStages;

// A point a template declares: its index, its body and its name (as in the model file, the
// exchange formats and the position columns).
struct TypePoint {
  Point point;
  int body;  // kChassis or a moving body (0: the upright)
  std::string_view name;
};

// A plane through `a` that cuts the front-view plane in a line through the instant centre:
// the plane of a, b, c (an A-arm: its two pivots and its ball joint), or, with normal_ab,
// the plane through a normal to b - a (a strut: the instant centre lies on the normal to the
// strut at its top mount).
struct InstantPlane {
  Point a, b, c;
  bool normal_ab = false;
};

// Distinct points a model must give (a link's ends, an arm's pivots) and "point off the axis
// through a and b" checks, each with the reason shown when it fails.
struct OffAxis {
  Point point, a, b;
  std::string_view what;
};

// A two-force link holding the upright, upright end first (a Distance row of its linkage), with
// its member name (forces.hpp: force_<name>).
struct TypeLink {
  Point upright, chassis;
  std::string_view name;
};

struct SuspensionTypeInfo {
  SuspensionType type;
  std::string_view name;  // as in the model file's `type:`
  std::span<const TypePoint> points;
  std::span<const std::pair<Point, Point>> distinct;
  std::span<const OffAxis> off_axis;
  Point kingpin_low, kingpin_high;   // the steering axis, from low to high
  Point element_moving, element_chassis;  // the coil-over (a strut: the strut itself)
  std::array<InstantPlane, 2> instant;
  std::span<const std::pair<Point, Point>> links;  // what the drawings draw
  // The element's points carry nothing else (a coil-over, not a strut): a rocker replaces them.
  bool element_only_spring = false;
  // The links holding the upright besides the tie rod, in linkage order (model.cpp).
  std::span<const TypeLink> upright_links;
  // The steering axis and the front-view instant centre are not named points and planes but
  // the two rotations the four upright_links allow (link_rotations(): a five-link).
  bool link_axes = false;
  // A type turning about one chassis axis through these two pivots (a semi-trailing arm): it
  // has no steering axis (nor tie rod), and that axis is its instant axis.
  std::optional<std::pair<Point, Point>> pivot = std::nullopt;
  bool has_steering_axis() const { return !pivot; }
  bool has(Point p) const;
};

// The upright's motion as a screw: its angular velocity and the velocity of the point `origin`.
struct Twist {
  Vec3 omega, velocity, origin;
  Axis axis() const;  // the rotation axis of a twist of zero pitch (omega not zero)
};
// The rotations of the upright that keep the lengths of its four links to first order: of the
// two-dimensional set of twists the links allow, those of zero pitch, whose axes are the lines
// meeting all four links' lines (for an A-arm's two legs meeting at a ball joint: the lines
// through the joint, or in the arm's plane). `real` false when there are none (the pitches of
// the set are all of one sign): then both are the twist of least pitch. The one whose axis is
// nearer vertical first. `p` indexed by Point (a corner's hardpoints or solved points).
struct LinkRotations {
  std::array<Twist, 2> twist;
  bool real = true;
};
LinkRotations link_rotations(const SuspensionTypeInfo& type, const std::array<Vec3, kPointCount>& p);
// The steering axis, pointing up: from kingpin_low to kingpin_high, or with link_axes the
// rotation nearer vertical (a type with has_steering_axis() only).
Axis steering_axis(const SuspensionTypeInfo& type, const std::array<Vec3, kPointCount>& p);

// How the spring is driven: directly (the type's own element: a coil-over on the upright, a
// strut), or by a rod to a rocker turning about a chassis axis, the spring on the rocker.
enum class Actuation { Direct, PushRod, PullRod };
// The body a rod's outer end or a drop link's lower end is fixed to.
enum class Mount { Rocker, LowerArm, UpperArm, Upright };
struct ActuationSpec {
  Actuation type = Actuation::Direct;
  Mount rod_on = Mount::LowerArm;  // push rod: the lower arm; pull rod: the upper arm; or the upright
  bool damper = false;             // a separate damper ROCK_DmpPnt-CHAS_DmpPnt; else the spring's
  // The rocker's spring is a torsion bar on the rocker axis (twisting by the rocker angle), not
  // a coil-over ROCK_SprPnt-CHAS_SprPnt; it needs the separate damper.
  bool torsion_bar = false;
  // Direct: the spring apart from the type's element, LOWA_/UPPA_/UPRI_SprPnt to CHAS_SprPnt on
  // this body; the type's element (coil-over points, strut) is then the damper.
  std::optional<Mount> spring_on;
  bool rocker() const { return type != Actuation::Direct; }
  bool separate_damper() const { return rocker() || spring_on; }  // damper_length's own element
};
struct BarSpec {
  // UBar: a tube with an arm per side; TBar: a T shared by both sides (docs/model.md).
  enum class Type { None, UBar, TBar };
  Type type = Type::None;
  Mount on = Mount::Rocker;  // where the drop link's lower end is
  double stiffness = 0;      // N m per deg of twist; kinematics does not use it (rates do)
};
// A third (heave) spring: between the axle's two rockers, ROCK_3rdPnt left to ROCK_3rdPnt right,
// or from a T-bar's shaft to the chassis; either shortens as both wheels rise and keeps its
// length, to first order, as they roll.
enum class ThirdSpring { None, Rockers, TBar };
struct ThirdSpringSpec {
  bool present = false;
  ThirdSpring on = ThirdSpring::Rockers;
  std::optional<double> rate;  // N/mm along the spring; without it no rate channels change
  // On a T-bar: TBAR_3rdPnt on the T's shaft, CHAS_3rdPnt on the chassis (hardpoint coordinates;
  // the axle's own points, as the T is one body for both sides: not mirrored).
  std::array<Vec3, 2> tbar_points{};
  ThirdSpring kind() const { return present ? on : ThirdSpring::None; }
};
inline constexpr std::array<std::string_view, 2> kTBarThirdSpringPointNames{"TBAR_3rdPnt", "CHAS_3rdPnt"};
std::string_view actuation_name(Actuation a);  // "direct", "push_rod", "pull_rod"
std::string_view mount_name(Mount m);          // "rocker", "lower_arm", "upper_arm", "upright"
std::optional<Mount> find_mount(std::string_view name);
std::string_view bar_name(BarSpec::Type t);  // "none", "u_bar", "t_bar"
std::optional<BarSpec::Type> find_bar(std::string_view name);  // u_bar or t_bar

template <class T, std::size_t N>
struct FixedList {  // a list of at most N, without allocation
  std::array<T, N> item{};
  std::size_t count = 0;
  void push(const T& t) { item.at(count++) = t; }
  const T* begin() const { return item.data(); }
  const T* end() const { return item.data() + count; }
};

// One axle's points (its type's, its actuation's and its bar's, each with its body), its
// checks, the links to draw, and its spring and damper elements.
struct AxleLayout {
  const SuspensionTypeInfo* type = nullptr;
  ActuationSpec actuation;
  BarSpec bar;
  ThirdSpring third_spring = ThirdSpring::None;  // Rockers: ROCK_3rdPnt on each rocker (ThirdSpringSpec)
  FixedList<TypePoint, kPointCount> points;
  FixedList<std::pair<Point, Point>, 32> distinct;
  FixedList<OffAxis, 8> off_axis;
  FixedList<std::pair<Point, Point>, 32> links;
  // (moving end, chassis end); with a torsion bar the spring has no ends: both are the damper's.
  std::pair<Point, Point> spring, damper;
  bool coil_spring() const { return !actuation.torsion_bar; }  // the spring has ends (coilover_length)
  bool has(Point p) const;
  const TypePoint& point(Point p) const;  // its entry (p must be one of the axle's points)
  int body(Point p) const;  // the body carrying p
  std::string_view name(Point p) const;  // as its template names it (p must be one of the axle's points)
  std::optional<Point> find(std::string_view name) const;  // nullopt: no point of this axle
  std::string point_names() const;  // "CHAS_LowFor, ..."
  std::string what() const;  // "double_wishbone suspension with a push_rod", for messages
};
// Empty if the actuation and bar fit the type, else why not (a pull rod without an upper arm,
// a bar on a rocker the axle does not have, ...), listing what exists.
std::string layout_problem(SuspensionType t, const ActuationSpec& a, const BarSpec& b, ThirdSpring third = ThirdSpring::None);
AxleLayout axle_layout(SuspensionType t, const ActuationSpec& a = {}, const BarSpec& b = {}, ThirdSpring third = ThirdSpring::None);
// The point on `m` that a rod (rod = true) or drop link ends at: LOWA_RodPnt, ROCK_BarPnt, ...
const TypePoint& mount_point(Mount m, bool rod);
const TypePoint& spring_point(Mount m);  // a spring's moving end on `m`: ROCK_SprPnt, LOWA_SprPnt, ...

// Every point some template declares, each name once: a column's name read without its model
// (find_column) finds its point here.
std::span<const TypePoint> template_points();

// Each type's table; a type with its own file defines it there (five_link.cpp, ...).
extern const SuspensionTypeInfo kFiveLinkType, kSemiTrailingArmType;
const SuspensionTypeInfo& suspension_type(SuspensionType t);
std::span<const SuspensionTypeInfo* const> suspension_types();  // by SuspensionType
// nullptr for an unknown name.
const SuspensionTypeInfo* find_suspension_type(std::string_view name);
std::string suspension_type_names();  // "double_wishbone, macpherson"

}  // namespace hardpoint
