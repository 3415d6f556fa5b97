#pragma once
// Replacement: how offspring enter the population (thesis 2.7.4.4, NSGA-II).
#include <algorithm>
#include <cstddef>
#include <variant>
#include <vector>

#include "genetic/nsga3.hpp"
#include "genetic/operator.hpp"
#include "genetic/population.hpp"
#include "genetic/random.hpp"

namespace genetic {

// Buffers a replacement may use, kept by the engine between generations.
template <std::size_t D>
struct ReplacementScratch {
  Population<D> merged;
  std::vector<std::size_t> order, front;
  Nsga3Scratch nsga3;
};

namespace detail {

// Offspring take the places of the worst of pop by `ordering`.
template <std::size_t D>
void replace_worst(Population<D>& pop, const Population<D>& offspring, Ordering ordering,
                   ReplacementScratch<D>& scratch) {
  const std::size_t n = pop.size(), count = offspring.size();
  sort_best_first(pop, ordering, scratch.order);
  for (std::size_t k = 0; k < count; ++k) pop.copy_from(offspring, k, scratch.order[n - count + k]);
}

// Merges pop and offspring into scratch.merged, ranks it and sorts it best first by Pareto rank
// into scratch.order; returns where the front holding place pop.size() - 1 begins and ends.
template <std::size_t D>
std::pair<std::size_t, std::size_t> merge_fronts(const Population<D>& pop, const Population<D>& offspring,
                                                 Ranker& rank, ReplacementScratch<D>& scratch) {
  const std::size_t n = pop.size(), count = offspring.size();
  auto& merged = scratch.merged;
  auto& order = scratch.order;
  merged.loci = pop.loci;
  merged.objectives = pop.objectives;
  merged.constraints = pop.constraints;
  merged.resize(n + count);
  for (std::size_t i = 0; i < n; ++i) merged.copy_from(pop, i, i);
  for (std::size_t i = 0; i < count; ++i) merged.copy_from(offspring, i, n + i);
  rank(merged);
  sort_best_first(merged, Ordering::pareto, order);
  const std::size_t last_rank = merged.rank[order[n - 1]];
  std::size_t first = n - 1, end = n;
  while (first > 0 && merged.rank[order[first - 1]] == last_rank) --first;
  while (end < order.size() && merged.rank[order[end]] == last_rank) ++end;
  return {first, end};
}

}  // namespace detail

// Generational, steady-state and elitist replacement put the offspring in the places of the
// worst parents by the run's ordering (see replace()); the others define their own replace().

// Offspring replace the whole population.
struct Generational {
  static constexpr std::string_view name = "generational";
  static constexpr auto parameters() { return std::tuple{}; }
  void validate(std::size_t) const {}
  template <std::size_t D>
  std::size_t offspring(const Population<D>& pop) const { return pop.size(); }
};

// The `size` worst are replaced.
struct SteadyState {
  static constexpr std::string_view name = "steady_state";
  std::size_t size = 1;
  static constexpr auto parameters() { return std::tuple{Parameter{"size", &SteadyState::size}}; }
  void validate(std::size_t population) const {
    require(size >= 1 && size <= population, "replacement.size", up_to(population), size);
  }
  template <std::size_t D>
  std::size_t offspring(const Population<D>&) const { return size; }
};

// The `size` best parents are kept, all others replaced.
struct Elitist {
  static constexpr std::string_view name = "elitist";
  std::size_t size = 1;
  static constexpr auto parameters() { return std::tuple{Parameter{"size", &Elitist::size}}; }
  void validate(std::size_t population) const {
    require(size < population, "replacement.size", "below population_size for elitist", size);
  }
  template <std::size_t D>
  std::size_t offspring(const Population<D>& pop) const { return pop.size() - size; }
};

// The parents of the first `size` Pareto ranks are kept, at most population_size - 1 of them so
// that every generation has at least one offspring.
struct RankedReplacement {
  static constexpr std::string_view name = "ranked";
  std::size_t size = 1;
  static constexpr auto parameters() { return std::tuple{Parameter{"size", &RankedReplacement::size}}; }
  void validate(std::size_t) const { require(size >= 1, "replacement.size", "at least 1", size); }
  template <std::size_t D>
  std::size_t offspring(const Population<D>& pop) const {
    const auto kept = static_cast<std::size_t>(
        std::count_if(pop.rank.begin(), pop.rank.end(), [&](std::size_t r) { return r <= size; }));
    return pop.size() - std::min(kept, pop.size() - 1);
  }
  template <std::size_t D>
  void replace(Population<D>& pop, const Population<D>& offspring, Ordering, Ranker&,
               ReplacementScratch<D>& scratch, Random&) const {
    detail::replace_worst(pop, offspring, Ordering::pareto, scratch);
  }
};

// NSGA-II: parents and offspring merged; whole fronts kept in rank order, the front that does
// not fit pruned one most-crowded individual at a time.
struct Nsga2 {
  static constexpr std::string_view name = "nsga2";
  static constexpr auto parameters() { return std::tuple{}; }
  void validate(std::size_t) const {}
  template <std::size_t D>
  std::size_t offspring(const Population<D>& pop) const { return pop.size(); }
  template <std::size_t D>
  void replace(Population<D>& pop, const Population<D>& offspring, Ordering, Ranker& rank,
               ReplacementScratch<D>& scratch, Random&) const {
    const auto [first, end] = detail::merge_fronts(pop, offspring, rank, scratch);
    auto& order = scratch.order;
    const std::size_t n = pop.size();
    scratch.front.assign(order.begin() + first, order.begin() + end);
    rank.prune(scratch.merged, scratch.front, n - first);
    std::copy(scratch.front.begin(), scratch.front.end(), order.begin() + first);
    for (std::size_t i = 0; i < n; ++i) pop.copy_from(scratch.merged, order[i], i);
  }
};

// NSGA-III (Deb and Jain 2014): as NSGA-II, but the front that does not fit is thinned by
// niching around reference directions (genetic/nsga3.hpp) instead of by crowding, which keeps
// the spread on fronts of many objectives. divisions 0: the most divisions that give at most
// population_size directions; inner_divisions > 0 adds the paper's inner layer.
struct Nsga3 {
  static constexpr std::string_view name = "nsga3";
  std::size_t divisions = 0;
  std::size_t inner_divisions = 0;
  static constexpr auto parameters() {
    return std::tuple{Parameter{"divisions", &Nsga3::divisions}, Parameter{"inner_divisions", &Nsga3::inner_divisions}};
  }
  void validate(std::size_t) const {
    require(divisions <= 10000, "replacement.divisions", "0 (automatic) to 10000", divisions);
    require(inner_divisions <= 10000, "replacement.inner_divisions", "0 (none) to 10000", inner_divisions);
  }
  template <std::size_t D>
  std::size_t offspring(const Population<D>& pop) const { return pop.size(); }
  template <std::size_t D>
  void replace(Population<D>& pop, const Population<D>& offspring, Ordering, Ranker& rank,
               ReplacementScratch<D>& scratch, Random& random) const {
    const auto [first, end] = detail::merge_fronts(pop, offspring, rank, scratch);
    const std::size_t n = pop.size();
    auto& s = scratch.nsga3;
    if (s.directions.empty() || s.objectives != pop.objectives || s.divisions != divisions ||
        s.inner_divisions != inner_divisions) {
      std::size_t p = std::max<std::size_t>(divisions, 1);
      if (divisions == 0)
        while (p < 10000 && reference_direction_count(pop.objectives, p + 1) <= n) ++p;
      s.directions = reference_directions(pop.objectives, p, inner_divisions);
      s.objectives = pop.objectives, s.divisions = divisions, s.inner_divisions = inner_divisions;
    }
    nsga3_survivors(scratch.merged, std::span(scratch.order).first(end), first, n, s.directions, random, s);
    for (std::size_t i = 0; i < n; ++i) pop.copy_from(scratch.merged, scratch.order[i], i);
  }
};

using Replacement = std::variant<Generational, SteadyState, Elitist, RankedReplacement, Nsga2, Nsga3>;

// How many offspring the next generation needs.
template <std::size_t D>
std::size_t offspring_count(const Population<D>& pop, const Replacement& replacement) {
  return std::visit([&](const auto& r) { return r.offspring(pop); }, replacement);
}

template <std::size_t D>
void replace(Population<D>& pop, const Population<D>& offspring, const Replacement& replacement,
             Ordering ordering, Ranker& rank, ReplacementScratch<D>& scratch, Random& random) {
  std::visit([&](const auto& r) {
    if constexpr (requires { r.replace(pop, offspring, ordering, rank, scratch, random); })
      r.replace(pop, offspring, ordering, rank, scratch, random);
    else
      detail::replace_worst(pop, offspring, ordering, scratch);
  }, replacement);
}

}  // namespace genetic
