#include "kinematics/model.hpp"

#include "kinematics/solid_axle.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fmt/format.h>
#include <tuple>

namespace hardpoint {

namespace {
// mm: points closer than this coincide, a point this near an axis lies on it (relative to the
// axis length squared for a cross product with it), a vector this short has no direction.
constexpr double kDegenerate = 1e-6;
// mm: static contact patches this close in height are on one ground plane.
constexpr double kSameHeight = 1e-9;
}  // namespace

Hardpoints mirror(const Hardpoints& h) {
  Hardpoints m;
  for (const auto& [name, p] : h) m.emplace(name, mirror(p));
  return m;
}

Hardpoints AxleSpec::hardpoints(Side s) const {
  if (s == Side::Left) return left;
  return right ? *right : mirror(left);
}
const WheelSpec& AxleSpec::wheel(Side s) const {
  return s == Side::Right && wheel_right ? *wheel_right : wheel_left;
}

namespace {

std::string where(Corner c) {
  return fmt::format("{} axle, {} side", axle_name(axle_of(c)),
                     side_of(c) == Side::Left ? "left" : "right");
}

// mm: the least distance between the farthest two hardpoints of a corner (a wheel's linkage
// spans its upright, some 150 mm on the smallest cars).
constexpr double kLeastCornerSpan = 50;

void require(bool ok, Corner c, std::string_view what) {
  if (!ok) throw ModelError(fmt::format("{}: {}", where(c), what));
}

// A type whose steering axis is the rotation its four links allow (a five-link) must allow two
// and its tie rod must hold the steering one.
void check_link_axes(const SuspensionTypeInfo& type, const CornerPoints& h, Corner c) {
  const LinkRotations r = link_rotations(type, h);
  require(r.real, c,
          "the four links (CHAS_LowFor-UPRI_LowFor, CHAS_LowAft-UPRI_LowAft, CHAS_UppFor-UPRI_UppFor, "
          "CHAS_UppAft-UPRI_UppAft) allow no pure rotation of the upright (no two lines meet all four): it has no "
          "steering axis");
  const Twist& steer = r.twist[0];
  const Vec3 tie = at(h, Point::UPRI_TiePnt) - at(h, Point::CHAS_TiePnt);
  const Vec3 moved = steer.velocity + steer.omega.cross(at(h, Point::UPRI_TiePnt) - steer.origin);
  require(std::abs(tie.normalized().dot(moved)) > kDegenerate * steer.omega.norm() * tie.norm(), c,
          "the tie rod's line (CHAS_TiePnt-UPRI_TiePnt) meets the steering axis the four links allow: it cannot hold "
          "the upright's steering rotation");
}

// The side's hardpoints by the layout's names, the ground at z = 0. Each of the layout's points
// must be given; others are not read (a model file refuses them, io/model_file.cpp).
CornerPoints corner_points(const AxleSpec& axle, Side side, const AxleLayout& layout, double ground_z, Corner c) {
  const Hardpoints given = axle.hardpoints(side);
  CornerPoints h;
  for (const TypePoint& t : layout.points) {
    const auto p = given.find(t.name);
    if (p == given.end())  // the message only then: it lists every point
      require(false, c,
              fmt::format("a {} has {}, which is not given (its points: {})", layout.what(), t.name, layout.point_names()));
    at(h, t.point) = p->second - Vec3(0, 0, ground_z);
  }
  return h;
}

// The bodies turned about a chassis axis that the axle's points need, in solving order: the
// A-arms (each follows its ball joint), the rocker (its rod's length), the bar arm (its drop
// link's length; the bar axis runs through both sides' CHAS_BarPnt, `other_bar` the other's).
void add_stages(CornerModel& m, const Vec3& other_bar) {
  using P = Point;
  auto uses = [&](int body) {
    for (const TypePoint& t : m.layout.points)
      if (t.body == body) return true;
    return false;
  };
  auto link = [&](int body, const Vec3& pivot, const Vec3& axis, P own, P driver) {
    m.stage[m.stages++] = {Stage::Kind::Link, body, pivot, axis, m[own], m.body_point(driver), (m[own] - m[driver]).norm()};
  };
  for (auto [body, a, b, ball] : {std::tuple{kLowerArm, P::CHAS_LowFor, P::CHAS_LowAft, P::UPRI_LowPnt},
                                  {kUpperArm, P::CHAS_UppFor, P::CHAS_UppAft, P::UPRI_UppPnt}})
    if (uses(body))
      m.stage[m.stages++] = {Stage::Kind::Follow, body, m[a], (m[b] - m[a]).normalized(), m[ball], m.body_point(ball), 0};
  if (uses(kRocker))
    link(kRocker, m[P::CHAS_RocAx1], (m[P::CHAS_RocAx2] - m[P::CHAS_RocAx1]).normalized(), P::ROCK_RodPnt,
         mount_point(m.layout.actuation.rod_on, true).point);
  if (uses(kBarArm)) {
    const Vec3 axis = m.side * (m[P::CHAS_BarPnt] - other_bar);
    require(axis.norm() > kDegenerate, m.corner,
            "the left and right CHAS_BarPnt coincide; the anti-roll bar's axis runs through them");
    require(axis.normalized().cross(m[P::BARA_LnkPnt] - m[P::CHAS_BarPnt]).norm() > kDegenerate, m.corner,
            "BARA_LnkPnt lies on the anti-roll bar's axis (through both CHAS_BarPnt): the bar arm has no lever");
    link(kBarArm, m[P::CHAS_BarPnt], axis.normalized(), P::BARA_LnkPnt, mount_point(m.layout.bar.on, false).point);
  }
}

}  // namespace

WheelPlacement place_wheel(const WheelSpec& w, Side side, std::string_view where) {
  const auto require = [&](bool ok, std::string_view what) {
    if (!ok) throw ModelError(fmt::format("{}: {}", where, what));
  };
  require(w.tire_diameter > 0, "wheel.tire_diameter must be positive");
  require(w.rim_diameter > 0 && w.rim_diameter < w.tire_diameter,
          "wheel.rim_diameter must be positive and smaller than tire_diameter");
  require(w.tire_width > 0, "wheel.tire_width must be positive");
  require(w.half_track + w.lateral_offset > 0, "wheel.half_track must be positive");
  require(std::abs(w.static_camber) < 45 && std::abs(w.static_toe) < 45,
          "wheel.static_camber and static_toe must be within +-45 deg");
  // Spin axis from static camber (top out, +) and toe (toe-in, +), mirrored by the side sign;
  // the wheel centre sits one tyre radius above the contact patch inside the wheel plane.
  const double s = side_sign(side);
  const double cam = rad(w.static_camber), toe = rad(w.static_toe);
  WheelPlacement p;
  p.spin_axis = Vec3(std::sin(toe) * std::cos(cam), s * std::cos(toe) * std::cos(cam), -std::sin(cam));
  const Vec3 heading(std::cos(toe), -s * std::sin(toe), 0);
  const Vec3 up = s * heading.cross(p.spin_axis);
  p.radius = w.tire_diameter / 2;
  const Vec3 contact(w.longitudinal_offset, s * (w.half_track + w.lateral_offset), 0);
  p.centre = contact + p.radius * up;
  return p;
}

namespace {

CornerModel build_corner(const ModelSpec& spec, Corner c, double ground_z) {
  const AxleSpec& axle = spec.axle(axle_of(c));
  const Side side = side_of(c);
  const double s = side_sign(side);
  const SuspensionTypeInfo& type = suspension_type(axle.type);
  const std::string problem = layout_problem(axle.type, axle.actuation, axle.bar, axle.third_spring.kind());
  require(problem.empty(), c, problem);
  const AxleLayout layout = axle.layout();
  const CornerPoints h = corner_points(axle, side, layout, ground_z, c);
  const WheelSpec& w = axle.wheel(side);

  for (auto [a, b] : layout.distinct)
    require((at(h, a) - at(h, b)).norm() > kDegenerate, c,
            fmt::format("{} and {} coincide; they must be distinct points", layout.name(a), layout.name(b)));
  for (const OffAxis& o : layout.off_axis) {
    const Vec3 axis = at(h, o.b) - at(h, o.a);
    require(axis.cross(at(h, o.point) - at(h, o.a)).norm() > kDegenerate * axis.squaredNorm(), c, o.what);
  }
  // Caster, KPI, scrub radius, trail and spindle length are measured against the vertical,
  // where the steering axis meets the ground and the wheel centre's height.
  if (type.link_axes) check_link_axes(type, h, c);
  const Vec3 kingpin = type.has_steering_axis() ? steering_axis(type, h).direction : Vec3::UnitZ();
  require(kingpin.z() > kDegenerate, c,
          type.link_axes
              ? std::string("the steering axis (the rotation the four links allow nearer vertical) is horizontal: its caster "
                            "and KPI would be 90 deg and its scrub radius, trail and spindle length undefined")
              : fmt::format("{} is not above {}: the steering axis {}-{} must rise from its lower to its upper "
                            "point (horizontal, its caster and KPI would be 90 deg and its scrub radius, trail and "
                            "spindle length undefined)",
                            layout.name(type.kingpin_high), layout.name(type.kingpin_low), layout.name(type.kingpin_low),
                            layout.name(type.kingpin_high)));
  const WheelPlacement wheel = place_wheel(w, side, where(c));

  CornerModel m;
  m.corner = c;
  m.side = s;
  m.type = &type;
  m.layout = layout;
  m.point = h;

  m.spin_axis = wheel.spin_axis;
  m.wheel_radius = wheel.radius;
  m.wheel_centre = wheel.centre;
  if (const auto& pivot = type.pivot) {
    // Turning about the pivot axis must move the contact patch up or down.
    const Vec3 contact(w.longitudinal_offset, s * (w.half_track + w.lateral_offset), 0);
    const Vec3 a = (at(h, pivot->second) - at(h, pivot->first)).normalized(), r = contact - at(h, pivot->first);
    require(std::abs(a.cross(r).z()) > kDegenerate * r.norm(), c,
            fmt::format("the arm's pivot axis {}-{} cannot lift the wheel: turning about it moves the contact patch "
                        "only sideways (the axis is vertical, or points at the contact patch)",
                        layout.name(pivot->first), layout.name(pivot->second)));
  }
  m.tire_width = w.tire_width;
  m.rim_diameter = w.rim_diameter;
  // No car has a suspension point farther from its wheel (a file in mm read as metres puts them
  // 1000 times out), nor a corner whose points all lie within a few mm (a file in metres read
  // as mm: the whole linkage in 2 mm).
  double span = 0;
  std::pair<const TypePoint*, const TypePoint*> widest{layout.points.begin(), layout.points.begin()};
  for (auto t = layout.points.begin(); t != layout.points.end(); ++t) {
    if (const double d = (at(h, t->point) - m.wheel_centre).norm(); !(d <= kPointReach.hi))
      require(false, c, fmt::format("{}: expected {:g} to {:g} {}, got {:.6g}", t->name, kPointReach.lo,
                                    kPointReach.hi, kPointReach.unit, d));
    for (auto u = std::next(t); u != layout.points.end(); ++u)  // each pair once
      if (const double d = (at(h, t->point) - at(h, u->point)).norm(); d > span) span = d, widest = {t, u};
  }
  require(span >= kLeastCornerSpan, c,
          fmt::format("the hardpoints span {:.6g} mm ({} to {}), expected at least {:g} mm: a file in metres read as mm?",
                      span, widest.first->name, widest.second->name, kLeastCornerSpan));
  const Side other = side == Side::Left ? Side::Right : Side::Left;
  add_stages(m, at(corner_points(axle, other, layout, ground_z, corner_of(axle_of(c), other)), Point::CHAS_BarPnt));
  return m;
}

// The axle's T-bar from its two corners, which must share its pivot axis and junction.
TBar make_tbar(const CornerModel& l, const CornerModel& r, Mount on) {
  using P = Point;
  const Axle a = axle_of(l.corner);
  for (P p : {P::CHAS_TbrPiv, P::TBAR_Junc})
    if ((l[p] - r[p]).norm() > kDegenerate)
      throw ModelError(fmt::format(
          "{} axle: the T-bar is one body for both sides, so the left and right {} must be one point "
          "(left y {}, right y {}); with mirrored hardpoints put it on the centre plane y = 0",
          axle_name(a), l.layout.name(p), l[p].y(), r[p].y()));
  TBar t;
  t.pivot = l[P::CHAS_TbrPiv];
  t.axis = (l[P::CHAS_TbrAxs] - t.pivot).normalized();
  if (t.axis.cross(r[P::CHAS_TbrAxs] - t.pivot).norm() > kDegenerate)
    throw ModelError(fmt::format(
        "{} axle: the right CHAS_TbrAxs is off the left's T-bar pivot axis (CHAS_TbrPiv-CHAS_TbrAxs): both "
        "sides must give one axis; with mirrored hardpoints it must be lateral (along y) or in the centre plane",
        axle_name(a)));
  t.junction = l[P::TBAR_Junc];
  t.shaft = (t.junction - t.pivot).normalized();
  t.lower = mount_point(on, false).point;
  for (const CornerModel* m : {&l, &r}) {
    const std::size_t i = std::size_t(side_of(m->corner));
    t.end[i] = (*m)[P::TBAR_LnkPnt];
    t.length[i] = (t.end[i] - (*m)[t.lower]).norm();
  }
  return t;
}

// The tie rod (its chassis end on the rack, if any), which every type but one turning about a
// pivot axis has, and the tyre on the ground, which every type has.
void add_tie_rod_and_ground(const CornerModel& m, Linkage& l) {
  if (!m.type->pivot) {
    Constraint tie = distance(m.body_point(Point::UPRI_TiePnt), m.body_point(Point::CHAS_TiePnt));
    tie.steered = m.rack_direction != Vec3::Zero() || m.pitman;
    l.add(tie);
  }
  Constraint ground{Constraint::Kind::Ground, {0, m.wheel_centre}, {}};
  ground.length = m.wheel_radius;
  ground.direction = m.spin_axis;
  l.add(ground);
}

// Body 0, the upright, is turned about the wheel centre, held by the type's links (a
// MacPherson's strut too) and the tie rod, or by its pivot axis (a semi-trailing arm).
Linkage type_linkage(const CornerModel& m) {
  Linkage l;
  l.bodies = 1;
  l.reference[0] = m.wheel_centre;
  for (const TypeLink& link : m.type->upright_links)
    l.add(distance(m.body_point(link.upright), m.body_point(link.chassis)));
  // The top mount on the strut's axis, which the upright carries (the strut tube is rigid with it).
  if (m.type->type == SuspensionType::MacPherson)
    l.add(point_on_line(m.body_point(Point::CHAS_StrPnt), m.body_point(Point::UPRI_StrPnt),
                        m[Point::CHAS_StrPnt] - m[Point::UPRI_StrPnt]));
  if (const auto& pivot = m.type->pivot)
    for (const Constraint& c : rotation_about_axis(kUpright, m[pivot->first], m[pivot->second])) l.add(c);
  add_tie_rod_and_ground(m, l);
  return l;
}

// The sign of the steering gear's output that turns the left wheel left, its tie rod's chassis end
// moving at `rate` per unit of it (0: the end moves across the tie rod). Which way that is depends
// on whether the steering arm points forward or rearward: a yaw rotation about the kingpin by +d
// moves UPRI_TiePnt by d * k x arm, and the tie rod (length kept) then needs the gear's output of
// the same sign as (t.(k x arm)) / (t.rate), t the tie-rod vector.
double left_turn_sign(const CornerModel& l, const Vec3& rate) {
  const auto [low, k] = steering_axis(*l.type, l.point);
  const Vec3 arm = l[Point::UPRI_TiePnt] - low;
  const Vec3 t = l[Point::UPRI_TiePnt] - l[Point::CHAS_TiePnt];
  if (!(std::abs(t.dot(rate)) > kDegenerate * t.norm() * rate.norm())) return 0;
  return (t.dot(k.cross(arm)) / t.dot(rate)) > 0 ? 1.0 : -1.0;
}

// The axle's Pitman arm and idler arm, checked (each failure names the axle and the points).
PitmanArm pitman_arm(const PitmanPoints& given, double ground_z, Axle a) {
  using P = PitmanPoint;
  PitmanArm p;
  p.point = given;
  for (Vec3& x : p.point) x.z() -= ground_z;
  auto fail = [&](const std::string& what) {
    throw ModelError(fmt::format("{} axle: steering (pitman_arm): {}", axle_name(a), what));
  };
  auto name = [](P x) { return pitman_point_name(x); };
  for (auto [x, y] : {std::pair{P::CHAS_PitAx1, P::CHAS_PitAx2}, {P::CHAS_IdlAx1, P::CHAS_IdlAx2}, {P::PITM_LnkPnt, P::IDLR_LnkPnt}})
    if (!((p[x] - p[y]).norm() > kDegenerate)) fail(fmt::format("{} and {} coincide; they must be distinct points", name(x), name(y)));
  p.pitman_axis = (p[P::CHAS_PitAx2] - p[P::CHAS_PitAx1]).normalized();
  p.idler_axis = (p[P::CHAS_IdlAx2] - p[P::CHAS_IdlAx1]).normalized();
  for (auto [end, pivot, axis, arm] : {std::tuple{P::PITM_LnkPnt, P::CHAS_PitAx1, p.pitman_axis, "Pitman arm"},
                                       {P::IDLR_LnkPnt, P::CHAS_IdlAx1, p.idler_axis, "idler arm"}})
    if (!(axis.cross(p[end] - p[pivot]).norm() > kDegenerate))
      fail(fmt::format("{} lies on the {}'s axis ({}-{}): the arm has no lever", name(end), arm, name(pivot),
                       name(P(int(pivot) + 1))));
  const Vec3 link = p[P::IDLR_LnkPnt] - p[P::PITM_LnkPnt];
  p.link_length = link.norm();
  const Vec3 pin = p.pitman_axis.cross(link.normalized());
  if (!(pin.norm() > kDegenerate))
    fail("the steering link PITM_LnkPnt-IDLR_LnkPnt runs along the Pitman arm's axis: its universal joint cannot hold it");
  p.link_pin = pin.normalized();
  const Vec3 swing = p.idler_axis.cross(p[P::IDLR_LnkPnt] - p[P::CHAS_IdlAx1]);
  if (!(std::abs(link.normalized().dot(swing.normalized())) > kDegenerate))
    fail("the idler arm (CHAS_IdlAx1-IDLR_LnkPnt) swings across the steering link PITM_LnkPnt-IDLR_LnkPnt, not along it: "
         "the linkage is at a dead point");
  return p;
}

}  // namespace

void steer(const CornerModel& m, double steer, CornerInput& in) {
  in.rack = m.rack_per_steer_deg * steer;
  if (!m.pitman) {
    in.tie = in.rack * m.rack_direction;
    in.tie_rate = m.rack_direction;
    return;
  }
  const std::optional<SteeringLink> link = solve_pitman_arm(*m.pitman, rad(in.rack), &in.steering_misfit);
  if (!link) {
    in.tie = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  in.tie = link->moved(m[Point::CHAS_TiePnt]);
  in.tie_rate = rad(1) * link->rate(m[Point::CHAS_TiePnt]);
}

Model build_model(const ModelSpec& given) {
  // The corners' model without its solid axles (solved apart), which need the other axle.
  ModelSpec spec = given;
  for (Axle a : kAxles)
    if (given.has(a) && given.axle(a).solid_axle) {
      spec.present[int(a)] = false;
      const Axle other = a == Axle::Front ? Axle::Rear : Axle::Front;
      if (!given.has(other) || given.axle(other).solid_axle)
        throw ModelError(fmt::format("{} axle: a solid axle needs the other axle to have corners (double_wishbone, "
                                     "macpherson or five_link): a model of solid axles alone is not supported yet",
                                     axle_name(a)));
      if (!(spec.vehicle.wheelbase > 0))
        spec.vehicle.wheelbase = std::abs(given.axle(other).wheel(Side::Left).longitudinal_offset -
                                          given.axle(a).solid_axle->wheel.longitudinal_offset);
    }
  const VehicleSpec& v = spec.vehicle;
  // The range a physical car can have: a value outside it is a unit or typing mistake (a
  // cg_height of 1e-300 mm gave an anti-dive of 4.9e302 %), refused however the model was made.
  const auto physical = [](double value, PhysicalRange r, const std::string& what) {
    if (!(value >= r.lo && value <= r.hi))
      throw ModelError(fmt::format("{}: expected {:g} to {:g} {}, got {:g}", what, r.lo, r.hi, r.unit, value));
  };
  physical(v.mass, kMassRange, "vehicle.mass");
  physical(v.cg_height, kCgHeightRange, "vehicle.cg_height");
  for (auto [value, name] : {std::pair{v.front_mass_fraction, "front_mass_fraction"},
                             {v.brake_front_fraction, "brake_front_fraction"},
                             {v.drive_front_fraction, "drive_front_fraction"}})
    if (!(value >= 0 && value <= 1))
      throw ModelError(fmt::format("vehicle.{} must be between 0 and 1, got {}", name, value));

  if (!spec.has(Axle::Front) && !spec.has(Axle::Rear)) throw ModelError("the model has no axle");
  if ((!spec.has(Axle::Front) || !spec.has(Axle::Rear)) && !(v.wheelbase > 0))
    throw ModelError("vehicle.wheelbase must be positive (mm) for a model with one axle");
  // One ground plane for the whole car: every static contact patch at the same height.
  const Axle first = spec.has(Axle::Front) ? Axle::Front : Axle::Rear;
  const double ground_z = spec.axle(first).wheel(Side::Left).vertical_offset;
  for (Corner c : kCorners)
    if (spec.has(axle_of(c)) && std::abs(spec.axle(axle_of(c)).wheel(side_of(c)).vertical_offset - ground_z) > kSameHeight)
      throw ModelError(fmt::format(
          "{}: wheel.vertical_offset differs from the {} left's ({} mm); all static contact "
          "patches must lie on one ground plane",
          where(c), axle_name(first), ground_z));

  Model model;
  model.spec = spec;
  for (Axle a : kAxles)
    if (given.has(a) && given.axle(a).solid_axle) {
      const SolidAxleSpec& s = *given.axle(a).solid_axle;
      if (std::abs(s.wheel.vertical_offset - ground_z) > kSameHeight)
        throw ModelError(fmt::format("{} axle: wheel.vertical_offset differs from the {} left's ({} mm); all static "
                                     "contact patches must lie on one ground plane",
                                     axle_name(a), axle_name(first), ground_z));
      model.solid_axles[int(a)] = std::make_shared<const SolidAxleModel>(build_solid_axle(s, a));
    }
  for (Corner c : kCorners)
    if (spec.has(axle_of(c))) model.corners[std::size_t(c)] = build_corner(spec, c, ground_z);

  for (Axle a : kAxles) {
    const SteeringSpec& st = spec.axle(a).steering;
    if (!model.has_steering(a)) continue;
    CornerModel& l = model.corners[int(corner_of(a, Side::Left))];
    CornerModel& r = model.corners[int(corner_of(a, Side::Right))];
    if (!l.type->has_steering_axis())
      throw ModelError(fmt::format("{} axle: steering.type: {}: a {} has no tie rod and does not steer (expected fixed)",
                                   axle_name(a), model.has_pitman_arm(a) ? "pitman_arm" : "rack", l.type->name));
    if (model.has_pitman_arm(a)) {
      physical(st.box_ratio, kBoxRatioRange, fmt::format("{} axle: steering.box_ratio", axle_name(a)));
      const PitmanArm arm = pitman_arm(st.points, ground_z, a);
      const Vec3 v = solve_pitman_arm(arm, 0)->rate(l[Point::CHAS_TiePnt]);
      const double sign = left_turn_sign(l, v);
      if (sign == 0)
        throw ModelError(fmt::format("{} axle: steering: the Pitman arm's turn moves the left CHAS_TiePnt across its tie "
                                     "rod (CHAS_TiePnt-UPRI_TiePnt), not along it: the linkage cannot steer the wheel",
                                     axle_name(a)));
      for (CornerModel* cm : {&l, &r}) {
        cm->pitman = arm;
        cm->rack_per_steer_deg = sign / st.box_ratio;
      }
      continue;
    }
    const Vec3 rack = l[Point::CHAS_TiePnt] - r[Point::CHAS_TiePnt];
    if (rack.norm() < kDegenerate)
      throw ModelError(fmt::format(
          "{} axle: the left and right CHAS_TiePnt coincide; the rack axis runs through them",
          axle_name(a)));
    physical(st.c_factor, kCFactorRange, fmt::format("{} axle: steering.c_factor", axle_name(a)));
    const Vec3 dir = rack.normalized();
    const double sign = left_turn_sign(l, dir) > 0 ? 1.0 : -1.0;
    for (CornerModel* cm : {&l, &r}) {
      cm->rack_direction = dir;
      cm->rack_per_steer_deg = sign * st.c_factor / 360.0;
    }
  }
  for (CornerModel& m : model.corners)
    if (m.type) m.linkage = type_linkage(m);
  for (Axle a : kAxles)
    if (spec.has(a) && spec.axle(a).third_spring.kind() == ThirdSpring::TBar)
      for (std::size_t i = 0; i < 2; ++i)
        (model.tbar_third_spring[int(a)][i] = spec.axle(a).third_spring.tbar_points[i]).z() -= ground_z;
  for (Axle a : kAxles)
    if (spec.has(a) && spec.axle(a).third_spring.present && !(model.third_spring_length(a) > kDegenerate))
      throw ModelError(spec.axle(a).third_spring.on == ThirdSpring::TBar
                           ? fmt::format("{} axle: TBAR_3rdPnt and CHAS_3rdPnt coincide; the third spring runs between them",
                                         axle_name(a))
                           : fmt::format("{} axle: the left and right ROCK_3rdPnt coincide; the third spring runs between them "
                                         "(with mirrored hardpoints ROCK_3rdPnt must be off the centre plane y = 0)",
                                         axle_name(a)));
  for (Axle a : kAxles)
    if (spec.has(a) && spec.axle(a).bar.type == BarSpec::Type::TBar)
      model.tbars[int(a)] = make_tbar(model.corner(corner_of(a, Side::Left)), model.corner(corner_of(a, Side::Right)),
                                      spec.axle(a).bar.on);
  for (Axle a : kAxles)
    if (const TBar* t = model.tbar(a); t && spec.axle(a).third_spring.kind() == ThirdSpring::TBar &&
                                       !(t->axis.cross(model.tbar_third_spring[int(a)][0] - t->pivot).norm() > kDegenerate))
      throw ModelError(fmt::format("{} axle: TBAR_3rdPnt lies on the T-bar's pivot axis (CHAS_TbrPiv-CHAS_TbrAxs): the T's "
                                   "heave does not move it", axle_name(a)));
  return model;
}

double Model::track(Axle a) const {
  return spec.axle(a).wheel(Side::Left).half_track + spec.axle(a).wheel(Side::Left).lateral_offset +
         spec.axle(a).wheel(Side::Right).half_track + spec.axle(a).wheel(Side::Right).lateral_offset;
}

double Model::third_spring_length(Axle a) const {
  if (spec.axle(a).third_spring.on == ThirdSpring::TBar) return (tbar_third_spring[int(a)][0] - tbar_third_spring[int(a)][1]).norm();
  return (corner(corner_of(a, Side::Left))[Point::ROCK_3rdPnt] - corner(corner_of(a, Side::Right))[Point::ROCK_3rdPnt]).norm();
}

double Model::wheelbase() const {
  if (!has(Axle::Front) || !has(Axle::Rear)) return spec.vehicle.wheelbase;
  auto x = [&](Axle a, Side s) { return spec.axle(a).wheel(s).longitudinal_offset; };
  return 0.5 * (x(Axle::Front, Side::Left) - x(Axle::Rear, Side::Left) +
                x(Axle::Front, Side::Right) - x(Axle::Rear, Side::Right));
}

Vec3 Model::cg() const {
  auto x_of = [&](Axle a) {
    return 0.5 * (spec.axle(a).wheel(Side::Left).longitudinal_offset +
                  spec.axle(a).wheel(Side::Right).longitudinal_offset);
  };
  // A missing axle sits one wheelbase behind (or ahead of) the other.
  auto x = [&](Axle a) {
    if (!has(a)) return a == Axle::Rear ? x_of(Axle::Front) - wheelbase() : x_of(Axle::Rear) + wheelbase();
    return x_of(a);
  };
  const double f = spec.vehicle.front_mass_fraction;
  return {f * x(Axle::Front) + (1 - f) * x(Axle::Rear), 0, spec.vehicle.cg_height};
}

}  // namespace hardpoint
