#include "kinematics/sweep.hpp"

#include "base/numbers.hpp"
#include "kinematics/forces.hpp"
#include "kinematics/symmetry.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <stdexcept>

namespace hardpoint {

void SweepSpec::validate() const {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step))
    throw std::invalid_argument("sweep range: from, to and step must be finite numbers");
  // The bound of every number read (base/numbers.hpp), for the Python module's sweeps as for
  // the command line's --range.
  for (double v : {from, to, step})
    if (const std::string problem = number_problem(v); !problem.empty())
      throw std::invalid_argument(fmt::format("sweep range: {}", problem));
  if (!(step > 0)) throw std::invalid_argument("sweep range: step must be positive");
  if (to < from) throw std::invalid_argument("sweep range: 'to' must not be below 'from'");
  if ((to - from) / step > 1e5) throw std::invalid_argument("sweep range: more than 100000 steps");
  for (Motion m : kMotions)
    if (const std::string problem = number_problem(held[m]); !problem.empty())
      throw std::invalid_argument(fmt::format("held {}: {}", motion_name(m), problem));
  for (const auto* axis : {&roll_axis, &pitch_axis})
    if (*axis && !((*axis)->direction.norm() > 0))
      throw std::invalid_argument("a motion axis needs a non-zero direction");
  if (instant_roll && roll_axis) throw std::invalid_argument("roll axis: give a fixed axis or the instantaneous one, not both");
  if (instant_pitch && pitch_axis) throw std::invalid_argument("pitch axis: give a fixed axis or the instantaneous one, not both");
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
  solid_axle.validate();
  for (Motion m : kMotions)
    if (!(max_increment[m] > 0))
      throw std::invalid_argument(
          fmt::format("SweepOptions.max_increment.{} must be positive", motion_name(m)));
  if (max_bisections < 0) throw std::invalid_argument("SweepOptions.max_bisections must be >= 0");
  if (!(instant_axis_tolerance > 0) || !std::isfinite(instant_axis_tolerance))
    throw std::invalid_argument("SweepOptions.instant_axis_tolerance must be a positive number");
  if (instant_axis_iterations < 1) throw std::invalid_argument("SweepOptions.instant_axis_iterations must be >= 1");
  if (load)
    for (const WheelLoad& w : *load)
      if (!w.force.allFinite() || !w.moment.allFinite() || !w.centre_force.allFinite())
        throw std::invalid_argument("SweepOptions.load: every force and moment must be a finite number");
}

std::string SweepFailure::message() const {
  const std::string step = motion_step_name(motion, value);
  if (!solid_axle.empty()) return fmt::format("{}: {}", step, solid_axle);
  if (!forces.empty()) return fmt::format("{}: corner {}: the members cannot carry the load: {}", step, corner_name(corner), forces);
  if (axis)
    return std::isfinite(residual)
               ? fmt::format("{}: the instantaneous {} axis did not settle (its last iteration moved it {:.3g} mm); "
                             "it settled up to {}, with the {} centres at {} = {:.0f} mm ({}) and {:.0f} mm ({})",
                             step, motion_name(*axis), residual, motion_step_name(*axis, settled),
                             motion_name(*axis), *axis == Motion::Roll ? "y" : "x", centres[0],
                             *axis == Motion::Roll ? "front" : "left", centres[1],
                             *axis == Motion::Roll ? "rear" : "right")
               : fmt::format("{}: the instantaneous {} axis is undefined (a {} centre is at infinity)", step,
                             motion_name(*axis), *axis == Motion::Roll ? "roll" : "pitch");
  const std::string where = fmt::format("{}: corner {} could not be assembled", step, corner_name(corner));
  if (status != SolveStatus::Unreachable || body < 0)
    return fmt::format("{}: {} (residual {:.3g} mm{})", where, describe(status), residual,
                       worst.empty() ? "" : fmt::format(", worst at {}", worst));
  const std::string by = fmt::format("{:.3g} mm too {}", std::abs(misfit), misfit > 0 ? "long" : "short");
  if (body == kSteeringLink)
    return fmt::format("{}: the steering linkage cannot be assembled: its link PITM_LnkPnt-IDLR_LnkPnt is {} to reach "
                       "the idler arm at any idler-arm angle", where, by);
  if (body == kRocker) return fmt::format("{}: the rocker's rod cannot reach: it is {} at every rocker angle", where, by);
  if (body == kBarArm)
    return fmt::format("{}: the anti-roll bar arm's drop link cannot reach: it is {} at every bar angle", where, by);
  if (misfit == 0) return fmt::format("{}: the T-bar is at a dead point (its drop links' Jacobian is singular)", where);
  return fmt::format("{}: the T-bar cannot be assembled: at the nearest pose found its {} drop link is {}", where,
                     link == Side::Left ? "left" : "right", by);
}

