#pragma once
// The genetic algorithm: a generic, reproducible, parallel generation loop over any Problem.
//
//   genetic::Options options;              // operators, sizes, stop rules; options.validate()
//   auto result = genetic::optimize(problem, options, [](const genetic::GenerationLog& row) {
//     return genetic::Action::proceed;     // or Action::stop (Ctrl-C)
//   });
#include <algorithm>
#include <chrono>
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "genetic/archive.hpp"
#include "genetic/checkpoint.hpp"
#include "genetic/evaluator.hpp"
#include "genetic/fitness.hpp"
#include "genetic/log.hpp"
#include "genetic/operators.hpp"
#include "genetic/options.hpp"
#include "genetic/population.hpp"
#include "genetic/random.hpp"
#include "genetic/region.hpp"

namespace genetic {

// What the library needs from a problem (thesis Table 1). evaluate() must be const and
// thread-safe given its own Workspace; it writes objective_count() values to minimise, and a
// problem with constraint_count() also that many constraint values g (satisfied at g <= 0;
// Deb's feasibility rules rank by their total violation, population.hpp).
// Throwing EvaluationError makes the individual infeasible; any other exception ends the run.
template <class P>
concept Problem = requires {
  { P::dimension } -> std::convertible_to<std::size_t>;
  typename P::Workspace;
  typename P::EvaluationError;
}
&&std::move_constructible<typename P::Workspace>&& requires(const P& p, typename P::Workspace& w,
                                                            std::span<const Gene<P::dimension>> genome,
                                                            std::span<double> objectives) {
  { p.objective_count() } -> std::convertible_to<std::size_t>;
  { p.loci() } -> std::convertible_to<const std::vector<Locus<P::dimension>>&>;
  { p.make_workspace() } -> std::convertible_to<typename P::Workspace>;
}
&&(requires(const P& p, typename P::Workspace& w, std::span<const Gene<P::dimension>> genome,
            std::span<double> values) { p.evaluate(genome, w, values); } ||
   requires(const P& p, typename P::Workspace& w, std::span<const Gene<P::dimension>> genome,
            std::span<double> values) {
     { p.constraint_count() } -> std::convertible_to<std::size_t>;
     p.evaluate(genome, w, values, values);
   });

// Genome `index` of a fresh initial population under `seed` (every locus drawn in its region),
// as optimize() draws it; e.g. for a caller that wants the initial population's spread.
template <std::size_t D>
void sample_genome(const std::vector<Locus<D>>& loci, std::uint64_t seed, std::size_t index,
                   std::span<Gene<D>> genome) {
  Random random(seed, 0, index, Stream::initialization);
  for (std::size_t l = 0; l < loci.size(); ++l) genome[l] = loci[l].region.sample(random);
}

enum class Action { proceed, stop };
// Called after every generation (the initial population is generation 0).
using GenerationCallback = std::function<Action(const GenerationLog&)>;

// One of the independent starts of a run with restarts (Options::restarts): its seed, length,
// and its best by the constrained order (the best feasible overall fitness ever evaluated;
// without a feasible design the least violation of its final population).
struct Restart {
  std::uint64_t seed = 0;
  std::size_t generations = 0, evaluations = 0, failed_evaluations = 0;
  double best_fitness = infinity;  // infinity when none is feasible
  double violation = infinity;     // 0 when one is feasible
  double wall_seconds = 0.0;
  bool kept = false;
};

// Start k's seed: a stream of the run's seed (the continuation's generations draw from the run's).
inline std::uint64_t restart_seed(std::uint64_t seed, std::size_t k) {
  return Random(seed, 0, k, Stream::restart).next();
}

// How a run begins: fresh, optionally with some given genomes (e.g. a baseline design) in the
// initial population, or from a checkpoint written with the same seed and problem.
template <std::size_t D>
struct Start {
  std::vector<std::vector<Gene<D>>> initial_genomes;  // at most population_size, one gene per locus
  std::filesystem::path resume_from;
  std::uint64_t fingerprint = 0;  // the caller's identity of its problem, kept in checkpoints
  FileWriter write_checkpoint;    // how checkpoints are written (default: temporary and rename)
  // With restarts: called once the starts have run, before the kept one continues (e.g. for
  // the caller to drop what it recorded per generation of the others: each start evaluated
  // generations + 1 batches, in start order).
  std::function<void(std::span<const Restart>)> on_restarts;
};

struct Summary {
  std::size_t evaluations = 0;
  std::size_t failed_evaluations = 0;
  std::size_t generations = 0;
  double wall_seconds = 0.0;
  StopReason stop_reason = StopReason::generations;
};

template <std::size_t D>
struct Result {
  Population<D> population;             // final population with fitness, rank, feasibility
  std::vector<std::size_t> pareto_set;  // indices of its feasible rank-1 individuals
  // The best feasible design of all those evaluated (0 or 1 individual: none feasible) and the
  // generation that evaluated it; the archive of the non-dominated feasible ones (archive.hpp).
  Population<D> best;
  std::size_t best_generation = 0;
  Population<D> archive;
  std::vector<GenerationLog> log;
  std::vector<Restart> restarts;        // the starts of a run with restarts (this call's; none resumed)
  std::size_t first_generation = 0;     // where this call began: 0, or the checkpoint's generation
  std::size_t convergence_generation = 0;
  double convergence_seconds = 0.0;
  Summary summary;
};

// The stop rule of `options` that ends a run after the last generation of `log`, if any;
// `offspring`: the evaluations the next generation would add.
inline std::optional<StopReason> stop_reason(const Options& options, std::span<const GenerationLog> log,
                                             std::size_t offspring) {
  const GenerationLog& last = log.back();
  if (options.max_generations > 0 && last.generation >= options.max_generations) return StopReason::generations;
  if (options.max_evaluations > 0 && last.evaluations + offspring > options.max_evaluations)
    return StopReason::evaluations;
  if (options.max_seconds > 0.0 && last.elapsed_seconds >= options.max_seconds) return StopReason::wall_time;
  if (options.stall_generations > 0 && stalled_generations(log) >= options.stall_generations)
    return StopReason::stall;
  return std::nullopt;
}

namespace detail {

template <Problem P>
class Engine {
 public:
  static constexpr std::size_t D = P::dimension;

