#pragma once
// Limits a design must keep (docs/study.md "Constraints"): a channel of one of the study's
// evaluations bounded at every step, at one input value (the static position) or on a
// statistic of its curve, or an objective's fitness bounded instead of minimised. A hard one
// makes a design that breaks it infeasible (the genetic library ranks it by its violation,
// Deb's rules); a soft one adds its penalty times the violation to every objective.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace hardpoint::study {

struct Constraint {
  std::string name;
  std::size_t evaluation = 0;  // index into Study::evaluations (a channel constraint)
  std::string channel;         // a column of that evaluation, e.g. roll_centre_z_rear
  // value: the channel at every step (or at `at`); max_abs: its largest magnitude over the
  // steps; range: its largest minus its least; slope: its derivative along the motion input
  // at `at` (the static position unless given), e.g. camber gain in deg/mm.
  enum class Statistic { value, max_abs, range, slope } statistic = Statistic::value;
  enum class At { every_step, static_position, input } at = At::every_step;
  double input = 0;  // At::input: the motion's input value (one of the evaluation's steps)
  // An objective turned into a constraint: the index (into Study::bounded) of the objective
  // whose fitness (eq. 30) this bounds; the channel fields are then unused.
  std::optional<std::size_t> objective;
  std::optional<double> min, max;
  bool hard = true;
  double penalty = 0;  // soft: added to every objective, times the violation
  double scale = 1;    // the violation (in the channel's unit) is divided by it
};

constexpr auto names(Constraint::Statistic) {
  using S = Constraint::Statistic;
  return std::to_array<std::pair<std::string_view, S>>(
      {{"value", S::value}, {"max_abs", S::max_abs}, {"range", S::range}, {"slope", S::slope}});
}

// How far `value` lies outside [min, max] (0 inside), divided by the constraint's scale.
double violation(const Constraint& c, double value);

// The statistic of a curve (input, channel) for a constraint, at step `at` where it reads one
// step (value at one input, slope); every_step values are bounded one by one instead.
double statistic(Constraint::Statistic s, std::span<const double> input, std::span<const double> channel,
                 std::size_t at);

}  // namespace hardpoint::study