// The ground z = 0 seen from the body: n.x = -t_z with n = R^T e_z.
CornerInput ground_input(const BodyPose& body) { return {body.rotation.row(2).transpose(), -body.translation.z(), 0}; }

namespace {

CornerInput corner_input(const CornerModel& m, const BodyPose& body, const MotionState& s) {
  CornerInput in = ground_input(body);
  steer(m, s[Motion::Steer], in);
  return in;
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

// A step that could not be made (run_sweep fills in the motion and the value).
using Failure = std::optional<SweepFailure>;

// A solid axle from its solved state s0 to s1, halving the step when the solve fails.
SolidAxleReport advance_solid_axle(const SolidAxleModel& m, const MotionAxes& axes, const MotionState& s0,
                                   const MotionState& s1, Pose& pose, const SweepOptions& opt, int depth) {
  Pose trial = pose;
  const SolidAxleReport r = solve_solid_axle(m, ground_input(body_pose(s1, axes)), trial, opt.solid_axle);
  if (r.ok() || depth == opt.max_bisections) {
    if (r.ok()) pose = trial;
    return r;
  }
  const MotionState mid = lerp(s0, s1, 0.5);
  const SolidAxleReport first = advance_solid_axle(m, axes, s0, mid, pose, opt, depth + 1);
  return first.ok() ? advance_solid_axle(m, axes, mid, s1, pose, opt, depth + 1) : first;
}

// The constraint of the linkage's row `row`: a member of the upright by name and ends, the
// strut's top mount, an arm's pivots (their 5 rows come first) or the tyre.
std::string row_name(const CornerModel& m, int row) {
  if (const auto& pivot = m.type->pivot)
    return row == m.linkage.ground_row ? "the tyre on the ground"
                                       : fmt::format("the arm's pivots {}-{}", m.layout.name(pivot->first), m.layout.name(pivot->second));
  for (const CornerStatics::Member& mb : corner_statics(m).members)
    if (mb.row == row) return fmt::format("the {} {}-{}", mb.name, m.layout.name(mb.a), m.layout.name(mb.b));
  return row == m.linkage.ground_row ? "the tyre on the ground" : "the strut's top mount CHAS_StrPnt on its axis";
}

Failure corner_failure(const CornerModel& m, const SolveReport& r) {
  SweepFailure f;
  f.corner = m.corner;
  if (r.status == SolveStatus::NotConverged && r.worst_row >= 0) f.worst = row_name(m, r.worst_row);
  f.status = r.status;
  f.residual = r.residual;
  f.body = r.unreachable_body;
  f.misfit = r.misfit;
  return f;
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
  // The instantaneous axes move with the whole car, whose corners are all solved.
  const bool axes_symmetric = axes.roll.point.y() == 0 && axes.roll.direction.y() == 0 &&
                              axes.pitch.direction.x() == 0 && axes.pitch.direction.z() == 0 &&
                              !axes.roll_base && !axes.pitch_base && axes.roll_from == 0 && axes.pitch_from == 0;
  if (!opt.mirror || opt.load || !axes_symmetric || spec.instant_roll || spec.instant_pitch) return p;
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
    // A Pitman arm's linkage is one for both sides and seldom symmetric: steered, its corners
    // are each their own.
    const bool steered = spec.swept == Motion::Steer && model.has_pitman_arm(a);
    if (both && !steered && mirrors(model.corner(Corner(l)), model.corner(Corner(r)))) {
      mirrored.mirror[int(a)] = true;
      mirrored.solve[r] = false;
    } else if (opposite && (layout.corner_needed[l] || layout.corner_needed[r])) {
      // The two ways walk in step: they must read the same solves, or one would stop the other.
      return p;
    }
  }
  return mirrored.mirror == std::array<bool, 2>{} ? p : mirrored;
}

// The instantaneous axes in the ground frame, each by two points: the front and rear
// kinematic roll centres (at their axle's contact-patch x), the left and right side-view
// pitch centres (at their side's contact-patch y).
struct InstantAxes {
  // Not known until the static position is solved (a step there turns about no axis).
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  std::array<Vec3, 2> roll{Vec3::Constant(kUnknown), Vec3::Constant(kUnknown)};
  std::array<Vec3, 2> pitch{Vec3::Constant(kUnknown), Vec3::Constant(kUnknown)};
};

// The car at one step: its solved corners with their geometry, and where a steering ratio is
// read, each solved corner's toe rate with the steering-wheel angle.
struct Car {
  std::array<Pose, 4> pose;
  std::array<SolveReport, 4> report;
  MotionState state;
  MotionAxes axes;      // the axes the body was moved about to reach `state`
  InstantAxes instant;  // at `state`, when a motion is about its instantaneous axis
  // The state and axes of the step before, when `state` was reached by an instantaneous step.
  std::optional<std::pair<MotionState, InstantAxes>> before;
  Failure failed;       // the corner (or axis) that could not be moved to the last target
  std::array<CornerGeometry, 4> geo;
  std::array<double, 4> toe{};
  std::array<double, 4> toe_rate{};  // deg of toe per steering-wheel deg
  std::array<TBarPose, 2> tbar{};  // per axle with a T-bar, set by record()
  std::array<Pose, 2> solid_pose{};  // per solid axle
  std::array<SolidAxleReport, 2> solid_report{};
};

InstantAxes instant_axes(const Model& model, const Car& car) {
  const BodyPose body = body_pose(car.state, car.axes);
  std::array<CornerGeometry, 4> g;
  for (Corner c : kCorners) {
    const CornerModel& m = model.corner(c);
    g[int(c)] = corner_geometry(m, corner_input(m, body, car.state), car.pose[int(c)], body, car.report[int(c)]);
  }
  InstantAxes a;
  for (Axle x : kAxles) {
    const CornerGeometry &l = g[int(corner_of(x, Side::Left))], &r = g[int(corner_of(x, Side::Right))];
    const auto [y, z] = kinematic_centre(l, r, 1);
    a.roll[int(x)] = Vec3(0.5 * (l.contact.x() + r.contact.x()), y, z);
  }
  for (Side s : {Side::Left, Side::Right}) {
    const CornerGeometry &f = g[int(corner_of(Axle::Front, s))], &r = g[int(corner_of(Axle::Rear, s))];
    const auto [x, z] = kinematic_centre(f, r, 0);
    a.pitch[int(s)] = Vec3(x, 0.5 * (f.contact.y() + r.contact.y()), z);
  }
  return a;
}

// The axes of one step s0 -> s1 with the instantaneous axes guessed at s1 (ground frame): an
// instantaneous rotation goes on from the one made up to s0, about the guessed axis carried
// back to where that rotation is made in the composition (roll before pitch and heave, pitch
// before heave), so that in the ground frame it turns about the guessed axis itself.
MotionAxes step_axes(const SweepSpec& spec, const MotionAxes& a0, const MotionState& s0, const MotionState& s1,
                     const InstantAxes& guess) {
  MotionAxes a = a0;
  const BodyPose heave{Eigen::Matrix3d::Identity(), Vec3(0, 0, s1[Motion::Heave])};
  if (spec.instant_pitch) {
    a.pitch_base = a0.pitch_rotation(s0[Motion::Pitch]);
    a.pitch_from = s0[Motion::Pitch];
    a.pitch = transformed(heave.inverse(), {guess.pitch[0], guess.pitch[0] - guess.pitch[1]});
  }
  if (spec.instant_roll) {
    a.roll_base = a0.roll_rotation(s0[Motion::Roll]);
    a.roll_from = s0[Motion::Roll];
    a.roll = transformed((heave * a.pitch_rotation(s1[Motion::Pitch])).inverse(),
                         {guess.roll[0], guess.roll[0] - guess.roll[1]});
  }
  return a;
}

// The fixed point x = g(x) of the axes' points (x the guessed axes, g(x) the centres of the
// position solved about them) by Anderson acceleration: the next guess is the combination of
// the last few g(x) whose residuals g(x) - x combine to the least one. Plain iteration (the
// first step here) contracts slowly where a centre moves far with the axis (the FSAE car's rear
// roll centre: 0.8 per iteration, 20 iterations leave 0.22 mm); Anderson's is that of a Krylov
// method on the map's linearisation. Not the inner loop: its few small least-squares solves
// allocate freely.
class AxisFixedPoint {
 public:
  static constexpr int kMemory = 5;  // past iterations combined
  // The next guess after the centres g of the position solved about the guess x.
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
    const Eigen::VectorXd f = g - x;
    if (previous_f_.size() != 0) {
      if (df_.cols() == kMemory) {  // drop the oldest difference
        df_ = df_.rightCols(kMemory - 1).eval();
        dg_ = dg_.rightCols(kMemory - 1).eval();
      }
      df_.conservativeResize(f.size(), df_.cols() + 1);
      dg_.conservativeResize(g.size(), dg_.cols() + 1);
      df_.rightCols<1>() = f - previous_f_;
      dg_.rightCols<1>() = g - previous_g_;
    }
    previous_f_ = f;
    previous_g_ = g;
    if (df_.cols() == 0) return g;
    const Eigen::VectorXd gamma = df_.colPivHouseholderQr().solve(f);
    const Eigen::VectorXd accelerated = g - dg_ * gamma;
    return accelerated.allFinite() ? accelerated : g;
  }