  // Evaluations go to `evaluator`, or to options.threads threads when it is null.
  Engine(const P& problem, const Options& options, Evaluator<P>* evaluator = nullptr)
      : problem_(problem),
        options_(options),
        loci_(problem.loci()),
        rank_(options.overall),
        start_(std::chrono::steady_clock::now()) {
    options.validate();
    options.overall.validate(problem.objective_count());
    if (loci_.empty()) throw std::invalid_argument("genetic: the problem has no loci");
    if (problem.objective_count() < 1) throw std::invalid_argument("genetic: the problem has no objectives");
    std::set<std::string> keys;
    for (std::size_t l = 0; l < loci_.size(); ++l) {
      if (loci_[l].key.empty())
        throw std::invalid_argument("genetic: locus " + std::to_string(l) + " has an empty key");
      if (!keys.insert(loci_[l].key).second)
        throw std::invalid_argument("genetic: duplicate locus key '" + loci_[l].key + "'");
    }
    offspring_ = empty_population();
    if (!evaluator) evaluator = &threads_.emplace(problem, options.threads);
    evaluator_ = evaluator;
  }

  State<D> initial(const std::vector<std::vector<Gene<D>>>& genomes) {
    if (genomes.size() > options_.population_size)
      throw std::invalid_argument("genetic: " + std::to_string(genomes.size()) +
                                  " initial genomes for a population of " +
                                  std::to_string(options_.population_size));
    State<D> state;
    state.population = state.best = state.archive = empty_population();
    auto& pop = state.population;
    pop.resize(options_.population_size);
    for (std::size_t i = 0; i < pop.size(); ++i) {
      auto genome = pop.genome(i);
      if (i < genomes.size()) {
        if (genomes[i].size() != loci_.size())
          throw std::invalid_argument("genetic: initial genome " + std::to_string(i) + " has " +
                                      std::to_string(genomes[i].size()) + " genes, the problem " +
                                      std::to_string(loci_.size()) + " loci");
        for (std::size_t l = 0; l < loci_.size(); ++l)
          genome[l] = loci_[l].region.hard() ? loci_[l].region.nearest(genomes[i][l]) : genomes[i][l];
      } else {
        sample_genome(loci_, options_.seed, i, genome);
      }
    }
    const std::size_t failed = evaluate(pop);
    rank_(pop);
    keep(state, pop, 0);
    state.log.push_back(row(state, 0, pop.size(), failed));
    return state;
  }

