#include "kinematics/sweep.hpp"

#include "kinematics/symmetry.hpp"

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

// Which corners a sweep solves, and where the others come from (SweepOptions::mirror).
struct Plan {
  std::array<bool, 4> solve{};     // corners Newton runs on
  std::array<bool, 2> mirror{};    // axles whose right corner is the left one mirrored
  // The mirrored state of row i is row n - 1 - i (roll, steer: the range is symmetric about
  // the static step), not row i itself (heave, pitch).
  bool opposite = false;
};

Plan plan(const Model& model, const SweepSpec& spec, const MotionAxes& axes, const SweepOptions& opt,
          const ChannelLayout& layout) {
  Plan p;
  p.solve = layout.corner_needed;
  // The mirrored body pose at the mirrored state is the body pose at it only about a roll axis in
  // the centre plane along it, and a pitch axis normal to it.
  const bool axes_symmetric = axes.roll.point.y() == 0 && axes.roll.direction.y() == 0 &&
                              axes.pitch.direction.x() == 0 && axes.pitch.direction.z() == 0;
  if (!opt.mirror || !axes_symmetric) return p;
  // Heave and pitch mirror into themselves; roll and steer into the opposite input.
  MotionState held = spec.held;
  held[spec.swept] = 0;
  if (held[Motion::Roll] != 0 || held[Motion::Steer] != 0) return p;
  const std::size_t n = spec.count();
  const bool opposite = spec.swept == Motion::Roll || spec.swept == Motion::Steer;
  if (opposite) {
    if (2 * spec.static_step() != n - 1) return p;
    for (std::size_t i = 0; i < n; ++i)
      if (spec.value(n - 1 - i) != -spec.value(i)) return p;
  }
  Plan mirrored = p;
  mirrored.opposite = opposite;
  for (Axle a : kAxles) {
    const int l = int(corner_of(a, Side::Left)), r = int(corner_of(a, Side::Right));
    const bool both = layout.corner_needed[l] && layout.corner_needed[r];
    if (both && mirrors(model.corner(Corner(l)), model.corner(Corner(r)))) {
      mirrored.mirror[int(a)] = true;
      mirrored.solve[r] = false;
    } else if (opposite && (layout.corner_needed[l] || layout.corner_needed[r])) {
      // The two ways walk in step: they must read the same solves, or one would stop the other.
      return p;
    }
  }
  return mirrored.mirror == std::array<bool, 2>{} ? p : mirrored;
}

// The outcome of a solve that failed, for the failure report.
struct Failed {
  Corner corner{};
  SolveStatus status{};
  double residual = 0;
};

// The car at one step: its solved corners with their geometry, and for a steering-ratio sweep
// each solved corner's toe at -+steering_ratio_delta (secants).
struct Car {
  std::array<Pose, 4> pose;
  std::array<SolveReport, 4> report;
  MotionState state;
  std::optional<Failed> failed;  // the first solved corner that could not be moved to `state`
  std::array<CornerGeometry, 4> geo;
  std::array<double, 4> toe{};
  std::array<std::array<std::optional<double>, 2>, 4> secant_toe;  // nullopt: the solve failed
  std::array<std::array<Failed, 2>, 4> secant_failure;
};

// Moves the whole car to `target` (the solved corners, in corner order, up to the first that
// fails), then records its geometry and secants.
void move_to(const Model& model, const MotionAxes& axes, const SweepOptions& opt, const ChannelLayout& layout,
             const Plan& plan, Car& car, const MotionState& target) {
  double pieces = 1;
  for (Motion m : kMotions)
    pieces = std::max(pieces, std::ceil(std::abs(target[m] - car.state[m]) / opt.max_increment[m]));
  car.failed.reset();
  for (Corner c : kCorners) {
    if (!plan.solve[int(c)]) continue;
    MotionState from = car.state;
    for (int k = 1; k <= int(pieces); ++k) {
      const MotionState to = lerp(car.state, target, k / pieces);
      SolveReport& r = car.report[int(c)];
      r = advance(model.corner(c), axes, from, to, car.pose[int(c)], r, opt, 0);
      if (!r.ok()) {
        car.failed = Failed{c, r.status, r.residual};
        return;
      }
      from = to;
    }
  }
  car.state = target;
  const BodyPose body = body_pose(car.state, axes);
  for (Corner c : kCorners) {
    const CornerModel& m = model.corner(c);
    const int i = int(c);
    if (!plan.solve[i]) continue;
    car.geo[i] = corner_geometry(m, corner_input(m, body, car.state), car.pose[i], body, car.report[i]);
    car.toe[i] = toe_deg(m, car.pose[i]);
    if (!layout.secants[int(axle_of(c))] || !opt.steering_ratio) continue;
    // Thesis eq. 47-48: each wheel solved at -+delta of steering from the current position.
    for (int k = 0; k < 2; ++k) {
      MotionState s = car.state;
      s[Motion::Steer] += (2 * k - 1) * opt.steering_ratio_delta;
      Pose p = car.pose[i];
      const SolveReport r = solve_corner(m, corner_input(m, body, s), p, opt.solver, &car.report[i]);
      car.secant_toe[i][k] = r.ok() ? std::optional(toe_deg(m, p)) : std::nullopt;
      car.secant_failure[i][k] = {c, r.status, r.residual};
    }
  }
}

