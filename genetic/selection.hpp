#pragma once
// Selection for reproduction (thesis 2.7.4.2): the group offspring draw their parents from.
#include <algorithm>
#include <cstddef>
#include <span>
#include <variant>
#include <vector>

#include "genetic/operator.hpp"
#include "genetic/population.hpp"
#include "genetic/random.hpp"

namespace genetic {

// The `size` best by the run's ordering.
struct Truncation {
  static constexpr std::string_view name = "truncation";
  std::size_t size = 10;
  static constexpr auto parameters() { return std::tuple{Parameter{"size", &Truncation::size}}; }
  void validate(std::size_t population) const { require(size >= 1 && size <= population, "selection.size", up_to(population), size); }
  template <std::size_t D>
  void select(const Population<D>&, Ordering, std::span<const std::size_t> order, Random&,
              std::vector<std::size_t>& group) const {
    group.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(size));
  }
};

// `size` winners (any number) of tournaments among `tournament` contestants drawn with
// replacement. Consecutive winners mate (NSGA-II's mating).
struct Tournament {
  static constexpr std::string_view name = "tournament";
  std::size_t size = 10;
  std::size_t tournament = 2;
  static constexpr auto parameters() {
    return std::tuple{Parameter{"size", &Tournament::size}, Parameter{"tournament", &Tournament::tournament}};
  }
  void validate(std::size_t population) const {
    require(size >= 1, "selection.size", "at least 1", size);
    require(tournament >= 1 && tournament <= population, "selection.tournament", up_to(population), tournament);
  }
  template <std::size_t D>
  void select(const Population<D>& pop, Ordering ordering, std::span<const std::size_t>, Random& random,
              std::vector<std::size_t>& group) const {
    for (std::size_t w = 0; w < size; ++w) {
      std::size_t winner = random.below(pop.size());
      for (std::size_t c = 1; c < tournament; ++c) {
        const std::size_t contestant = random.below(pop.size());
        if (better(pop, ordering, contestant, winner)) winner = contestant;
      }
      group.push_back(winner);
    }
  }
};

// Every individual of the first `ranks` Pareto ranks. Deb's rules give each distinct violation
// a rank of its own, so while few designs are feasible those ranks hold one or two designs and
// every child would descend from them: for a problem with constraints, while fewer than `fill`
// individuals are feasible, the group is filled up to `fill` by the constrained order (least
// violation first; a failed evaluation never joins). 0 turns the fill off; an unconstrained
// problem is unaffected.
struct RankedSelection {
  static constexpr std::string_view name = "ranked";
  std::size_t ranks = 1;
  std::size_t fill = 10;
  static constexpr auto parameters() {
    return std::tuple{Parameter{"ranks", &RankedSelection::ranks}, Parameter{"fill", &RankedSelection::fill}};
  }
  void validate(std::size_t) const { require(ranks >= 1, "selection.ranks", "at least 1", ranks); }
  template <std::size_t D>
  void select(const Population<D>& pop, Ordering, std::span<const std::size_t> order, Random&,
              std::vector<std::size_t>& group) const {
    std::size_t feasible = 0;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      if (pop.rank[i] <= ranks) group.push_back(i);  // never empty: rank 1 always exists
      feasible += pop.feasible[i];
    }
    if (pop.constraints == 0 || feasible >= fill) return;
    for (std::size_t i : order) {  // best first: the feasible, then by violation, the failed last
      if (group.size() >= fill || !pop.evaluated[i]) break;
      if (pop.rank[i] > ranks) group.push_back(i);
    }
  }
};

using Selection = std::variant<Truncation, Tournament, RankedSelection>;

// The reproduction group. `order` is the population sorted best first by `ordering`.
template <std::size_t D>
void select_parents(const Population<D>& pop, const Selection& selection, Ordering ordering,
                    std::span<const std::size_t> order, Random& random, std::vector<std::size_t>& group) {
  group.clear();
  std::visit([&](const auto& s) { s.select(pop, ordering, order, random, group); }, selection);
}

}  // namespace genetic
