#pragma once
// Flat population storage, overall fitness (thesis eq. 31, or another Overall), Pareto ranks
// by fast non-dominated sorting and crowding distance (Deb et al. 2002), constrained by Deb's
// feasibility rules (2000): feasible before infeasible, infeasible by total violation.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "genetic/overall.hpp"
#include "genetic/region.hpp"

namespace genetic {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

// How individuals are compared by truncation, tournament, steady-state and elitist operators.
// overall: the mean of the objectives (thesis eq. 31). pareto: Pareto rank, ties broken by
// crowding distance (NSGA-II's crowded comparison).
enum class Ordering { overall, pareto };
constexpr auto names(Ordering) {
  return std::to_array<std::pair<std::string_view, Ordering>>(
      {{"overall", Ordering::overall}, {"pareto", Ordering::pareto}});
}

// Individual-major flat arrays: individual i owns genes [i * loci, (i + 1) * loci), objective
// values [i * objectives, (i + 1) * objectives) and constraint values [i * constraints, ...).
// A constraint value g is satisfied at g <= 0; the total violation is the sum of max(0, g).
// An individual whose evaluation failed (the problem's EvaluationError, or a non-finite value)
// is not `evaluated`: infinite objectives, fitness and violation. `feasible`: evaluated with no
// violation. assess() derives fitness, violation and feasible from the evaluation.
template <std::size_t D>
struct Population {
  std::size_t loci = 0;
  std::size_t objectives = 0;
  std::size_t constraints = 0;
  std::vector<Gene<D>> genes;
  std::vector<double> objective_values;
  std::vector<double> constraint_values;
  std::vector<double> fitness;    // overall fitness (Overall: the mean of the objectives by default)
  std::vector<double> violation;  // total constraint violation: 0 feasible, infinity not evaluated
  std::vector<std::size_t> rank;  // Pareto rank, 1 = non-dominated; infeasible ones after, by violation
  std::vector<double> crowding;   // crowding distance inside the rank
  std::vector<std::uint8_t> evaluated;
  std::vector<std::uint8_t> feasible;

  std::size_t size() const { return fitness.size(); }
  void resize(std::size_t n) {
    genes.resize(n * loci);
    objective_values.resize(n * objectives);
    constraint_values.resize(n * constraints);
    fitness.resize(n);
    violation.resize(n);
    rank.resize(n);
    crowding.resize(n);
    evaluated.resize(n);
    feasible.resize(n);
  }
  // An empty population of the same shape.
  Population shape() const {
    Population p;
    p.loci = loci, p.objectives = objectives, p.constraints = constraints;
    return p;
  }
  std::span<Gene<D>> genome(std::size_t i) { return {genes.data() + i * loci, loci}; }
  std::span<const Gene<D>> genome(std::size_t i) const { return {genes.data() + i * loci, loci}; }
  std::span<double> objectives_of(std::size_t i) {
    return {objective_values.data() + i * objectives, objectives};
  }
  std::span<const double> objectives_of(std::size_t i) const {
    return {objective_values.data() + i * objectives, objectives};
  }
  std::span<double> constraints_of(std::size_t i) {
    return {constraint_values.data() + i * constraints, constraints};
  }
  std::span<const double> constraints_of(std::size_t i) const {
    return {constraint_values.data() + i * constraints, constraints};
  }
  // Copies src's individual i (its evaluation and what assess() derived from it) into slot j.
  void copy_from(const Population& src, std::size_t i, std::size_t j) {
    std::copy_n(src.genes.begin() + i * loci, loci, genes.begin() + j * loci);
    std::copy_n(src.objective_values.begin() + i * objectives, objectives,
                objective_values.begin() + j * objectives);
    std::copy_n(src.constraint_values.begin() + i * constraints, constraints,
                constraint_values.begin() + j * constraints);
    evaluated[j] = src.evaluated[i];
    fitness[j] = src.fitness[i];
    violation[j] = src.violation[i];
    feasible[j] = src.feasible[i];
  }
  // Appends src's individual i.
  void push_back(const Population& src, std::size_t i) {
    resize(size() + 1);
    copy_from(src, i, size() - 1);
  }
};

// The total violation of constraint values (g <= 0 satisfied).
inline double total_violation(std::span<const double> constraints) {
  double v = 0.0;
  for (double g : constraints) v += std::max(g, 0.0);
  return v;
}

// Fitness, violation and feasibility of every individual from its evaluation.
template <std::size_t D>
void assess(Population<D>& pop, const Overall& overall) {
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const bool ok = pop.evaluated[i];
    pop.fitness[i] = ok ? overall(pop.objectives_of(i)) : infinity;
    pop.violation[i] = ok ? total_violation(pop.constraints_of(i)) : infinity;
    pop.feasible[i] = ok && pop.violation[i] == 0.0;
  }
}