 private:
  Eigen::MatrixXd df_, dg_;  // differences of successive residuals and of successive g
  Eigen::VectorXd previous_f_, previous_g_;
};

// One step about the instantaneous axes (every corner solved): solved about the axes
// extrapolated from the last two steps', then again about axes through the new position's own
// centres (accelerated: AxisFixedPoint), until they move less than the tolerance (an implicit
// step: the rotation of a step is about the axis of its end).
Failure instant_step(const Model& model, const SweepSpec& spec, const SweepOptions& opt, Car& car,
                     const MotionState& s1) {
  const Car start = car;
  const bool roll = spec.instant_roll && s1[Motion::Roll] != start.state[Motion::Roll];
  const bool pitch = spec.instant_pitch && s1[Motion::Pitch] != start.state[Motion::Pitch];
  auto moved = [](const std::array<Vec3, 2>& a, const std::array<Vec3, 2>& b) {
    return std::max((a[0] - b[0]).norm(), (a[1] - b[1]).norm());
  };
  auto axis_failure = [&](Motion m, double moved) {
    SweepFailure f;
    f.axis = m;
    f.residual = moved;
    f.settled = start.state[m];
    for (int i = 0; i < 2; ++i)
      f.centres[i] = m == Motion::Roll ? start.instant.roll[i].y() : start.instant.pitch[i].x();
    return f;
  };
  // The moving axes' points as one vector (roll's, then pitch's) and back.
  auto pack = [&](const InstantAxes& a) {
    Eigen::VectorXd v(6 * (int(roll) + int(pitch)));
    int k = 0;
    for (const auto* points : {roll ? &a.roll : nullptr, pitch ? &a.pitch : nullptr})
      if (points)
        for (const Vec3& p : *points) v.segment<3>(3 * k++) = p;
    return v;
  };
  auto unpack = [&](const Eigen::VectorXd& v, InstantAxes a) {
    int k = 0;
    for (auto* points : {roll ? &a.roll : nullptr, pitch ? &a.pitch : nullptr})
      if (points)
        for (Vec3& p : *points) p = v.segment<3>(3 * k++);
    return a;
  };
  // The first guess: the axes extrapolated along the motion from the last two steps'.
  InstantAxes guess = start.instant;
  if (start.before) {
    const auto& [state, axes] = *start.before;
    for (auto [m, now, then, next] : {std::tuple{Motion::Roll, &start.instant.roll, &axes.roll, &guess.roll},
                                      {Motion::Pitch, &start.instant.pitch, &axes.pitch, &guess.pitch}}) {
      const double t = (s1[m] - start.state[m]) / (start.state[m] - state[m]);
      if (std::isfinite(t))
        for (int i = 0; i < 2; ++i) (*next)[i] += t * ((*now)[i] - (*then)[i]);
    }
  }
  AxisFixedPoint fixed_point;
  for (int iteration = 1;; ++iteration) {
    if (roll && !guess.roll[0].allFinite()) return axis_failure(Motion::Roll, HUGE_VAL);
    if (pitch && !guess.pitch[0].allFinite()) return axis_failure(Motion::Pitch, HUGE_VAL);
    car = start;
    car.axes = step_axes(spec, start.axes, start.state, s1, guess);
    for (Corner c : kCorners) {
      const int i = int(c);
      car.report[i] = advance(model.corner(c), car.axes, start.state, s1, car.pose[i], start.report[i], opt, 0);
      if (!car.report[i].ok()) return corner_failure(model.corner(c), car.report[i]);
    }
    car.state = s1;
    car.instant = instant_axes(model, car);
    const double roll_moved = roll ? moved(car.instant.roll, guess.roll) : 0;
    const double pitch_moved = pitch ? moved(car.instant.pitch, guess.pitch) : 0;
    if (!(std::max(roll_moved, pitch_moved) >= opt.instant_axis_tolerance)) {
      car.before = {start.state, start.instant};
      return std::nullopt;
    }
    if (iteration == opt.instant_axis_iterations)
      return roll_moved >= opt.instant_axis_tolerance ? axis_failure(Motion::Roll, roll_moved)
                                                      : axis_failure(Motion::Pitch, pitch_moved);
    guess = unpack(fixed_point.next(pack(guess), pack(car.instant)), car.instant);
  }
}

