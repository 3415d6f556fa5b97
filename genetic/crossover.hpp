#pragma once
// Crossover: one child gene from parent genes a and b (thesis 2.7.4.3, plus SBX).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "genetic/operator.hpp"
#include "genetic/random.hpp"
#include "genetic/region.hpp"

namespace genetic {

// The gene of either parent, with equal probability.
struct UniformCrossover {
  static constexpr std::string_view name = "uniform";
  static constexpr auto parameters() { return std::tuple{}; }
  void validate(std::size_t) const {}
  template <std::size_t D>
  Gene<D> cross(const Gene<D>& a, const Gene<D>& b, const Region<D>&, Random& random) const {
    return random.uniform() < 0.5 ? a : b;
  }
};

inline void validate_alpha(double alpha) { require(finite_non_negative(alpha), "crossover.alpha", "finite and >= 0", alpha); }

// Eq. 28 with one u for the whole gene: offspring = midpoint + (v / 2) * alpha * u, along the
// parents' line.
struct BlxLinear {
  static constexpr std::string_view name = "blx_linear";
  double alpha = 2.0;
  static constexpr auto parameters() { return std::tuple{Parameter{"alpha", &BlxLinear::alpha}}; }
  void validate(std::size_t) const { validate_alpha(alpha); }
  template <std::size_t D>
  Gene<D> cross(const Gene<D>& a, const Gene<D>& b, const Region<D>&, Random& random) const {
    Gene<D> child;
    const double s = 0.5 * alpha * random.uniform(-1.0, 1.0);
    for (std::size_t c = 0; c < D; ++c) child[c] = 0.5 * (a[c] + b[c]) + s * (b[c] - a[c]);
    return child;
  }
};

// Eq. 28 with an independent u per axis (Figure 30).
struct BlxVoluminal {
  static constexpr std::string_view name = "blx_voluminal";
  double alpha = 2.0;
  static constexpr auto parameters() { return std::tuple{Parameter{"alpha", &BlxVoluminal::alpha}}; }
  void validate(std::size_t) const { validate_alpha(alpha); }
  template <std::size_t D>
  Gene<D> cross(const Gene<D>& a, const Gene<D>& b, const Region<D>&, Random& random) const {
    Gene<D> child;
    for (std::size_t c = 0; c < D; ++c)
      child[c] = 0.5 * (a[c] + b[c]) + 0.5 * alpha * random.uniform(-1.0, 1.0) * (b[c] - a[c]);
    return child;
  }
};

// Simulated binary crossover (Deb and Agrawal 1995, bounded by the region's box); each
// coordinate recombined with probability 1/2, as in NSGA-II.
struct Sbx {
  static constexpr std::string_view name = "sbx";
  double eta = 15.0;  // distribution index
  static constexpr auto parameters() { return std::tuple{Parameter{"eta", &Sbx::eta}}; }
  void validate(std::size_t) const { require(finite_non_negative(eta), "crossover.eta", "finite and >= 0", eta); }
  template <std::size_t D>
  Gene<D> cross(const Gene<D>& a, const Gene<D>& b, const Region<D>& region, Random& random) const {
    Gene<D> child;
    for (std::size_t c = 0; c < D; ++c)
      child[c] = random.uniform() < 0.5 ? coordinate(a[c], b[c], region.lower()[c], region.upper()[c], random) : a[c];
    return child;
  }
  // One of the two children of the classic operator, chosen at random.
  double coordinate(double x1, double x2, double lo, double hi, Random& random) const {
    const double y1 = std::min(x1, x2), y2 = std::max(x1, x2);
    if (y2 - y1 < 1e-14) return x1;
    const double u = random.uniform();
    const bool lower_child = random.uniform() < 0.5;
    const double beta = 1.0 + 2.0 * (lower_child ? y1 - lo : hi - y2) / (y2 - y1);
    const double spread = 2.0 - std::pow(beta, -(eta + 1.0));
    const double betaq = u <= 1.0 / spread ? std::pow(u * spread, 1.0 / (eta + 1.0))
                                           : std::pow(1.0 / (2.0 - u * spread), 1.0 / (eta + 1.0));
    const double c = lower_child ? 0.5 * (y1 + y2 - betaq * (y2 - y1)) : 0.5 * (y1 + y2 + betaq * (y2 - y1));
    return std::clamp(c, lo, hi);
  }
};

// The genomes differential evolution draws beside its target: three other members of the
// population, distinct, and the population's best (the engine draws them, ga.hpp).
template <std::size_t D>
struct Donors {
  std::span<const Gene<D>> best, r0, r1, r2;
};

// Differential evolution's variation (Storn and Price 1997) of a whole genome, the first parent
// being its target: the mutant v = r0 + best (x_best - r0) + f (r1 - r2) (best 0: DE/rand/1,
// 1: DE/best/1, between: DE/rand-to-best/1), and the child takes each coordinate from v with
// probability cr, else from the target; one coordinate, drawn first, always from v (binomial
// crossover), so that the child differs from its target.
struct DifferentialEvolution {
  static constexpr std::string_view name = "de";
  double f = 0.5;
  double cr = 0.9;
  double best = 0.0;
  static constexpr auto parameters() {
    return std::tuple{Parameter{"f", &DifferentialEvolution::f}, Parameter{"cr", &DifferentialEvolution::cr},
                      Parameter{"best", &DifferentialEvolution::best}};
  }
  void validate(std::size_t population) const {
    require(f >= 0.0 && f <= 2.0, "crossover.f", "in [0, 2]", f);  // false for NaN
    require(cr >= 0.0 && cr <= 1.0, "crossover.cr", "in [0, 1]", cr);
    require(best >= 0.0 && best <= 1.0, "crossover.best", "in [0, 1]", best);
    require(population >= 4, "population_size", "at least 4 for crossover de (a target and three donors)", population);
  }
  template <std::size_t D>
  void vary(std::span<const Gene<D>> target, const Donors<D>& d, Random& random, std::span<Gene<D>> child) const {
    const std::size_t forced = random.below(target.size() * D);
    for (std::size_t l = 0; l < target.size(); ++l)
      for (std::size_t c = 0; c < D; ++c) {
        const bool mutant = l * D + c == forced || random.uniform() < cr;
        child[l][c] = mutant ? d.r0[l][c] + best * (d.best[l][c] - d.r0[l][c]) + f * (d.r1[l][c] - d.r2[l][c])
                             : target[l][c];
      }
  }
};

using Crossover = std::variant<UniformCrossover, BlxLinear, BlxVoluminal, Sbx, DifferentialEvolution>;

// One child gene of a gene-wise crossover (every alternative but DifferentialEvolution, which
// varies whole genomes: make_child).
template <std::size_t D>
Gene<D> cross(const Gene<D>& a, const Gene<D>& b, const Region<D>& region, const Crossover& crossover,
              Random& random) {
  return std::visit([&](const auto& c) -> Gene<D> {
    if constexpr (std::is_same_v<std::decay_t<decltype(c)>, DifferentialEvolution>)
      throw std::logic_error("genetic: crossover de varies whole genomes, not one gene");
    else
      return c.cross(a, b, region, random);
  }, crossover);
}

}  // namespace genetic