// Writes row `input` of `car`; the right corner of a mirrored axle is the left corner of
// `mirror` (the car at the mirrored state: `car` itself, or the opposite step) mirrored. On
// failure names the first corner, in corner order, that could not be assembled, then the first
// secant solve, as if every corner had been solved.
std::optional<Failed> record(const Model& model, const SweepOptions& opt,
                             const ChannelLayout& layout, const Plan& plan, const Car& car, const Car& mirror,
                             double input, double* row) {
  // Where corner c's data comes from: (car, corner solved) and whether it is mirrored.
  auto source = [&](Corner c) -> std::pair<const Car*, int> {
    if (side_of(c) == Side::Right && plan.mirror[int(axle_of(c))]) return {&mirror, int(c) - 1};
    return {&car, int(c)};
  };
  for (Corner c : kCorners) {
    if (!layout.corner_needed[int(c)]) continue;
    const auto [from, i] = source(c);
    if (from->failed && int(from->failed->corner) == i) return Failed{c, from->failed->status, from->failed->residual};
  }
  std::array<CornerGeometry, 4> geo;
  std::array<double, 4> toe{};
  StepChannels ch{};
  for (Corner c : kCorners) {
    const int i = int(c);
    if (!layout.corner_needed[std::size_t(i)]) continue;
    const auto [from, j] = source(c);
    geo[i] = from == &car && j == i ? car.geo[i] : mirrored(from->geo[j]);
    toe[i] = from->toe[j];  // toe is positive toe-in on both sides: the same in the mirror image
    ch.corner[i] = corner_channels(model, model.corner(c), geo[i], toe[i]);
  }
  const auto& need = layout.corner_needed;
  for (Axle a : kAxles) {
    const int l = int(corner_of(a, Side::Left)), r = int(corner_of(a, Side::Right));
    if (!need[std::size_t(l)] || !need[std::size_t(r)]) continue;
    AxleChannels& ax = ch.axle[int(a)];
    ax = axle_channels(*model.corner(Corner(l)).type, geo[l], geo[r], toe[l], toe[r]);
    // Signed like the steering input: positive is the travel that turns the wheels left.
    ax.rack_travel = model.spec.axle(a).steering.c_factor * car.state[Motion::Steer] / 360;
    ax.steering_ratio = 0;
    if (!layout.secants[int(a)] || !opt.steering_ratio) continue;
    // Steering-wheel change over the change of the average road-wheel angle. The mirror image
    // of a corner at +delta is its partner at -delta of the mirrored state.
    std::array<double, 2> average{};
    for (int k = 0; k < 2; ++k) {
      std::array<double, 2> toes{};
      for (Side side : {Side::Left, Side::Right}) {
        const auto [from, j] = source(corner_of(a, side));
        const int kk = from == &car && j == int(corner_of(a, side)) ? k : 1 - k;
        const auto& t = from->secant_toe[j][kk];
        if (!t) {
          Failed f = from->secant_failure[j][kk];
          f.corner = corner_of(a, side);
          return f;
        }
        toes[int(side)] = *t;
      }
      average[k] = average_steer_deg(toes[0], toes[1]);
    }
    ax.steering_ratio = 2 * opt.steering_ratio_delta / (average[1] - average[0]);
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
  const Plan how = plan(model, spec, axes, opt, out.layout);
  out.mirrored = how.mirror;

  auto state_at = [&](double v) {
    MotionState s = spec.held;
    s[spec.swept] = v;
    return s;
  };
  // Writes row i of `car`, already moved there (`mirror` at the mirrored state); false on failure.
  auto write = [&](std::size_t i, const Car& car, const Car& mirror) {
    const double v = spec.value(i);
    const auto f = record(model, opt, out.layout, how, car, mirror, v, &out.values[i * width]);
    if (f) out.failures.push_back({spec.swept, v, f->corner, f->status, f->residual});
    return !f;
  };
  auto step_to = [&](std::size_t i, Car& car) {
    move_to(model, axes, opt, out.layout, how, car, state_at(spec.value(i)));
    return write(i, car, car);
  };
  // Start at the step nearest the static position, then walk outward both ways.
  const std::size_t start = spec.static_step();
  Car car;
  std::size_t lo = start, hi = start;  // solved rows: [lo, hi)
  if (step_to(start, car)) {
    hi = start + 1;
    if (how.opposite) {
      // Both ways in step: each row's right corners are the other's left ones mirrored.
      Car down = car;
      for (std::size_t k = 1; start + k < n; ++k) {
        move_to(model, axes, opt, out.layout, how, car, state_at(spec.value(start + k)));
        move_to(model, axes, opt, out.layout, how, down, state_at(spec.value(start - k)));
        const bool up_ok = write(start + k, car, down), down_ok = write(start - k, down, car);
        if (!up_ok || !down_ok) break;
        hi = start + k + 1, lo = start - k;
      }
    } else {
      const Car at_start = car;
      while (hi < n && step_to(hi, car)) ++hi;
      car = at_start;
      while (lo > 0 && step_to(lo - 1, car)) --lo;
    }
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