// a Pareto-dominates b (minimisation): no worse everywhere, better somewhere.
inline bool dominates(std::span<const double> a, std::span<const double> b) {
  bool better = false;
  for (std::size_t m = 0; m < a.size(); ++m) {
    if (a[m] > b[m]) return false;
    better |= a[m] < b[m];
  }
  return better;
}

// Computes fitness, rank and crowding of every individual from its evaluation (assess()).
// The feasible ones are sorted into non-dominated fronts 1..R; the infeasible ones follow,
// one rank per distinct total violation, least first (Deb's constrained domination: a
// feasible individual dominates every infeasible one, an infeasible one every other of larger
// violation), and those not evaluated share the last rank. Keeps its buffers between calls so
// the generation loop does not allocate.
class Ranker {
 public:
  explicit Ranker(Overall overall = {}) : overall_(std::move(overall)) {}
  const Overall& overall() const { return overall_; }

  template <std::size_t D>
  void operator()(Population<D>& pop) {
    const std::size_t n = pop.size();
    assess(pop, overall_);

    feasible_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (pop.feasible[i]) feasible_.push_back(i);
    const std::size_t f = feasible_.size();
    dominated_by_.assign(f, 0);
    dominates_.resize(f);
    for (auto& d : dominates_) d.clear();
    for (std::size_t a = 0; a < f; ++a)
      for (std::size_t b = a + 1; b < f; ++b) {
        const auto oa = pop.objectives_of(feasible_[a]);
        const auto ob = pop.objectives_of(feasible_[b]);
        if (dominates(oa, ob)) {
          dominates_[a].push_back(b);
          ++dominated_by_[b];
        } else if (dominates(ob, oa)) {
          dominates_[b].push_back(a);
          ++dominated_by_[a];
        }
      }

    front_.clear();
    for (std::size_t a = 0; a < f; ++a)
      if (dominated_by_[a] == 0) front_.push_back(a);
    std::size_t rank = 0;
    while (!front_.empty()) {
      ++rank;
      next_.clear();
      members_.clear();
      for (std::size_t a : front_) {
        members_.push_back(feasible_[a]);
        pop.rank[feasible_[a]] = rank;
        for (std::size_t b : dominates_[a])
          if (--dominated_by_[b] == 0) next_.push_back(b);
      }
      crowd(pop, members_);
      std::swap(front_, next_);
    }
    ranks_ = rank;
    infeasible_.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (!pop.feasible[i]) infeasible_.push_back(i);
    std::sort(infeasible_.begin(), infeasible_.end(), [&](std::size_t a, std::size_t b) {
      return pop.violation[a] < pop.violation[b] || (pop.violation[a] == pop.violation[b] && a < b);
    });
    for (std::size_t k = 0; k < infeasible_.size(); ++k) {
      const std::size_t i = infeasible_[k];
      rank += k == 0 || pop.violation[i] != pop.violation[infeasible_[k - 1]];
      pop.rank[i] = rank;
      pop.crowding[i] = 0.0;
    }
  }

  // Number of Pareto ranks among the feasible individuals at the last call.
  std::size_t ranks() const { return ranks_; }

  // Reduces `members` (one front of pop) to `keep` individuals by removing the most crowded
  // one at a time and updating its neighbours' distances (Kukkonen and Deb 2006): a single
  // crowding sort removes whole clusters at once and leaves gaps, this does not.
  template <std::size_t D>
  void prune(const Population<D>& pop, std::vector<std::size_t>& members, std::size_t keep) {
    link(pop, members);
    const std::size_t k = members.size(), m_count = pop.objectives;
    alive_.assign(k, 1);
    for (std::size_t removed = 0; removed + keep < k; ++removed) {
      std::size_t worst = k;
      for (std::size_t j = 0; j < k; ++j)
        if (alive_[j] && (worst == k || distance_[j] < distance_[worst])) worst = j;
      alive_[worst] = 0;
      for (std::size_t m = 0; m < m_count; ++m) {  // unlink, then refresh both neighbours
        const std::size_t a = previous_[m * k + worst], b = next_in_[m * k + worst];
        if (a != k) next_in_[m * k + a] = b;
        if (b != k) previous_[m * k + b] = a;
      }
      for (std::size_t m = 0; m < m_count; ++m)
        for (std::size_t j : {previous_[m * k + worst], next_in_[m * k + worst]})
          if (j != k) refresh(pop, members, j);
    }
    std::size_t kept = 0;
    for (std::size_t j = 0; j < k; ++j)
      if (alive_[j]) members[kept++] = members[j];
    members.resize(kept);
  }

