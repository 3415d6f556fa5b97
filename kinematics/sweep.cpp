#include "kinematics/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace hardpoint {

void SweepSpec::validate() const {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step))
    throw std::invalid_argument("sweep range: from, to and step must be finite numbers");
  if (!(step > 0)) throw std::invalid_argument("sweep range: step must be positive");
  if (to < from) throw std::invalid_argument("sweep range: 'to' must not be below 'from'");
  if ((to - from) / step > 1e5) throw std::invalid_argument("sweep range: more than 100000 steps");
  for (Motion m : kMotions)
    if (!std::isfinite(held[m]))
      throw std::invalid_argument(fmt::format("held {} must be a finite number", motion_name(m)));
  for (const auto* axis : {&roll_axis, &pitch_axis})
    if (*axis && !((*axis)->direction.norm() > 0))
      throw std::invalid_argument("a motion axis needs a non-zero direction");
}

std::size_t SweepSpec::count() const { return std::size_t(std::floor((to - from) / step + 1e-9)) + 1; }

std::vector<double> SweepSpec::values() const {
  std::vector<double> v(count());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = value(i);
  return v;
}

std::size_t SweepSpec::static_step() const {
  // values()[i] = from + i * step: the nearest to 0, clamped to the range.
  const double i = std::round(-from / step);
  return std::size_t(std::clamp(i, 0.0, double(count() - 1)));
}

void SweepOptions::validate() const {
  solver.validate();
  if (!(steering_ratio_delta > 0))
    throw std::invalid_argument("SweepOptions.steering_ratio_delta must be positive");
  for (Motion m : kMotions)
    if (!(max_increment[m] > 0))
      throw std::invalid_argument(
          fmt::format("SweepOptions.max_increment.{} must be positive", motion_name(m)));
  if (max_bisections < 0) throw std::invalid_argument("SweepOptions.max_bisections must be >= 0");
}

std::string SweepFailure::message() const {
  return fmt::format("{} {:+g} {}: corner {} could not be assembled: {} (residual {:.3g} mm)",
                     motion_name(motion), value, motion == Motion::Heave ? "mm" : "deg",
                     corner_name(corner), describe(status), residual);
}

namespace {

CornerInput corner_input(const CornerModel& m, const BodyPose& body, const MotionState& s) {
  // The ground z = 0 seen from the body: n.x = -t_z with n = R^T e_z.
  return {body.rotation.row(2).transpose(), -body.translation.z(),
          m.rack_per_steer_deg * s[Motion::Steer]};
}

MotionState lerp(const MotionState& a, const MotionState& b, double t) {
  MotionState s;
  for (Motion m : kMotions) s[m] = a[m] + t * (b[m] - a[m]);
  return s;
}

// Moves one corner from its solved state s0 (`solved` the report at `pose`) to s1, halving
// the step when Newton fails. Each solve starts with the tangent predictor of the last one.
SolveReport advance(const CornerModel& m, const MotionAxes& axes, const MotionState& s0,
                    const MotionState& s1, Pose& pose, const SolveReport& solved,
                    const SweepOptions& opt, int depth) {
  Pose trial = pose;
  SolveReport r = solve_corner(m, corner_input(m, body_pose(s1, axes), s1), trial, opt.solver, &solved);
  if (r.ok() || depth == opt.max_bisections) {
    if (r.ok()) pose = trial;
    return r;
  }
  const MotionState mid = lerp(s0, s1, 0.5);
  const SolveReport first = advance(m, axes, s0, mid, pose, solved, opt, depth + 1);
  return first.ok() ? advance(m, axes, mid, s1, pose, first, opt, depth + 1) : first;
}

struct Car {
  std::array<Pose, 4> pose;
  std::array<SolveReport, 4> report;
  MotionState state;
};

// Moves the whole car to `target`; on failure names the corner.
std::optional<std::pair<Corner, SolveReport>> move_to(const Model& model, const MotionAxes& axes,
                                                       const SweepOptions& opt,
                                                       const ChannelLayout& layout, Car& car,
                                                       const MotionState& target) {
  double pieces = 1;
  for (Motion m : kMotions)
    pieces = std::max(pieces, std::ceil(std::abs(target[m] - car.state[m]) / opt.max_increment[m]));
  for (Corner c : kCorners) {
    if (!layout.corner_needed[int(c)]) continue;
    MotionState from = car.state;
    for (int k = 1; k <= int(pieces); ++k) {
      const MotionState to = lerp(car.state, target, k / pieces);
      car.report[int(c)] = advance(model.corner(c), axes, from, to, car.pose[int(c)], car.report[int(c)], opt, 0);
      if (!car.report[int(c)].ok()) return std::pair{c, car.report[int(c)]};
      from = to;
    }
  }
  car.state = target;
  return std::nullopt;
}

// Steering ratio by secants (thesis eq. 47-48): steering-wheel change over the change of the
// average road-wheel angle, solved at +-delta from the current position.
std::optional<std::pair<Corner, SolveReport>> steering_ratio(const Model& model, Axle a,
                                                              const BodyPose& body,
                                                              const SweepOptions& opt,
                                                              const Car& car, double& ratio) {
  std::array<double, 2> average{};
  for (int sign : {-1, 1}) {
    MotionState s = car.state;
    s[Motion::Steer] += sign * opt.steering_ratio_delta;
    std::array<double, 2> toe{};
    for (Side side : {Side::Left, Side::Right}) {
      const Corner c = corner_of(a, side);
      Pose p = car.pose[int(c)];
      const SolveReport r =
          solve_corner(model.corner(c), corner_input(model.corner(c), body, s), p, opt.solver, &car.report[int(c)]);
      if (!r.ok()) return std::pair{c, r};
      toe[int(side)] = toe_deg(model.corner(c), p);
    }
    average[sign > 0] = average_steer_deg(toe[0], toe[1]);
  }
  ratio = 2 * opt.steering_ratio_delta / (average[1] - average[0]);
  return std::nullopt;
}

std::optional<std::pair<Corner, SolveReport>> record(const Model& model, const MotionAxes& axes,
                                                      const SweepOptions& opt,
                                                      const ChannelLayout& layout, const Car& car,
                                                      double input, double* row) {
  const BodyPose body = body_pose(car.state, axes);
  std::array<CornerGeometry, 4> geo;
  std::array<double, 4> toe{};
  StepChannels ch{};
  for (Corner c : kCorners) {
    const CornerModel& m = model.corner(c);
    const int i = int(c);
    if (!layout.corner_needed[std::size_t(i)]) continue;
    geo[i] = corner_geometry(m, corner_input(m, body, car.state), car.pose[i], body,
                             car.report[i]);
    toe[i] = toe_deg(m, car.pose[i]);
    ch.corner[i] = corner_channels(model, m, geo[i], toe[i]);
  }
  const auto& need = layout.corner_needed;
  for (Axle a : kAxles) {
    const int l = int(corner_of(a, Side::Left)), r = int(corner_of(a, Side::Right));
    if (!need[std::size_t(l)] || !need[std::size_t(r)]) continue;
    AxleChannels& ax = ch.axle[int(a)];
    ax = axle_channels(model.corner(Corner(l)).layout, geo[l], geo[r], toe[l], toe[r]);
    // Signed like the steering input: positive is the travel that turns the wheels left.
    ax.rack_travel = model.spec.axle(a).steering.c_factor * car.state[Motion::Steer] / 360;
    ax.steering_ratio = 0;
    if (layout.secants[int(a)] && opt.steering_ratio)
      if (auto fail = steering_ratio(model, a, body, opt, car, ax.steering_ratio)) return fail;
  }
  if (need[int(Corner::FL)] && need[int(Corner::RL)])
    ch.wheelbase_left = geo[int(Corner::FL)].contact.x() - geo[int(Corner::RL)].contact.x();
  if (need[int(Corner::FR)] && need[int(Corner::RR)])
    ch.wheelbase_right = geo[int(Corner::FR)].contact.x() - geo[int(Corner::RR)].contact.x();
  write_row(layout, input, ch, geo, row);
  return std::nullopt;
}

}  // namespace