// An instantaneous step to s1 in halves (up to SweepOptions::max_bisections deep) where the
// axis does not settle: where a centre runs off (the FSAE car's rear roll centre, towards 1 deg
// of roll) the axes at a whole step's two ends can lie too far apart for the iteration.
Failure instant_advance(const Model& model, const SweepSpec& spec, const SweepOptions& opt, Car& car,
                        const MotionState& s1, int depth) {
  const Car start = car;
  const Failure f = instant_step(model, spec, opt, car, s1);
  if (!f || !f->axis || !std::isfinite(f->residual) || depth == opt.max_bisections) return f;
  car = start;
  const Failure first = instant_advance(model, spec, opt, car, lerp(start.state, s1, 0.5), depth + 1);
  return first ? first : instant_advance(model, spec, opt, car, s1, depth + 1);
}

// Moves the whole car to `target` (the solved corners, in corner order, up to the first that
// fails: car.failed), then records its geometry and toe rates.
void move_to(const Model& model, const SweepSpec& spec, const SweepOptions& opt, const ChannelLayout& layout,
             const Plan& plan, Car& car, const MotionState& target) {
  double pieces = 1;
  for (Motion m : kMotions)
    pieces = std::max(pieces, std::ceil(std::abs(target[m] - car.state[m]) / opt.max_increment[m]));
  car.failed.reset();
  if (spec.instant_roll || spec.instant_pitch) {
    const MotionState from = car.state;
    for (int k = 1; k <= int(pieces) && !car.failed; ++k)
      car.failed = instant_advance(model, spec, opt, car, k == int(pieces) ? target : lerp(from, target, k / pieces), 0);
  } else {
    for (Corner c : kCorners) {
      if (!plan.solve[int(c)] || car.failed) continue;
      MotionState from = car.state;
      for (int k = 1; k <= int(pieces); ++k) {
        const MotionState to = lerp(car.state, target, k / pieces);
        SolveReport& r = car.report[int(c)];
        r = advance(model.corner(c), car.axes, from, to, car.pose[int(c)], r, opt, 0);
        if (!r.ok()) {
          car.failed = corner_failure(model.corner(c), r);
          break;
        }
        from = to;
      }
    }
    // A solid axle (which has no corners) moves with the body in the same pieces.
    for (Axle a : kAxles) {
      const SolidAxleModel* s = model.solid_axle(a);
      if (!s || !layout.solid_needed[int(a)] || car.failed) continue;
      MotionState from = car.state;
      for (int k = 1; k <= int(pieces); ++k) {
        const MotionState to = lerp(car.state, target, k / pieces);
        car.solid_report[int(a)] = advance_solid_axle(*s, car.axes, from, to, car.solid_pose[int(a)], opt, 0);
        if (!car.solid_report[int(a)].ok()) {
          SweepFailure f;
          f.corner = corner_of(a, Side::Left);
          f.status = car.solid_report[int(a)].status;
          f.residual = car.solid_report[int(a)].residual;
          f.solid_axle = solid_axle_problem(*s, car.solid_report[int(a)], opt.solid_axle);
          car.failed = f;
          break;
        }
        from = to;
      }
    }
    if (!car.failed) car.state = target;
  }
  if (car.failed) return;
  const BodyPose body = body_pose(car.state, car.axes);
  for (Corner c : kCorners) {
    const CornerModel& m = model.corner(c);
    const int i = int(c);
    if (!plan.solve[i]) continue;
    const CornerInput in = corner_input(m, body, car.state);
    car.geo[i] = corner_geometry(m, in, car.pose[i], body, car.report[i], layout.corner_rates[i]);
    car.toe[i] = toe_deg(m, car.pose[i]);
    // The derivative that thesis eq. 47-48's secant approximates (docs/channels.md).
    if (layout.steering_ratio[int(axle_of(c))])
      car.toe_rate[i] = toe_rack_rate(m, in, car.pose[i], car.report[i]) * m.rack_per_steer_deg;
  }
}

