#include "study/constraints.hpp"

#include <algorithm>
#include <cmath>

namespace hardpoint::study {

double violation(const Constraint& c, double value) {
  double v = 0;
  if (c.min && value < *c.min) v = *c.min - value;
  if (c.max && value > *c.max) v = value - *c.max;
  return v / c.scale;
}

double statistic(Constraint::Statistic s, std::span<const double> input, std::span<const double> channel,
                 std::size_t at) {
  using S = Constraint::Statistic;
  switch (s) {
    case S::value: return channel[at];
    case S::max_abs: {
      double m = 0;
      for (double v : channel) m = std::max(m, std::abs(v));
      return m;
    }
    case S::range: {
      const auto [lo, hi] = std::minmax_element(channel.begin(), channel.end());
      return *hi - *lo;
    }
    case S::slope: {
      // Central difference of the neighbouring steps (one-sided at an end of the sweep).
      const std::size_t a = at > 0 ? at - 1 : at, b = at + 1 < channel.size() ? at + 1 : at;
      return (channel[b] - channel[a]) / (input[b] - input[a]);
    }
  }
  return 0;
}

}  // namespace hardpoint::study
