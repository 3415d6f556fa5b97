#pragma once
// How the objectives combine into one overall fitness (lower is better): their mean (thesis
// eq. 31, the default), their maximum (minimax), or the augmented weighted Chebyshev distance
// from the ideal point 0 (max_i w_i f_i + rho sum_i w_i f_i: the rho term breaks the ties of
// the maximum, so a design better in one objective and equal in the worst one wins).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "genetic/operator.hpp"

namespace genetic {

struct Overall {
  enum class Kind { mean, max, chebyshev };
  Kind kind = Kind::mean;
  std::vector<double> weights;  // chebyshev: one per objective, >= 0; empty: all 1
  double rho = 1e-4;            // chebyshev: the augmentation

  double operator()(std::span<const double> f) const {
    const double m = static_cast<double>(f.size());
    double sum = 0.0, worst = -std::numeric_limits<double>::infinity();
    switch (kind) {
      case Kind::mean:
        for (double v : f) sum += v / m;
        return sum;
      case Kind::max:
        for (double v : f) worst = std::max(worst, v);
        return worst;
      case Kind::chebyshev:
        for (std::size_t i = 0; i < f.size(); ++i) {
          const double w = weights.empty() ? 1.0 : weights[i];
          worst = std::max(worst, w * f[i]);
          sum += w * f[i];
        }
        return worst + rho * sum;
    }
    return sum;
  }

  // Throws std::invalid_argument naming the field; objectives 0: the count is not known yet.
  void validate(std::size_t objectives = 0) const {
    require(finite_non_negative(rho), "overall.rho", "finite and >= 0", rho);
    for (double w : weights) require(finite_non_negative(w), "overall.weights", "finite and >= 0", w);
    require(weights.empty() || std::any_of(weights.begin(), weights.end(), [](double w) { return w > 0; }),
            "overall.weights", "not all 0", 0);
    require(weights.empty() || kind == Kind::chebyshev, "overall.weights", "given only for chebyshev",
            weights.size());
    if (objectives > 0)
      require(weights.empty() || weights.size() == objectives, "overall.weights",
              "one per objective (" + std::to_string(objectives) + ")", weights.size());
  }
};

constexpr auto names(Overall::Kind) {
  return std::to_array<std::pair<std::string_view, Overall::Kind>>(
      {{"mean", Overall::Kind::mean}, {"max", Overall::Kind::max}, {"chebyshev", Overall::Kind::chebyshev}});
}

}  // namespace genetic