// Writes row `input` of `car`; the right corner of a mirrored axle is the left corner of
// `mirror` (the car at the mirrored state: `car` itself, or the opposite step) mirrored. An
// axle's T-bar is solved here, on both final corners, from car's T-bar pose at its last row. A
// failure names the first corner, in corner order, that could not be assembled, as if every
// corner had been solved (a T-bar: its axle's left corner), or whose members cannot carry `load`.
Failure record(const Model& model, const ChannelLayout& layout, const Plan& plan, Car& car, const Car& mirror,
               const std::optional<std::array<WheelLoad, 4>>& load, double input, double* row) {
  // Where corner c's data comes from: (car, corner solved); mirrored when not (&car, c).
  auto source = [&](Corner c) -> std::pair<const Car*, int> {
    if (side_of(c) == Side::Right && plan.mirror[int(axle_of(c))]) return {&mirror, int(c) - 1};
    return {&car, int(c)};
  };
  auto as = [](Corner c, Failure f) {
    f->corner = c;
    return f;
  };
  if (car.failed && car.failed->axis) return car.failed;
  for (Corner c : kCorners) {
    const auto [from, i] = source(c);
    if (from->failed && !from->failed->axis && int(from->failed->corner) == i) return as(c, from->failed);
  }
  StepGeometry geo{};
  std::array<CornerGeometry, 4> image;  // the mirrored corners' geometry, and a T-bar axle's
  std::array<double, 4> toe{};
  StepChannels ch{};
  for (Corner c : kCorners) {
    const int i = int(c);
    if (!layout.corner_needed[std::size_t(i)]) continue;
    const auto [from, j] = source(c);
    geo[i] = from == &car && j == i ? &car.geo[i] : &(image[i] = mirrored(from->geo[j]));
    toe[i] = from->toe[j];  // toe is positive toe-in on both sides: the same in the mirror image
    if (layout.corner_channels[i]) ch.corner[i] = corner_channels(model, model.corner(c), *geo[i], toe[i]);
  }
  for (Axle a : kAxles) {
    const int l = int(corner_of(a, Side::Left)), r = int(corner_of(a, Side::Right));
    if (const TBar* t = model.tbar(a); t && geo[l] && geo[r]) {
      // The T-bar's points and twist go into both corners' geometry: into copies.
      for (int i : {l, r})
        if (geo[i] != &image[i]) geo[i] = &(image[i] = *geo[i]);
      Eigen::Vector2d misfit;
      if (!solve_axle_tbar(*t, body_pose(car.state, car.axes), car.tbar[int(a)], image[l], image[r], misfit)) {
        SweepFailure tbar;
        tbar.status = SolveStatus::Unreachable;
        tbar.body = kTBar;
        tbar.link = std::abs(misfit[1]) > std::abs(misfit[0]) ? Side::Right : Side::Left;
        tbar.misfit = misfit[int(tbar.link)];
        tbar.residual = std::abs(tbar.misfit);
        return as(Corner(l), tbar);
      }
    }
    const AxleSpec& spec = model.spec.axle(a);
    const bool wheels = layout.corner_channels[l] && layout.corner_channels[r];
    if (wheels && spec.has_rates() && spec.bar.type != BarSpec::Type::None)
      add_bar_roll_rates(spec.bar.stiffness, *geo[l], *geo[r], ch.corner[l], ch.corner[r]);
    std::optional<ThirdSpringState> third;
    if (spec.third_spring.present && geo[l] && geo[r])
      third = spec.third_spring.on == ThirdSpring::TBar
                  ? tbar_third_spring_state(*model.tbar(a), car.tbar[int(a)].heave, model.tbar_third_spring[int(a)], *geo[l], *geo[r])
                  : third_spring_state(*geo[l], *geo[r]);
    if (wheels && third && spec.third_spring.rate) add_third_spring_rates(*spec.third_spring.rate, *third, ch.corner[l], ch.corner[r]);
    if (!layout.axle_channels[int(a)]) continue;
    AxleChannels& ax = ch.axle[int(a)];
    ax = axle_channels(model.corner(Corner(l)).layout, *geo[l], *geo[r], toe[l], toe[r],
                       layout.geometric_centre[int(a)]);
    ax.tbar_heave_angle = deg(car.tbar[int(a)].heave);
    if (third) {
      ax.third_spring_length = third->length;
      ax.third_spring_travel = model.third_spring_length(a) - third->length;
      ax.third_spring_motion_ratio = -(third->left + third->right);  // heave: both wheels' travel
    }
    // Signed like the steering input: positive is the travel that turns the wheels left.
    ax.rack_travel = spec.steering.c_factor * car.state[Motion::Steer] / 360;
    ax.pitman_arm_angle = model.corner(Corner(l)).rack_per_steer_deg * car.state[Motion::Steer];
    ax.steering_ratio = 0;
    if (wheels) ax.roll_stiffness = roll_stiffness(ch.corner[l].wheel_rate_roll, ch.corner[r].wheel_rate_roll, ax.track);
    if (!layout.steering_ratio[int(a)]) continue;
    // Steering-wheel angle over the average road-wheel angle, as rates. A mirrored corner's toe
    // at steering s + d is its partner's at -s - d: its rate is the partner's negated.
    std::array<double, 2> rates{};
    for (Side side : {Side::Left, Side::Right}) {
      const auto [from, j] = source(corner_of(a, side));
      rates[int(side)] = from == &car && j == int(corner_of(a, side)) ? from->toe_rate[j] : -from->toe_rate[j];
    }
    ax.steering_ratio = 1 / average_steer_deg(rates[0], rates[1]);
  }
  const auto& need = layout.corner_needed;
  if (need[int(Corner::FL)] && need[int(Corner::RL)])
    ch.wheelbase_left = geo[int(Corner::FL)]->contact.x() - geo[int(Corner::RL)]->contact.x();
  if (need[int(Corner::FR)] && need[int(Corner::RR)])
    ch.wheelbase_right = geo[int(Corner::FR)]->contact.x() - geo[int(Corner::RR)]->contact.x();
  for (Side s : {Side::Left, Side::Right})
    if (layout.pitch_centre[int(s)])
      ch.pitch_centre[int(s)] =
          kinematic_centre(*geo[int(corner_of(Axle::Front, s))], *geo[int(corner_of(Axle::Rear, s))], 0);
  // With a load no axle is mirrored: every solved corner is the car's own.
  const BodyPose body = body_pose(car.state, car.axes);
  for (Axle a : kAxles) {
    if (!load || !layout.axle_forces[int(a)]) continue;
    const std::array<int, 2> sides{int(corner_of(a, Side::Left)), int(corner_of(a, Side::Right))};
    std::array<CornerInput, 4> in{};
    for (int i : sides) in[i] = corner_input(model.corner(Corner(i)), body, car.state);
    std::array<CornerForces, 4> f;
    axle_forces(model, a, body, car.pose, car.report, in, *load, f);
    for (int i : sides) {
      if (!f[i].problem.empty()) {
        SweepFailure x;
        x.forces = f[i].problem;
        return as(Corner(i), x);
      }
      ch.link_force_max[i] = 0;
      for (std::size_t k = 0; k < f[i].members.count; ++k) {
        const MemberForce& m = f[i].members.item[k];
        ch.member_force[i][k] = m.force;
        if (m.name != "spring" && m.name != "damper") ch.link_force_max[i] = std::max(ch.link_force_max[i], std::abs(m.force));
      }
    }
  }
  // A solid axle's forces: link_force_max of a wheel is the largest of its side's links and the
  // central ones.
  for (Axle a : kAxles) {
    if (!load || !layout.solid_needed[int(a)]) continue;
    const std::array<Corner, 2> wheel{corner_of(a, Side::Left), corner_of(a, Side::Right)};
    const SolidAxleForces f = solid_axle_forces(*model.solid_axle(a), ground_input(body), car.solid_pose[int(a)], body,
                                                {(*load)[int(wheel[0])], (*load)[int(wheel[1])]});
    if (!f.problem.empty()) {
      SweepFailure x;
      x.solid_axle = f.problem;
      return as(wheel[0], x);
    }
    for (Corner c : wheel) ch.link_force_max[int(c)] = 0;
    for (std::size_t k = 0; k < f.members.count; ++k) {
      const AxleMemberForce& m = f.members.item[k];
      ch.solid_force[int(a)][k] = m.force;
      if (m.name == "spring") continue;
      for (Corner c : wheel)
        if (m.where == corner_name(c) || m.where == axle_name(a))
          ch.link_force_max[int(c)] = std::max(ch.link_force_max[int(c)], std::abs(m.force));
    }
  }
  for (Axle a : kAxles)
    if (layout.solid_needed[int(a)])
      ch.solid[int(a)] = solid_axle_channels(*model.solid_axle(a), ground_input(body), car.solid_pose[int(a)], body,
                                             car.solid_report[int(a)], model.wheelbase(), model.vehicle());
  write_row(layout, input, ch, geo, row);
  return std::nullopt;
}

}  // namespace

