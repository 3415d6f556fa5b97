#pragma once
// Mutation of one gene: every coordinate moves (the rate, whether a gene mutates at all, is
// the run's; see make_child).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <variant>

#include "genetic/operator.hpp"
#include "genetic/random.hpp"
#include "genetic/region.hpp"

namespace genetic {

// A uniform step inside the hyper-cube of half edge `half_width`.
struct UniformMutation {
  static constexpr std::string_view name = "uniform";
  double half_width = 1.0;
  static constexpr auto parameters() { return std::tuple{Parameter{"half_width", &UniformMutation::half_width}}; }
  void validate(std::size_t) const {
    require(finite_non_negative(half_width), "mutation.half_width", "finite and >= 0", half_width);
  }
  template <std::size_t D>
  void mutate(Gene<D>& gene, const Region<D>&, Random& random) const {
    for (double& x : gene) x += random.uniform(-half_width, half_width);
  }
};

// A normal step of standard deviation `sigma` per coordinate, problem units.
struct GaussianMutation {
  static constexpr std::string_view name = "gaussian";
  double sigma = 1.0;
  static constexpr auto parameters() { return std::tuple{Parameter{"sigma", &GaussianMutation::sigma}}; }
  void validate(std::size_t) const { require(finite_non_negative(sigma), "mutation.sigma", "finite and >= 0", sigma); }
  template <std::size_t D>
  void mutate(Gene<D>& gene, const Region<D>&, Random& random) const {
    for (double& x : gene) x += sigma * random.normal();
  }
};

// Polynomial mutation (Deb and Goyal 1996, bounded by the region's box).
struct PolynomialMutation {
  static constexpr std::string_view name = "polynomial";
  double eta = 20.0;  // distribution index
  static constexpr auto parameters() { return std::tuple{Parameter{"eta", &PolynomialMutation::eta}}; }
  void validate(std::size_t) const { require(finite_non_negative(eta), "mutation.eta", "finite and >= 0", eta); }
  template <std::size_t D>
  void mutate(Gene<D>& gene, const Region<D>& region, Random& random) const {
    for (std::size_t c = 0; c < D; ++c) gene[c] = coordinate(gene[c], region.lower()[c], region.upper()[c], random);
  }
  double coordinate(double x, double lo, double hi, Random& random) const {
    if (hi <= lo) return x;
    const double d1 = (x - lo) / (hi - lo), d2 = (hi - x) / (hi - lo);
    const double u = random.uniform();
    const double power = 1.0 / (eta + 1.0);
    const double dq =
        u < 0.5 ? std::pow(2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, eta + 1.0), power) - 1.0
                : 1.0 - std::pow(2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, eta + 1.0), power);
    return std::clamp(x + dq * (hi - lo), lo, hi);
  }
};

using Mutation = std::variant<UniformMutation, GaussianMutation, PolynomialMutation>;

}  // namespace genetic