void run_sweep(const Model& model, const SweepSpec& spec, const SweepOptions& opt,
               SweepResult& out) {
  spec.validate();
  opt.validate();
  MotionAxes axes = MotionAxes::defaults(model);
  if (spec.roll_axis) axes.roll = *spec.roll_axis;
  if (spec.pitch_axis) axes.pitch = *spec.pitch_axis;
  if (out.layout.columns.empty() || out.layout.positions != opt.positions ||
      out.layout.columns[0] != motion_column(spec.swept) || out.layout.selection != opt.columns)
    out.layout = ChannelLayout::make(model, spec.swept, opt.positions, opt.columns);
  const std::size_t n = spec.count(), width = out.layout.columns.size();
  out.values.resize(n * width);
  out.failures.clear();

  auto state_at = [&](double v) {
    MotionState s = spec.held;
    s[spec.swept] = v;
    return s;
  };
  // Start at the step nearest the static position, then walk outward both ways.
  const std::size_t start = spec.static_step();

  Car car;
  std::size_t lo = start, hi = start;  // solved rows: [lo, hi)
  auto fail = [&](double value, const std::pair<Corner, SolveReport>& f) {
    out.failures.push_back({spec.swept, value, f.first, f.second.status, f.second.residual});
  };
  auto step_to = [&](std::size_t i) {
    const double v = spec.value(i);
    auto f = move_to(model, axes, opt, out.layout, car, state_at(v));
    if (!f) f = record(model, axes, opt, out.layout, car, v, &out.values[i * width]);
    if (f) fail(v, *f);
    return !f;
  };
  if (step_to(start)) {
    hi = start + 1;
    const Car at_start = car;
    while (hi < n && step_to(hi)) ++hi;
    car = at_start;
    while (lo > 0 && step_to(lo - 1)) --lo;
  }
  out.rows = hi - lo;
  if (lo > 0)
    std::copy(out.values.begin() + lo * width, out.values.begin() + hi * width, out.values.begin());
  out.values.resize(out.rows * width);
}

SweepResult run_sweep(const Model& model, const SweepSpec& spec, const SweepOptions& opt) {
  SweepResult out;
  run_sweep(model, spec, opt, out);
  return out;
}

SweepResult static_position(const Model& model, const SweepOptions& opt) {
  return run_sweep(model, SweepSpec{Motion::Heave, 0, 0, 1, {}, {}, {}}, opt);
}

}  // namespace hardpoint