void run_sweep(const Model& model, const SweepSpec& spec, const SweepOptions& opt,
               SweepResult& out) {
  spec.validate();
  opt.validate();
  if ((spec.instant_roll || spec.instant_pitch) && !(model.has(Axle::Front) && model.has(Axle::Rear))) {
    const Axle other = model.has(Axle::Front) ? Axle::Rear : Axle::Front;
    throw std::invalid_argument(fmt::format(
        "the instantaneous {} axis needs both axles' corners (it runs through front and rear centres); this model has "
        "{}: give a fixed axis",
        spec.instant_roll ? "roll" : "pitch",
        model.solid_axle(other) ? fmt::format("a solid {} axle, which has no corners", axle_name(other))
                                : fmt::format("only the {} axle", axle_name(model.has(Axle::Front) ? Axle::Front : Axle::Rear))));
  }
  if (out.layout.columns.empty() || out.layout.positions != opt.positions ||
      out.layout.columns[0] != motion_column(spec.swept) || out.layout.selection != opt.columns ||
      out.layout.forces != opt.load.has_value())
    out.layout = ChannelLayout::make(model, spec.swept, opt.positions, opt.columns, opt.load.has_value());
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
  car.axes = MotionAxes::defaults(model);
  if (spec.roll_axis) car.axes.roll = *spec.roll_axis;
  if (spec.pitch_axis) car.axes.pitch = *spec.pitch_axis;
  const Plan how = plan(model, spec, car.axes, opt, out.layout);
  out.mirrored = how.mirror;
  std::size_t lo = start, hi = start;  // solved rows: [lo, hi)
  auto fail = [&](double value, SweepFailure f) {
    f.motion = spec.swept;
    f.value = value;
    out.failures.push_back(f);
  };
  // Writes row i of `car`, already moved there (`mirror` at the mirrored state); false on failure.
  auto write = [&](std::size_t i, Car& car, const Car& mirror) {
    const double v = spec.value(i);
    const Failure f = record(model, out.layout, how, car, mirror, opt.load, v, &out.values[i * width]);
    if (f) fail(v, *f);
    return !f;
  };
  auto step_to = [&](std::size_t i, Car& car) {
    move_to(model, spec, opt, out.layout, how, car, state_at(spec.value(i)));
    return write(i, car, car);
  };
  // About an instantaneous axis the first step starts from the axes of the static position.
  if (spec.instant_roll || spec.instant_pitch) move_to(model, spec, opt, out.layout, how, car, MotionState{});
  if (car.failed) fail(spec.value(start), *car.failed);
  else if (step_to(start, car)) {
    hi = start + 1;
    if (how.opposite) {
      // Both ways in step: each row's right corners are the other's left ones mirrored.
      Car down = car;
      for (std::size_t k = 1; start + k < n; ++k) {
        move_to(model, spec, opt, out.layout, how, car, state_at(spec.value(start + k)));
        move_to(model, spec, opt, out.layout, how, down, state_at(spec.value(start - k)));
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

SolvedCar solve_car(const Model& model, const MotionState& state, const SweepOptions& opt) {
  opt.validate();
  const SweepSpec spec{Motion::Heave, 0, 0, 1, state, {}, {}};
  spec.validate();
  ChannelLayout layout;  // no column: no geometry, no toe rates; every solid axle
  for (Axle a : kAxles) layout.solid_needed[int(a)] = model.solid_axle(a) != nullptr;
  Plan every;
  for (Corner c : kCorners) every.solve[int(c)] = model.has(axle_of(c));
  Car car;
  car.axes = MotionAxes::defaults(model);
  move_to(model, spec, opt, layout, every, car, state);
  SolvedCar out;
  out.state = state;
  out.body = body_pose(state, car.axes);
  out.pose = car.pose;
  out.report = car.report;
  out.solid_pose = car.solid_pose;
  out.solid_report = car.solid_report;
  for (Corner c : kCorners)
    if (model.has(axle_of(c))) out.input[int(c)] = corner_input(model.corner(c), out.body, state);
  out.failure = car.failed;  // its motion and value do not apply: the state is `state`
  return out;
}

}  // namespace hardpoint