  State<D> resume(const std::filesystem::path& path, std::uint64_t fingerprint) {
    return resume(load_checkpoint<D>(path, options_.seed, fingerprint, loci_.size(), problem_.objective_count(),
                                     options_.population_size, constraint_count(problem_)));
  }
  // Continues from a state read back (a checkpoint's): its ranks, its best and archive, and its clock.
  State<D> resume(State<D> state) {
    rank_(state.population);
    assess(state.best, options_.overall);
    assess(state.archive, options_.overall);
    elapsed_before_ = state.log.back().elapsed_seconds;
    return state;
  }

  // One generation: selection, variation, parallel evaluation, replacement, log row.
  void step(State<D>& state) {
    auto& pop = state.population;
    const GenerationLog& last = state.log.back();
    const std::size_t generation = last.generation + 1;
    sort_best_first(pop, options_.ordering, order_);
    Random selection(options_.seed, generation, 0, Stream::selection);
    select_parents(pop, options_.selection, options_.ordering, order_, selection, group_);

    const std::size_t count = offspring_count(pop, options_.replacement);
    offspring_.resize(count);
    // Tournament winners come in random order, so consecutive ones mate, each once (NSGA-II's
    // mating); beyond them, and for the sorted truncation and ranked groups, mates are drawn.
    const bool tournament = std::holds_alternative<Tournament>(options_.selection);
    const std::size_t g = group_.size();
    for (std::size_t i = 0; i < count; ++i) {
      Random random(options_.seed, generation, i, Stream::variation);
      const bool paired = tournament && 2 * i + 1 < g;
      const std::size_t a = paired ? 2 * i : random.below(g);
      const std::size_t b = paired ? 2 * i + 1 : g > 1 ? (a + 1 + random.below(g - 1)) % g : a;
      breed(pop, group_[a], group_[b], random, offspring_.genome(i));
    }
    const std::size_t failed = evaluate(offspring_);
    assess(offspring_, options_.overall);
    keep(state, offspring_, generation);
    const std::size_t evaluations = last.evaluations + count, failed_evaluations = last.failed_evaluations + failed;
    Random replacement(options_.seed, generation, 0, Stream::replacement);
    replace(pop, offspring_, options_.replacement, options_.ordering, rank_, scratch_, replacement);
    rank_(pop);
    state.log.push_back(row(state, generation, evaluations, failed_evaluations));
  }

  // The child of members a and b of the population sorted into order_. A child equal to a
  // parent would waste its evaluation and crowd the population: it is redrawn, a bounded number
  // of times (identical parents without mutation cannot differ).
  void breed(const Population<D>& pop, std::size_t a, std::size_t b, Random& random, std::span<Gene<D>> child) const {
    const auto pa = pop.genome(a), pb = pop.genome(b);
    const auto same = [&](std::span<const Gene<D>> parent) {
      return std::equal(child.begin(), child.end(), parent.begin());
    };
    const bool de = std::holds_alternative<DifferentialEvolution>(options_.crossover);
    for (int attempt = 0; attempt < 10; ++attempt) {
      make_child<D>(pa, pb, loci_, options_, random, child, de ? donors(pop, a, random) : Donors<D>{});
      if (!same(pa) && !same(pb)) return;
    }
  }

  // Differential evolution's: three distinct members other than the target, uniformly, and the best.
  Donors<D> donors(const Population<D>& pop, std::size_t target, Random& random) const {
    std::size_t r[3];
    for (std::size_t k = 0; k < 3; ++k) do
        r[k] = random.below(pop.size());
      while (r[k] == target || std::find(r, r + k, r[k]) != r + k);
    return {pop.genome(order_[0]), pop.genome(r[0]), pop.genome(r[1]), pop.genome(r[2])};
  }

  std::optional<StopReason> stop_reason(const State<D>& state) const {
    return genetic::stop_reason(options_, state.log, offspring_count(state.population, options_.replacement));
  }

