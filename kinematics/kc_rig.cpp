#include "kinematics/kc_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

namespace hardpoint {

namespace {

constexpr std::array<std::string_view, 8> kNames{"bump",    "roll",     "lateral_in_phase", "lateral_opposed",
                                                 "braking", "traction", "aligning",         "steering"};
constexpr std::array<std::string_view, 8> kInputs{"pad_travel_mm", "roll_deg", "fy_N",        "fy_left_N",
                                                  "fx_contact_N",  "fx_centre_N", "mz_Nm",    "steer_deg"};

// An axle's anti-roll bar settles when a U-bar's arms turn less than the first (rad), a
// T-bar's drop links' lower ends (and a third spring's ends) move less than the second (mm),
// between passes.
constexpr double kBarSettled = 1e-13, kTBarSettled = 1e-11;
constexpr int kBarPasses = 30;

// The range and step of an event's input.
std::pair<double, double> range_of(const KcOptions& o, KcEvent e) {
  switch (e) {
    case KcEvent::Bump: return {o.bump, o.bump_step};
    case KcEvent::Roll: return {o.roll, o.roll_step};
    case KcEvent::LateralInPhase:
    case KcEvent::LateralOpposed: return {o.lateral, o.lateral_step};
    case KcEvent::Braking:
    case KcEvent::Traction: return {o.longitudinal, o.longitudinal_step};
    case KcEvent::Aligning: return {o.aligning, o.aligning_step};
    case KcEvent::Steering: return {o.steer, o.steer_step};
  }
  return {0, 1};
}

// The pads and loads of event e at input v on corner c (the body clamped at the design height).
std::pair<CornerInput, WheelLoad> step_of(const Model& model, KcEvent e, double v, Corner c) {
  const CornerModel& m = model.corner(c);
  CornerInput in;
  WheelLoad load;
  switch (e) {
    // Roll right side down: the right pads rise, the left ones drop, by half the track's tan.
    case KcEvent::Bump: in.ground_offset = v; break;
    case KcEvent::Roll: in.ground_offset = -m.side * 0.5 * model.track(axle_of(c)) * std::tan(rad(v)); break;
    case KcEvent::LateralInPhase: load.force.y() = v; break;
    case KcEvent::LateralOpposed: load.force.y() = m.side * v; break;  // both outward for v > 0
    case KcEvent::Braking: load.force.x() = v; break;
    case KcEvent::Traction: load.centre_force.x() = v; break;
    case KcEvent::Aligning: load.moment.z() = v; break;
    case KcEvent::Steering: steer(m, v, in); break;
  }
  return {in, load};
}

// An axle's two corners walking through an event, each from its last step.
struct AxleWalk {
  std::array<Pose, 2> pose;
  std::array<SolveReport, 2> report;
};

}  // namespace

std::string_view kc_event_name(KcEvent e) { return kNames[std::size_t(e)]; }

KcEvent kc_event_of(ChannelId g) {
  using I = ChannelId;
  switch (g) {
    case I::kc_bump_steer: case I::kc_bump_camber: case I::kc_wheel_rate: case I::kc_ride_rate: return KcEvent::Bump;
    case I::kc_roll_steer: case I::kc_roll_camber: case I::kc_roll_stiffness: return KcEvent::Roll;
    case I::kc_lateral_steer: case I::kc_lateral_camber: case I::kc_lateral_stiffness: return KcEvent::LateralInPhase;
    case I::kc_opposed_lateral_steer: case I::kc_opposed_lateral_camber: case I::kc_opposed_lateral_stiffness:
      return KcEvent::LateralOpposed;
    case I::kc_braking_steer: case I::kc_braking_recession: return KcEvent::Braking;
    case I::kc_traction_steer: case I::kc_traction_recession: return KcEvent::Traction;
    case I::kc_aligning_steer: return KcEvent::Aligning;
    case I::kc_steering_ratio: return KcEvent::Steering;
    default: throw std::logic_error(fmt::format("kc_event_of: {} is not a K&C gradient", channel_info(g).name));
  }
}

KcOptions KcOptions::summary_only() const {
  KcOptions o = *this;
  o.bump = bump_step, o.roll = roll_step, o.lateral = lateral_step, o.longitudinal = longitudinal_step;
  o.aligning = aligning_step, o.steer = steer_step;
  return o;
}

double KcResult::value(const Column& c) const {
  for (const KcGradient& g : summary)
    if (g.channel == c.channel) return g.value[c.info().scope == Scope::Axle ? std::size_t(c.axle) : std::size_t(c.corner)];
  throw std::logic_error(fmt::format("KcResult::value: {} was not computed", c.info().name));
}
std::string_view kc_event_input(KcEvent e) { return kInputs[std::size_t(e)]; }

std::string KcFailure::message() const {
  return fmt::format("{} {} {:g}: corner {}: {}", kc_event_name(event), kc_event_input(event), input,
                     corner_name(corner), problem);
}

void KcOptions::validate() const {
  for (KcEvent e : kKcEvents) {
    const auto [range, step] = range_of(*this, e);
    if (!(range > 0 && std::isfinite(range)) || !(step > 0 && step <= range))
      throw std::invalid_argument(fmt::format("KcOptions: the {} event needs a positive range and a step within it",
                                              kc_event_name(e)));
    if (range / step > 1000) throw std::invalid_argument(fmt::format("KcOptions: the {} event has more than 1000 steps", kc_event_name(e)));
  }
  if (!(roll < 45)) throw std::invalid_argument("KcOptions.roll must be below 45 deg");
  if (std::find(events.begin(), events.end(), true) == events.end())
    throw std::invalid_argument("KcOptions.events: no event to run");
  compliant.validate();
}

KcResult kc_rig(const Model& model, const KcOptions& opt) {
  opt.validate();
  KcResult out;
  std::array<CornerCompliance, 4> compliance;
  for (Corner c : kCorners)
    if (model.has(axle_of(c))) compliance[std::size_t(c)] = corner_compliance(model, c);
  const std::size_t arm = std::size_t(kBarArm - kMaxBodies);

  for (KcEvent e : kKcEvents) {
    const auto [range, step] = range_of(opt, e);
    const int n = int(std::floor(range / step + 1e-9));
    KcCurve curve;
    curve.event = e;
    if (!opt.events[std::size_t(e)]) {
      out.curves.push_back(std::move(curve));
      continue;
    }
    for (int i = -n; i <= n; ++i) curve.input.push_back(i * step);
    for (Corner c : kCorners)
      if (model.has(axle_of(c))) curve.corner[std::size_t(c)].resize(curve.input.size());
    for (Axle a : kAxles) {
      if (!model.has(a)) continue;
      const std::array<Corner, 2> corners{corner_of(a, Side::Left), corner_of(a, Side::Right)};
      AxleWalk rest;
      for (int s = 0; s < 2; ++s) rest.report[s] = solve_corner(model.corner(corners[s]), {}, rest.pose[s]);
      // Outward from the design position both ways, each step from the last.
      for (int direction : {1, -1}) {
        AxleWalk walk = rest;
        for (int i = direction > 0 ? n : n - 1; i >= 0 && i <= 2 * n; i += direction) {
          const double v = curve.input[std::size_t(i)];
          std::array<std::pair<CornerInput, WheelLoad>, 2> at;
          for (int s = 0; s < 2; ++s) {
            const CornerModel& m = model.corner(corners[s]);
            at[s] = step_of(model, e, v, corners[s]);
            walk.report[s] = solve_corner(m, at[s].first, walk.pose[s], {}, &walk.report[s]);
            if (!walk.report[s].ok()) {
              out.failure = KcFailure{e, v, corners[s], walk.report[s].status, std::string(describe(walk.report[s].status))};
              return out;
            }
          }
          // The compliant corners; the anti-roll bar couples them through its twist and a third
          // spring through its length, each solved with the other's end held until neither moves.
          std::array<Pose, 2> pose = walk.pose;
          std::array<CompliantSolve, 2> solved;
          for (int pass = 0; pass < kBarPasses; ++pass) {
            double moved = 0;  // the bar ends' largest move, over its settled bound
            for (int s = 0; s < 2; ++s) {
              const CornerCompliance& k = compliance[std::size_t(corners[s])];
              Pose p = walk.pose[s];
              solved[s] = solve_compliant(model.corner(corners[s]), k, at[s].first, BodyPose{}, at[s].second,
                                          &pose[1 - s], p, walk.report[s], opt.compliant);
              if (!solved[s].converged) {
                out.failure = KcFailure{e, v, corners[s], SolveStatus::NotConverged, std::string(solved[s].problem)};
                return out;
              }
              moved = std::max(moved, k.tbar ? (p.apply(k.lower) - pose[s].apply(k.lower)).norm() / kTBarSettled
                                             : std::abs(p.angle[arm] - pose[s].angle[arm]) / kBarSettled);
              if (k.third > 0) moved = std::max(moved, (p.apply(k.third_end) - pose[s].apply(k.third_end)).norm() / kTBarSettled);
              pose[s] = p;
            }
            const CornerCompliance& k = compliance[std::size_t(corners[0])];
            if ((k.bar == 0 && k.third == 0) || moved < 1) break;
          }
          for (int s = 0; s < 2; ++s) {
            const CornerModel& m = model.corner(corners[s]);
            const CornerGeometry g = corner_geometry(m, at[s].first, pose[s], BodyPose{}, walk.report[s], Rates::None);
            KcState& k = curve.corner[std::size_t(corners[s])][std::size_t(i)];
            k.toe = toe_deg(m, pose[s]);
            k.camber = -deg(std::asin(g.spin_axis.z()));
            k.wheel_centre = g.wheel_centre;
            k.contact = g.contact;
            k.pad_force = -solved[s].force[m.linkage.ground_row];
          }
        }
      }
    }
    out.curves.push_back(std::move(curve));
  }

  // The summary sheet: central differences over the first steps either side of the design.
  auto curve_of = [&](KcEvent e) -> const KcCurve& { return out.curves[std::size_t(e)]; };
  auto slope = [&](KcEvent e, Corner c, auto y, auto x) {
    const KcCurve& k = curve_of(e);
    const std::size_t mid = k.input.size() / 2;
    const auto& s = k.corner[std::size_t(c)];
    return (y(s[mid + 1], k.input[mid + 1]) - y(s[mid - 1], k.input[mid - 1])) /
           (x(s[mid + 1], k.input[mid + 1]) - x(s[mid - 1], k.input[mid - 1]));
  };
  const auto toe = [](const KcState& s, double) { return s.toe; };
  const auto camber = [](const KcState& s, double) { return s.camber; };
  const auto input = [](const KcState&, double v) { return v; };
  const auto travel = [](const KcState& s, double) { return s.wheel_centre.z(); };
  const auto pad = [](const KcState& s, double) { return s.pad_force; };
  const auto centre_x = [](const KcState& s, double) { return s.wheel_centre.x(); };
  auto gradient = [](ChannelId id) {
    const ChannelInfo& info = channel_info(id);
    return KcGradient{id, info.name, info.unit, info.definition, info.scope == Scope::Axle, {}};
  };
  auto ran = [&](ChannelId id) { return opt.events[std::size_t(kc_event_of(id))]; };
  auto corner_row = [&](ChannelId id, auto f) {
    if (!ran(id)) return;
    KcGradient g = gradient(id);
    for (Corner c : kCorners)
      if (model.has(axle_of(c))) g.value[std::size_t(c)] = f(c);
    out.summary.push_back(g);
  };
  auto lateral = [&](KcEvent e, Corner c, auto y) {
    // Per kN of this corner's force toward the car's centre line: -side Fy, which is -side
    // times the input in phase and minus the input in opposition (the same on both sides of a
    // mirror-image car).
    const double sign = e == KcEvent::LateralOpposed ? -1.0 : -model.corner(c).side;
    return 1000 * sign * slope(e, c, y, input);
  };
  auto lateral_stiffness = [&](KcEvent e, Corner c) {
    const double k_tyre = compliance[std::size_t(c)].tire_lateral;
    const double sign = e == KcEvent::LateralOpposed ? model.corner(c).side : 1.0;
    // The patch moves with the wheel, and against it by the tyre's give.
    const double give = sign * slope(e, c, [](const KcState& s, double) { return s.contact.y(); }, input) + 1 / k_tyre;
    return 1 / give;
  };
  corner_row(ChannelId::kc_bump_steer, [&](Corner c) { return slope(KcEvent::Bump, c, toe, travel); });
  corner_row(ChannelId::kc_bump_camber, [&](Corner c) { return slope(KcEvent::Bump, c, camber, travel); });
  corner_row(ChannelId::kc_wheel_rate, [&](Corner c) { return slope(KcEvent::Bump, c, pad, travel); });
  corner_row(ChannelId::kc_ride_rate, [&](Corner c) { return slope(KcEvent::Bump, c, pad, input); });
  corner_row(ChannelId::kc_roll_steer, [&](Corner c) { return slope(KcEvent::Roll, c, toe, input); });
  corner_row(ChannelId::kc_roll_camber, [&](Corner c) { return slope(KcEvent::Roll, c, camber, input); });
  corner_row(ChannelId::kc_lateral_steer, [&](Corner c) { return lateral(KcEvent::LateralInPhase, c, toe); });
  corner_row(ChannelId::kc_lateral_camber, [&](Corner c) { return lateral(KcEvent::LateralInPhase, c, camber); });
  corner_row(ChannelId::kc_lateral_stiffness, [&](Corner c) { return lateral_stiffness(KcEvent::LateralInPhase, c); });
  corner_row(ChannelId::kc_opposed_lateral_steer, [&](Corner c) { return lateral(KcEvent::LateralOpposed, c, toe); });
  corner_row(ChannelId::kc_opposed_lateral_camber, [&](Corner c) { return lateral(KcEvent::LateralOpposed, c, camber); });
  corner_row(ChannelId::kc_opposed_lateral_stiffness, [&](Corner c) { return lateral_stiffness(KcEvent::LateralOpposed, c); });
  corner_row(ChannelId::kc_braking_steer, [&](Corner c) { return 1000 * slope(KcEvent::Braking, c, toe, input); });
  corner_row(ChannelId::kc_braking_recession, [&](Corner c) { return 1000 * slope(KcEvent::Braking, c, centre_x, input); });
  corner_row(ChannelId::kc_traction_steer, [&](Corner c) { return 1000 * slope(KcEvent::Traction, c, toe, input); });
  corner_row(ChannelId::kc_traction_recession, [&](Corner c) { return 1000 * slope(KcEvent::Traction, c, centre_x, input); });
  corner_row(ChannelId::kc_aligning_steer, [&](Corner c) { return 100 * slope(KcEvent::Aligning, c, toe, input); });
  KcGradient roll = gradient(ChannelId::kc_roll_stiffness), ratio = gradient(ChannelId::kc_steering_ratio);
  for (Axle a : kAxles) {
    if (!model.has(a)) continue;
    const Corner l = corner_of(a, Side::Left), r = corner_of(a, Side::Right);
    const double half = 0.5 * model.track(a) / 1000;  // m
    if (ran(roll.channel))
      roll.value[std::size_t(a)] = half * (slope(KcEvent::Roll, r, pad, input) - slope(KcEvent::Roll, l, pad, input));
    if (!ran(ratio.channel)) continue;
    const KcCurve& k = curve_of(KcEvent::Steering);
    const std::size_t mid = k.input.size() / 2;
    auto road = [&](std::size_t i) {
      return average_steer_deg(k.corner[std::size_t(l)][i].toe, k.corner[std::size_t(r)][i].toe);
    };
    ratio.value[std::size_t(a)] = model.has_steering(a) ? (k.input[mid + 1] - k.input[mid - 1]) / (road(mid + 1) - road(mid - 1))
                                                    : std::numeric_limits<double>::quiet_NaN();
  }
  for (const KcGradient& g : {roll, ratio})
    if (ran(g.channel)) out.summary.push_back(g);
  return out;
}

}  // namespace hardpoint
