#pragma once
// Run options: sizes, the operator of each family (a value with its own parameters), rates and
// stop rules.
#include <cstddef>
#include <cstdint>
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

#include "genetic/crossover.hpp"
#include "genetic/mutation.hpp"
#include "genetic/operator.hpp"
#include "genetic/overall.hpp"
#include "genetic/population.hpp"
#include "genetic/replacement.hpp"
#include "genetic/selection.hpp"

namespace genetic {

// Which islands send migrants to which (genetic/islands.hpp): ring, island k - 1 to k;
// fully_connected, every island to every other.
enum class Topology { ring, fully_connected };
constexpr auto names(Topology) {
  return std::to_array<std::pair<std::string_view, Topology>>(
      {{"ring", Topology::ring}, {"fully_connected", Topology::fully_connected}});
}

// Several populations evolving apart (genetic/islands.hpp); one island is the plain run.
struct Islands {
  std::size_t count = 1;                // islands, each a population of population_size
  std::size_t migration_interval = 10;  // generations between migrations (after 10, 20, ...)
  std::size_t migrants = 2;             // the best individuals each island sends at a migration
  Topology topology = Topology::ring;
};

// Independent starts before the run (genetic/ga.hpp, "Restarts"): `count` short runs of
// `evaluations` each, from seeds derived from the run's; the best of them by the constrained
// order is continued with the rest of max_evaluations. count 1 is the plain run.
struct Restarts {
  std::size_t count = 1;
  std::size_t evaluations = 0;
};

struct Options {
  std::size_t population_size = 100;
  std::uint64_t seed = 1;
  std::size_t threads = 1;  // evaluation threads; results do not depend on it

  Overall overall;  // how the objectives combine into the overall fitness (mean: eq. 31)
  Ordering ordering = Ordering::overall;
  Selection selection = Tournament{};
  Replacement replacement = Generational{};
  Crossover crossover = BlxVoluminal{};
  double crossover_rate = 1.0;  // probability that an offspring is a crossover, else a copy
  Mutation mutation = GaussianMutation{};
  double mutation_rate = 0.1;  // probability that a gene is mutated

  // Stop rules; 0 disables a rule. At least one of generations/evaluations/seconds is required.
  std::size_t max_generations = 100;
  std::size_t max_evaluations = 0;  // a generation that would exceed it is not started
  double max_seconds = 0.0;
  std::size_t stall_generations = 0;  // stop when the best overall fitness has not improved

  // The archive (genetic/archive.hpp): at most this many non-dominated feasible designs of all
  // those evaluated; 0 keeps none.
  std::size_t archive_size = 0;

  std::string checkpoint_path;  // written at the end and every checkpoint_every generations
  std::size_t checkpoint_every = 0;

  Islands islands;  // genetic::optimize_islands() only
  Restarts restarts;  // genetic::optimize() only

  // Throws std::invalid_argument naming the first bad field (an operator's as family.key,
  // e.g. selection.tournament).
  void validate() const {
    const std::size_t n = population_size;
    const auto between = [](double x, double lo, double hi) { return x >= lo && x <= hi; };  // false for NaN
    // The upper bounds keep a typo (1e12) from becoming an allocation that cannot succeed.
    require(n >= 2 && n <= 1000000, "population_size", "2 to 1000000", n);
    require(threads >= 1 && threads <= 1024, "threads", "1 to 1024", threads);
    const auto check = [&](const auto& op) { op.validate(n); };
    std::visit(check, selection);
    std::visit(check, replacement);
    std::visit(check, crossover);
    std::visit(check, mutation);
    require(between(crossover_rate, 0, 1), "crossover_rate", "in [0, 1]", crossover_rate);
    require(between(mutation_rate, 0, 1), "mutation_rate", "in [0, 1]", mutation_rate);
    require(finite_non_negative(max_seconds), "max_seconds", "finite and >= 0", max_seconds);
    require(max_generations > 0 || max_evaluations > 0 || max_seconds > 0, "max_generations",
            "set (or max_evaluations or max_seconds) so the run can end", max_generations);
    require(max_evaluations == 0 || max_evaluations >= n, "max_evaluations",
            "0 or at least population_size (" + std::to_string(n) + ")", max_evaluations);
    overall.validate();
    require(archive_size <= 100000, "archive_size", "at most 100000", archive_size);
    require(checkpoint_every == 0 || !checkpoint_path.empty(), "checkpoint_path",
            "set when checkpoint_every is set", "\"\"");
    require(islands.count >= 1 && islands.count <= 100000, "islands.count", "1 to 100000", islands.count);
    require(islands.migration_interval >= 1, "islands.migration_interval", "at least 1", islands.migration_interval);
    require(islands.migrants >= 1 && islands.migrants < n, "islands.migrants",
            "at least 1 and below population_size (" + std::to_string(n) + ")", islands.migrants);
    require(restarts.count >= 1 && restarts.count <= 1000, "restarts.count", "1 to 1000", restarts.count);
    if (restarts.count > 1) {
      require(islands.count == 1, "restarts.count", "1 with islands (restarts are for one population)", restarts.count);
      require(restarts.evaluations >= n, "restarts.evaluations",
              "at least population_size (" + std::to_string(n) + ") with restarts", restarts.evaluations);
      require(max_evaluations > restarts.count * restarts.evaluations, "max_evaluations",
              "above restarts.count x restarts.evaluations (" + std::to_string(restarts.count * restarts.evaluations) +
                  ") with restarts",
              max_evaluations);
    }
  }
};

}  // namespace genetic