  double elapsed() const {
    return elapsed_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  Population<D> empty_population() const {
    Population<D> pop;
    pop.loci = loci_.size();
    pop.objectives = problem_.objective_count();
    pop.constraints = constraint_count(problem_);
    return pop;
  }

  // Evaluates every individual of pop; returns how many failed.
  std::size_t evaluate(Population<D>& pop) {
    evaluator_->evaluate(batch_of(pop));
    return static_cast<std::size_t>(std::count(pop.evaluated.begin(), pop.evaluated.end(), 0));
  }

  // The best design and the archive take in a batch just evaluated (and assessed).
  void keep(State<D>& state, const Population<D>& batch, std::size_t generation) {
    if (keep_best(state.best, batch)) state.best_generation = generation;
    update_archive(state.archive, batch, options_.archive_size, rank_, archive_scratch_, members_);
  }

  GenerationLog row(const State<D>& state, std::size_t generation, std::size_t evaluations,
                    std::size_t failed) const {
    const Population<D>& pop = state.population;
    GenerationLog r;
    r.best_ever_fitness = state.best.size() ? state.best.fitness[0] : infinity;
    r.generation = generation;
    r.evaluations = evaluations;
    r.failed_evaluations = failed;
    r.ranks = rank_.ranks();
    double sum = 0.0, best = infinity;
    for (std::size_t i = 0; i < pop.size(); ++i)
      if (pop.feasible[i]) {
        ++r.feasible;
        r.rank1_size += pop.rank[i] == 1;
        sum += pop.fitness[i];
        best = std::min(best, pop.fitness[i]);
      }
    r.best_fitness = best;
    r.mean_fitness = infinity;
    if (r.feasible > 0) {
      r.mean_fitness = sum / static_cast<double>(r.feasible);
      double squares = 0.0;
      for (std::size_t i = 0; i < pop.size(); ++i)
        if (pop.feasible[i]) squares += (pop.fitness[i] - r.mean_fitness) * (pop.fitness[i] - r.mean_fitness);
      r.fitness_std = std::sqrt(squares / static_cast<double>(r.feasible));
      r.selection_pressure = r.mean_fitness != 0.0 ? best / r.mean_fitness : 1.0;
    }
    r.elapsed_seconds = elapsed();
    return r;
  }

  const P& problem_;
  const Options& options_;
  const std::vector<Locus<D>>& loci_;
  std::optional<ThreadEvaluator<P>> threads_;
  Evaluator<P>* evaluator_;
  Ranker rank_;
  Population<D> offspring_;
  ReplacementScratch<D> scratch_;
  Population<D> archive_scratch_;
  std::vector<std::size_t> order_, group_, members_;
  std::chrono::steady_clock::time_point start_;
  double elapsed_before_ = 0.0;  // elapsed seconds of the run before a resume
};

// The starts of a run with restarts, each run to its budget in turn; returns the kept one's
// state (the best by the constrained order, the first among equals) with its log's evaluations
// and seconds counting every start's (as if the others ran first), or, when the callback
// stopped a start, nothing (that start's state in `stopped`, listed as kept).
template <Problem P>
std::optional<State<P::dimension>> restart(const P& problem, const Options& options,
                                           const GenerationCallback& on_generation, const Start<P::dimension>& start,
                                           Evaluator<P>* evaluator, std::vector<Restart>& starts,
                                           State<P::dimension>& stopped) {
  std::optional<State<P::dimension>> kept;
  std::size_t k_kept = 0;
  const auto order = [](const Restart& r) { return std::pair{r.violation, r.best_fitness}; };
  for (std::size_t k = 0; k < options.restarts.count; ++k) {
    Options o = options;
    o.seed = restart_seed(options.seed, k);
    o.max_evaluations = options.restarts.evaluations;
    o.max_generations = o.stall_generations = o.checkpoint_every = 0;
    o.max_seconds = 0.0;
    o.checkpoint_path.clear();
    o.restarts = {};
    Engine<P> engine(problem, o, evaluator);
    State<P::dimension> state = engine.initial(start.initial_genomes);
    bool halted = false;
    while (!halted && !engine.stop_reason(state)) {
      halted = on_generation && on_generation(state.log.back()) == Action::stop;
      if (!halted) engine.step(state);
    }
    const GenerationLog& last = state.log.back();
    Restart& r = starts.emplace_back();
    r.seed = o.seed, r.generations = last.generation, r.evaluations = last.evaluations;
    r.failed_evaluations = last.failed_evaluations, r.wall_seconds = last.elapsed_seconds;
    if (state.best.size()) r.best_fitness = state.best.fitness[0], r.violation = 0.0;
    else
      for (double v : state.population.violation) r.violation = std::min(r.violation, v);
    if (halted) {  // the run ends with this start, as it is
      r.kept = true;
      if (start.on_restarts) start.on_restarts(starts);
      stopped = std::move(state);
      return std::nullopt;
    }
    if (!kept || order(r) < order(starts[k_kept])) k_kept = k, kept = std::move(state);
  }
  starts[k_kept].kept = true;
  std::size_t evaluations = 0, failed = 0;
  double seconds = 0.0;
  for (const Restart& r : starts)
    if (!r.kept) evaluations += r.evaluations, failed += r.failed_evaluations, seconds += r.wall_seconds;
  for (GenerationLog& row : kept->log) {
    row.evaluations += evaluations;
    row.failed_evaluations += failed;
    row.elapsed_seconds += seconds;
  }
  if (start.on_restarts) start.on_restarts(starts);
  return kept;
}

}  // namespace detail

// The result of a finished run from its last state (ranked), where the call began, its wall
// time and why it stopped.
template <std::size_t D>
Result<D> result_of(State<D> state, std::size_t first_generation, double wall_seconds, StopReason reason) {
  Result<D> result;
  result.first_generation = first_generation;
  const GenerationLog& converged = convergence(state.log);
  result.convergence_generation = converged.generation;
  result.convergence_seconds = converged.elapsed_seconds;
  const GenerationLog& last = state.log.back();
  result.summary = {last.evaluations, last.failed_evaluations, last.generation, wall_seconds, reason};
  result.population = std::move(state.population);
  for (std::size_t i = 0; i < result.population.size(); ++i)
    if (result.population.feasible[i] && result.population.rank[i] == 1) result.pareto_set.push_back(i);
  result.log = std::move(state.log);
  result.best = std::move(state.best);
  result.best_generation = state.best_generation;
  result.archive = std::move(state.archive);
  return result;
}

// Runs the genetic algorithm until a stop rule of `options` (or the callback) ends it.
// One seed fixes the run: any thread count or evaluator, and any checkpoint/resume, give
// identical populations and logs (elapsed seconds aside). Evaluations go to `evaluator` when
// given (genetic/evaluator.hpp), else to options.threads threads. With options.restarts the
// starts run first (detail::restart; the callback sees each start's generations in turn and
// checkpoints begin with the kept one's continuation), and the result lists them.
template <Problem P>
Result<P::dimension> optimize(const P& problem, const Options& options,
                              const GenerationCallback& on_generation = {},
                              const Start<P::dimension>& start = {}, Evaluator<P>* evaluator = nullptr) {
  const bool resumed = !start.resume_from.empty();
  std::vector<Restart> restarts;
  std::optional<State<P::dimension>> kept;
  if (!resumed && options.restarts.count > 1) {
    options.validate();
    State<P::dimension> stopped;  // a start the callback stopped: written without a checkpoint
    kept = detail::restart(problem, options, on_generation, start, evaluator, restarts, stopped);
    if (!kept) {
      const double seconds = stopped.log.back().elapsed_seconds;
      Result<P::dimension> result = result_of(std::move(stopped), 0, seconds, StopReason::callback);
      result.restarts = std::move(restarts);
      return result;
    }
  }
  detail::Engine<P> engine(problem, options, evaluator);
  State<P::dimension> state = resumed ? engine.resume(start.resume_from, start.fingerprint)
                              : kept  ? engine.resume(std::move(*kept))
                                      : engine.initial(start.initial_genomes);
  const std::size_t first_generation = kept ? 0 : state.log.back().generation;
  const auto checkpoint = [&] {
    save_checkpoint(options.checkpoint_path, options.seed, start.fingerprint, state, start.write_checkpoint);
  };

  const auto after_generation = [&]() -> std::optional<StopReason> {
    const GenerationLog& row = state.log.back();
    if (options.checkpoint_every > 0 && row.generation % options.checkpoint_every == 0) checkpoint();
    if (on_generation && on_generation(row) == Action::stop) return StopReason::callback;
    return engine.stop_reason(state);
  };
  std::optional<StopReason> reason = resumed ? engine.stop_reason(state) : after_generation();
  while (!reason) {
    engine.step(state);
    reason = after_generation();
  }
  if (!options.checkpoint_path.empty()) checkpoint();
  Result<P::dimension> result = result_of(std::move(state), first_generation, engine.elapsed(), *reason);
  result.restarts = std::move(restarts);
  return result;
}

}  // namespace genetic