 private:
  // Crowding distance (Deb et al. 2002) of one front, written to pop.crowding.
  template <std::size_t D>
  void crowd(Population<D>& pop, const std::vector<std::size_t>& members) {
    link(pop, members);
    for (std::size_t j = 0; j < members.size(); ++j) pop.crowding[members[j]] = distance_[j];
  }

  // Links every member to its neighbours along each objective (k: none) and computes all
  // crowding distances.
  template <std::size_t D>
  void link(const Population<D>& pop, const std::vector<std::size_t>& members) {
    const std::size_t k = members.size(), m_count = pop.objectives;
    previous_.resize(m_count * k);
    next_in_.resize(m_count * k);
    spans_.resize(m_count);
    distance_.resize(k);
    sorted_.resize(k);
    for (std::size_t m = 0; m < m_count; ++m) {
      const auto value = [&](std::size_t j) { return pop.objective_values[members[j] * m_count + m]; };
      std::iota(sorted_.begin(), sorted_.end(), std::size_t{0});
      std::sort(sorted_.begin(), sorted_.end(), [&](std::size_t a, std::size_t b) {
        return value(a) < value(b) || (value(a) == value(b) && members[a] < members[b]);
      });
      for (std::size_t p = 0; p < k; ++p) {
        previous_[m * k + sorted_[p]] = p > 0 ? sorted_[p - 1] : k;
        next_in_[m * k + sorted_[p]] = p + 1 < k ? sorted_[p + 1] : k;
      }
      spans_[m] = k > 0 ? value(sorted_.back()) - value(sorted_.front()) : 0.0;
    }
    for (std::size_t j = 0; j < k; ++j) refresh(pop, members, j);
  }

  // The normalised perimeter of the cuboid spanned by member j's neighbours; the extremes of
  // any objective get infinity so they are always kept.
  template <std::size_t D>
  void refresh(const Population<D>& pop, const std::vector<std::size_t>& members, std::size_t j) {
    const std::size_t k = members.size(), m_count = pop.objectives;
    distance_[j] = 0.0;
    for (std::size_t m = 0; m < m_count; ++m) {
      const std::size_t a = previous_[m * k + j], b = next_in_[m * k + j];
      if (a == k || b == k) {
        distance_[j] = infinity;
      } else if (spans_[m] > 0.0) {
        distance_[j] += (pop.objective_values[members[b] * m_count + m] -
                         pop.objective_values[members[a] * m_count + m]) /
                        spans_[m];
      }
    }
  }

  Overall overall_;
  std::vector<std::size_t> feasible_, infeasible_, dominated_by_, front_, next_, members_, previous_, next_in_, sorted_;
  std::vector<double> distance_, spans_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::vector<std::size_t>> dominates_;
  std::size_t ranks_ = 0;
};

// Strict "i is better than j" by Deb's feasibility rules: the smaller total violation first
// (so feasible before infeasible, and a failed evaluation last), then by `ordering`; the index
// breaks remaining ties so every ordering is total and reproducible.
template <std::size_t D>
bool better(const Population<D>& pop, Ordering ordering, std::size_t i, std::size_t j) {
  if (pop.violation[i] != pop.violation[j]) return pop.violation[i] < pop.violation[j];
  if (ordering == Ordering::overall) {
    if (pop.fitness[i] != pop.fitness[j]) return pop.fitness[i] < pop.fitness[j];
  } else {
    if (pop.rank[i] != pop.rank[j]) return pop.rank[i] < pop.rank[j];
    if (pop.crowding[i] != pop.crowding[j]) return pop.crowding[i] > pop.crowding[j];
  }
  return i < j;
}

// Indices of the population, best first.
template <std::size_t D>
void sort_best_first(const Population<D>& pop, Ordering ordering, std::vector<std::size_t>& order) {
  order.resize(pop.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return better(pop, ordering, a, b); });
}

}  // namespace genetic
