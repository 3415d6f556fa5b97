#pragma once
// Named operator setups for the test problems (ga-problems --setup NAME).
#include <algorithm>
#include <stdexcept>
#include <string>
#include <string_view>

#include "genetic/options.hpp"
#include "genetic/problems/benchmarks.hpp"

namespace genetic::problems {

// Issue 3's budget: population 100 (92 for the 3-objective DTLZ) and 25,000 evaluations
// (36,800 for DTLZ1, 23,000 for DTLZ2), the initial population included.
inline std::size_t default_evaluations(const Benchmark& problem) {
  return problem.name() == "dtlz1" ? 36800 : problem.name() == "dtlz2" ? 23000 : 25000;
}

// nsga2 (the recommended setup): binary crowded tournament, SBX (eta 20, always),
// polynomial mutation (eta 20, one variable in n), parents and offspring merged by rank and
// crowding. thesis: the case-study operators of Table 19 (ranked selection of the first rank,
// steady-state replacement of half the population, voluminal BLX alpha 2, Gaussian mutation
// of 5 % of the genes) with sigma 2 % of the widest variable range, as 2 mm is of the
// suspension design space. thesis_pareto: the same, but steady-state replacement removes the
// worst by Pareto rank and crowding instead of by overall fitness.
inline Options setup(std::string_view name, const Benchmark& problem) {
  Options o;
  o.population_size = problem.objective_count() == 3 ? 92 : 100;
  o.max_generations = 0;
  o.max_evaluations = default_evaluations(problem);
  if (name == "nsga2") {
    o.ordering = Ordering::pareto;
    o.selection = Tournament{.size = 2 * o.population_size, .tournament = 2};
    o.replacement = Nsga2{};
    o.crossover = Sbx{.eta = 20.0};
    o.crossover_rate = 1.0;
    o.mutation = PolynomialMutation{.eta = 20.0};
    o.mutation_rate = 1.0 / static_cast<double>(problem.loci().size());
    return o;
  }
  if (name == "thesis" || name == "thesis_pareto") {
    double widest = 0.0;
    for (const auto& locus : problem.loci())
      widest = std::max(widest, locus.region.upper()[0] - locus.region.lower()[0]);
    o.ordering = name == "thesis" ? Ordering::overall : Ordering::pareto;
    o.selection = RankedSelection{.ranks = 1};
    o.replacement = SteadyState{.size = o.population_size / 2};
    o.crossover = BlxVoluminal{.alpha = 2.0};
    o.mutation = GaussianMutation{.sigma = 0.02 * widest};
    o.mutation_rate = 0.05;
    return o;
  }
  throw std::invalid_argument("unknown setup '" + std::string(name) +
                              "'; valid: nsga2, thesis, thesis_pareto");
}

}  // namespace genetic::problems
