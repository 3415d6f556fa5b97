#pragma once
// Islands (an archipelago, as in pagmo): options.islands.count populations, each with its own
// seed, evolve on their own and every migration_interval generations send their best
// individuals to the islands the topology connects them to. Migration happens at fixed
// generations and draws no random numbers, so a run depends on the island count alone: not on
// how many threads or processes the islands are spread over (an IslandNetwork, e.g. MPI ranks:
// mpi/islands.hpp). One island is exactly genetic::optimize().
//
//   genetic::Options options;
//   options.islands = {.count = 4, .migration_interval = 10, .migrants = 2};
//   auto run = genetic::optimize_islands(problem, options, on_generation);
//   run.result.population;  // every island's population, island k at [k n, (k + 1) n)
//
// The islands of a process evolve on its threads (several islands a thread, or several threads
// an island when there are fewer islands than threads). The processes meet at sync points
// only: each migration generation, each checkpoint generation and the last; the callback gets
// the whole archipelago's rows there (each the islands' rows combined), and the stop rules
// that cannot be foreseen (wall time, stall, the callback) are applied there. The generation
// and evaluation limits end every island at the same generation.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "genetic/ga.hpp"

namespace genetic {

// Where the islands live. This base class is one process holding them all; another (over MPI
// ranks) gives each process a block of islands and moves bytes between them. rank 0 leads:
// it writes checkpoints, calls the callback and gets the result.
class IslandNetwork {
 public:
  virtual ~IslandNetwork() = default;
  virtual std::size_t size() const { return 1; }
  virtual std::size_t rank() const { return 0; }
  // Every process's `mine`, concatenated in rank order, on every process.
  virtual std::string all_gather(const std::string& mine) { return mine; }
  // The same, on rank 0 only (the others get an empty string).
  virtual std::string gather(const std::string& mine) { return mine; }
  // Rank 0's value, on every process.
  virtual std::uint8_t broadcast(std::uint8_t value) { return value; }
};

// Islands [first, first + count) of `islands` live on `rank` of `ranks`: contiguous blocks
// whose sizes differ by at most one.
struct IslandBlock {
  std::size_t first = 0, count = 0;
};
inline IslandBlock island_block(std::size_t islands, std::size_t rank, std::size_t ranks) {
  const std::size_t base = islands / ranks, extra = islands % ranks;
  return {rank * base + std::min(rank, extra), base + (rank < extra ? 1 : 0)};
}

// Island k's seed: the run's seed for island 0 (one island is the plain run), a stream of it
// for the others.
inline std::uint64_t island_seed(std::uint64_t seed, std::size_t island) {
  return island == 0 ? seed : Random(seed, 0, island, Stream::island).next();
}

// The islands that send migrants to `island`, in island order.
inline std::vector<std::size_t> migration_sources(std::size_t island, std::size_t count, Topology topology) {
  std::vector<std::size_t> from;
  if (count < 2) return from;
  if (topology == Topology::ring) return {(island + count - 1) % count};
  for (std::size_t k = 0; k < count; ++k)
    if (k != island) from.push_back(k);
  return from;
}

// The `migrants` best individuals of a ranked population (best first), as a population.
template <std::size_t D>
Population<D> emigrants(const Population<D>& pop, Ordering ordering, std::size_t migrants) {
  std::vector<std::size_t> order;
  sort_best_first(pop, ordering, order);
  Population<D> out = pop.shape();
  out.resize(std::min(migrants, pop.size()));
  for (std::size_t j = 0; j < out.size(); ++j) out.copy_from(pop, order[j], j);
  return out;
}

// Takes arrivals (one population of emigrants per source, in source order) into a ranked
// island: the island keeps the best pop.size() of its own individuals and the arrivals (as one
// population ranked by `ordering`; among equals its own first), arrivals taking the slots of
// the members they beat in slot order. An arrival equal to a member, or to an earlier arrival,
// is not taken (it would only crowd the island). Returns how many of each source's were taken;
// the island is ranked again.
template <std::size_t D>
std::vector<std::size_t> immigrate(Population<D>& pop, std::span<const Population<D>> arrivals, Ordering ordering,
                                   Ranker& rank) {
  const std::size_t n = pop.size();
  Population<D> pool = pop;
  std::vector<std::size_t> source;  // of each arrival in pool, from n on
  const auto known = [&](std::span<const Gene<D>> genome) {
    for (std::size_t i = 0; i < pool.size(); ++i)
      if (std::equal(genome.begin(), genome.end(), pool.genome(i).begin())) return true;
    return false;
  };
  for (std::size_t s = 0; s < arrivals.size(); ++s)
    for (std::size_t i = 0; i < arrivals[s].size(); ++i) {
      if (known(arrivals[s].genome(i))) continue;
      pool.resize(pool.size() + 1);
      pool.copy_from(arrivals[s], i, pool.size() - 1);
      source.push_back(s);
    }
  std::vector<std::size_t> taken(arrivals.size(), 0);
  if (source.empty()) return taken;
  rank(pool);
  std::vector<std::size_t> order;
  sort_best_first(pool, ordering, order);
  std::vector<std::uint8_t> kept(pool.size(), 0);
  for (std::size_t j = 0; j < n; ++j) kept[order[j]] = 1;
  std::size_t slot = 0;
  for (std::size_t a = n; a < pool.size(); ++a) {
    if (!kept[a]) continue;
    while (kept[slot]) ++slot;  // the next member that lost its place
    pop.copy_from(pool, a, slot++);
    ++taken[source[a - n]];
  }
  rank(pop);
  return taken;
}

// One migration into an island: `sent` individuals from `from` (best overall fitness among
// them `best_fitness`), of which `accepted` were taken, after generation `generation`.
struct Migration {
  std::size_t generation = 0, from = 0, to = 0, sent = 0, accepted = 0;
  double best_fitness = infinity;
  bool operator==(const Migration&) const = default;
};

// The archipelago's row of a generation from its islands' rows: counts summed, best (and best
// ever) the lowest, mean and spread of all feasible individuals, ranks the most of an island and
// rank1_size the islands' rank-1 individuals together, elapsed the latest.
inline GenerationLog combined_row(std::span<const GenerationLog> rows) {
  if (rows.size() == 1) return rows[0];
  GenerationLog r;
  r.generation = rows[0].generation;
  r.best_fitness = r.best_ever_fitness = r.mean_fitness = infinity;
  double sum = 0.0;
  for (const auto& x : rows) {
    r.evaluations += x.evaluations;
    r.failed_evaluations += x.failed_evaluations;
    r.feasible += x.feasible;
    r.ranks = std::max(r.ranks, x.ranks);
    r.rank1_size += x.rank1_size;
    r.best_fitness = std::min(r.best_fitness, x.best_fitness);
    r.best_ever_fitness = std::min(r.best_ever_fitness, x.best_ever_fitness);
    r.elapsed_seconds = std::max(r.elapsed_seconds, x.elapsed_seconds);
    if (x.feasible > 0) sum += x.mean_fitness * static_cast<double>(x.feasible);
  }
  if (r.feasible == 0) return r;
  r.mean_fitness = sum / static_cast<double>(r.feasible);
  double squares = 0.0;  // each island's spread about its mean, and its mean's about the whole mean
  for (const auto& x : rows)
    if (x.feasible > 0)
      squares += static_cast<double>(x.feasible) *
                 (x.fitness_std * x.fitness_std + (x.mean_fitness - r.mean_fitness) * (x.mean_fitness - r.mean_fitness));
  r.fitness_std = std::sqrt(squares / static_cast<double>(r.feasible));
  r.selection_pressure = r.mean_fitness != 0.0 ? r.best_fitness / r.mean_fitness : 1.0;
  return r;
}

// How optimize_islands reaches its islands' evaluations and the caller's own per-island data.
template <class P>
struct IslandSetup {
  IslandNetwork* network = nullptr;  // null: this process holds every island
  // Island k's evaluator on `threads` threads (null: the library's ThreadEvaluator), e.g. one
  // that also counts why designs fail; it lives as long as the run.
  std::function<std::unique_ptr<Evaluator<P>>(std::size_t island, std::size_t threads)> evaluator;
  // The caller's data of island k (e.g. what its evaluator counted), carried to rank 0 with
  // the island at each checkpoint and at the end: annex(k) is called where the island lives,
  // on_annex(k, text) on rank 0.
  std::function<std::string(std::size_t island)> annex;
  std::function<void(std::size_t island, const std::string& text)> on_annex;
};

template <std::size_t D>
struct IslandsResult {
  bool leader = true;  // false on a process other than rank 0, which gets nothing else
  // The islands' final populations one after another (island k's individuals at [k n, (k + 1) n),
  // n = population_size), ranked as one population; the log has the archipelago's rows
  // (combined_row), the summary its evaluations.
  Result<D> result;
  std::vector<std::vector<GenerationLog>> islands;  // each island's own log
  std::vector<Migration> migrations;                // every migration so far, in generation order
};

namespace detail {

inline constexpr std::string_view islands_magic = "hardpoint-genetic-islands";
inline constexpr std::uint64_t islands_version = 1;

// Plain values in and out of a byte string, between the processes of one run (the same
// program on the same kind of machine).
struct Bytes {
  std::string text;
  std::size_t at = 0;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    text.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put_span(std::span<const T> v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(v.size());
    text.append(reinterpret_cast<const char*>(v.data()), v.size_bytes());
  }
  void put_string(std::string_view s) { put_span(std::span<const char>(s.data(), s.size())); }
  template <class T>
  T get() {
    T v;
    need(sizeof v);
    std::memcpy(&v, text.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    const auto n = get<std::size_t>();
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(v.data(), text.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
  std::string get_string() {
    std::vector<char> c;
    get_vector(c);
    return {c.begin(), c.end()};
  }
  void need(std::size_t n) const {
    if (text.size() - at < n) throw std::runtime_error("genetic islands: a message between processes is cut short");
  }
};

// A population's evaluations (genes, objective and constraint values, evaluated); the receiver
// assesses it (a Ranker).
template <std::size_t D>
void put_population(Bytes& b, const Population<D>& pop) {
  b.put(pop.loci);
  b.put(pop.objectives);
  b.put(pop.constraints);
  b.put_span(std::span<const Gene<D>>(pop.genes));
  b.put_span(std::span<const double>(pop.objective_values));
  b.put_span(std::span<const double>(pop.constraint_values));
  b.put_span(std::span<const std::uint8_t>(pop.evaluated));
}
template <std::size_t D>
Population<D> get_population(Bytes& b) {
  Population<D> pop;
  pop.loci = b.get<std::size_t>();
  pop.objectives = b.get<std::size_t>();
  pop.constraints = b.get<std::size_t>();
  b.get_vector(pop.genes);
  b.get_vector(pop.objective_values);
  b.get_vector(pop.constraint_values);
  b.get_vector(pop.evaluated);
  const std::size_t n = pop.evaluated.size();
  pop.fitness.resize(n);
  pop.violation.resize(n);
  pop.rank.resize(n);
  pop.crowding.resize(n);
  pop.feasible.resize(n);
  return pop;
}

// The checkpoint of several islands: each island's own checkpoint text (with its seed, so each
// is checked as a plain one), the migrations, and a checksum of the whole. One island's is the
// plain checkpoint.
inline std::string islands_checkpoint_text(std::span<const std::string> islands, std::span<const Migration> migrations) {
  if (islands.size() == 1) return islands[0];
  std::ostringstream out;
  out << islands_magic << ' ' << islands_version << "\nislands " << islands.size() << '\n';
  for (std::size_t k = 0; k < islands.size(); ++k) out << "island " << k << ' ' << islands[k].size() << '\n' << islands[k];
  out << "migrations " << migrations.size() << '\n';
  for (const auto& m : migrations) {
    out << "migration";
    for (std::uint64_t v : {m.generation, m.from, m.to, m.sent, m.accepted}) put(out, v);
    put(out, m.best_fitness);
    out << '\n';
  }
  return with_checksum(out.str());
}

}  // namespace detail

// Reads a checkpoint of options.islands.count islands back: every island's state and the migrations.
template <std::size_t D>
std::vector<State<D>> load_islands_checkpoint(const std::filesystem::path& path, const Options& options,
                                              std::uint64_t fingerprint, std::size_t loci, std::size_t objectives,
                                              std::size_t constraints, std::vector<Migration>& migrations) {
  const std::size_t count = options.islands.count;
  std::vector<State<D>> states;
  migrations.clear();
  if (count == 1) {
    states.push_back(
        load_checkpoint<D>(path, options.seed, fingerprint, loci, objectives, options.population_size, constraints));
    return states;
  }
  detail::CheckpointReader in(path);
  const auto expect = [&](std::string_view field, std::uint64_t wanted) {
    const auto got = in.number<std::uint64_t>();
    if (got != wanted) in.fail(std::string(field) + " " + std::to_string(wanted), std::to_string(got));
  };
  in.line(detail::islands_magic, "'hardpoint-genetic-islands 1' (a checkpoint of " + std::to_string(count) + " islands)");
  expect("version", detail::islands_version);
  in.line("islands", "'islands <count>'");
  expect("islands", count);
  for (std::size_t k = 0; k < count; ++k) {
    in.line("island", "'island <index> <bytes>'");
    expect("island", k);
    detail::CheckpointReader island(path.string() + " island " + std::to_string(k), in.take(in.number<std::size_t>()));
    states.push_back(detail::read_checkpoint<D>(island, island_seed(options.seed, k), fingerprint, loci, objectives,
                                                options.population_size, constraints));
  }
  in.line("migrations", "'migrations <count>'");
  const auto m = in.number<std::size_t>();
  if (m > in.size()) in.fail("a migration count the file can hold", std::to_string(m));
  migrations.resize(m);
  for (auto& r : migrations) {
    in.line("migration", "'migration' and 5 integers and a hexfloat");
    for (std::size_t* v : {&r.generation, &r.from, &r.to, &r.sent, &r.accepted}) *v = in.number<std::size_t>();
    r.best_fitness = in.number<double>();
    if (r.from >= count || r.to >= count) in.fail("islands below " + std::to_string(count), "more");
  }
  in.verify_checksum();
  return states;
}

namespace detail {

template <Problem P>
class Archipelago {
 public:
  static constexpr std::size_t D = P::dimension;

  Archipelago(const P& problem, const Options& options, const Start<D>& start, const IslandSetup<P>& setup)
      : problem_(problem), options_(options), start_(start), setup_(setup),
        network_(setup.network ? setup.network : &local_), rank_(options.overall),
        clock_(std::chrono::steady_clock::now()) {
    options.validate();
    count_ = options.islands.count;
    const IslandBlock block = island_block(count_, network_->rank(), network_->size());
    workers_ = std::max<std::size_t>(1, std::min(options.threads, block.count));
    const std::size_t threads = std::max<std::size_t>(1, options.threads / workers_);
    for (std::size_t k = block.first; k < block.first + block.count; ++k) {
      auto island = std::make_unique<Island>();
      island->index = k;
      island->options = options;
      island->options.seed = island_seed(options.seed, k);
      island->options.threads = threads;
      island->options.checkpoint_path.clear();
      island->options.checkpoint_every = 0;
      if (setup.evaluator) island->evaluator = setup.evaluator(k, threads);
      island->engine.emplace(problem, island->options, island->evaluator.get());
      islands_.push_back(std::move(island));
    }
    Population<D> shape;
    shape.resize(options.population_size);
    offspring_ = count_ * offspring_count(shape, options.replacement);
  }

  IslandsResult<D> run(const GenerationCallback& on_generation) {
    const bool resumed = !start_.resume_from.empty();
    if (resumed) {
      std::vector<Migration> migrations;
      auto states = load_islands_checkpoint<D>(start_.resume_from, options_, start_.fingerprint,
                                               problem_.loci().size(), problem_.objective_count(),
                                               constraint_count(problem_), migrations);
      for (auto& island : islands_) {
        island->state = island->engine->resume(std::move(states[island->index]));
        for (const auto& m : migrations)
          if (m.to == island->index) island->migrations.push_back(m);
      }
    } else {
      for_each_island([&](Island& island) {
        island.state = island.engine->initial(island.index == 0 ? start_.initial_genomes
                                                                : std::vector<std::vector<Gene<D>>>{});
      });
    }
    exchange(false);
    first_generation_ = log_.back().generation;
    if (resumed) {
      called_ = log_.size();
      elapsed_before_ = log_.back().elapsed_seconds;
    }
    std::optional<StopReason> reason = resumed ? decide({}) : after_sync(on_generation);
    while (!reason) {
      const std::size_t target = next_sync();
      for_each_island([&](Island& island) {
        while (island.state.log.back().generation < target) island.engine->step(island.state);
      });
      exchange(count_ > 1 && target % options_.islands.migration_interval == 0);
      reason = after_sync(on_generation);
    }
    const std::vector<std::string> texts = gather();
    if (!options_.checkpoint_path.empty()) checkpoint(texts);
    return finish(texts, *reason);
  }

 private:
  struct Island {
    std::size_t index = 0;
    Options options;
    std::unique_ptr<Evaluator<P>> evaluator;
    std::optional<Engine<P>> engine;
    State<D> state;
    std::vector<Migration> migrations;  // into this island
    std::size_t rows_sent = 0;
  };

  double elapsed() const {
    return elapsed_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_).count();
  }

  // Runs `work` on every island of this process, over its threads. An exception is kept (the
  // first island's) for exchange() to end the run on every process.
  template <class F>
  void for_each_island(F work) {
    std::vector<std::exception_ptr> errors(islands_.size());
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < islands_.size();) {
        try {
          work(*islands_[i]);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    {
      std::vector<std::jthread> helpers;
      for (std::size_t t = 1; t < workers_; ++t) helpers.emplace_back(worker);
      worker();
    }
    for (const auto& e : errors)
      if (e) {
        error_ = e;
        break;
      }
  }

  // The next generation where the processes meet: a migration, a checkpoint, or the last one
  // the generation and evaluation limits allow (each island stops there).
  std::size_t next_sync() const {
    const std::size_t g = log_.back().generation;
    std::size_t target = count_ == 1 ? g + 1 : (g / options_.islands.migration_interval + 1) * options_.islands.migration_interval;
    if (options_.checkpoint_every > 0)
      target = std::min(target, (g / options_.checkpoint_every + 1) * options_.checkpoint_every);
    if (options_.max_generations > 0) target = std::min(target, std::max(options_.max_generations, g + 1));
    if (options_.max_evaluations > 0 && options_.max_evaluations > log_.back().evaluations)
      target = std::min(target, g + std::max<std::size_t>(1, (options_.max_evaluations - log_.back().evaluations) / offspring_));
    return target;
  }

  // Every process sends its islands' new rows (and after a migration generation their
  // emigrants, which every process then takes into its own islands) and learns everyone's; an
  // island's exception on any process ends the run on all of them.
  void exchange(bool migration) {
    Bytes mine;
    std::string error;
    if (error_) {
      try {
        std::rethrow_exception(error_);
      } catch (const std::exception& e) {
        error = e.what();
      } catch (...) {
        error = "an unknown exception";
      }
      if (error.empty()) error = "an exception without a message";
    }
    mine.put_string(error);
    for (auto& island : islands_) {
      const auto& log = island->state.log;
      mine.put(island->index);
      mine.put_span(std::span<const GenerationLog>(log).subspan(std::min(island->rows_sent, log.size())));
      island->rows_sent = log.size();
      if (migration && !error_)
        put_population(mine, emigrants(island->state.population, options_.ordering, options_.islands.migrants));
    }
    Bytes all{network_->all_gather(mine.text)};
    rows_.resize(count_);
    std::vector<Population<D>> out(count_);
    std::string failed;
    for (std::size_t p = 0; p < network_->size(); ++p) {
      const std::string e = all.get_string();
      if (!e.empty() && failed.empty()) failed = network_->size() > 1 ? "rank " + std::to_string(p) + ": " + e : e;
      for (std::size_t k = 0; k < island_block(count_, p, network_->size()).count; ++k) {
        const auto index = all.get<std::size_t>();
        std::vector<GenerationLog> rows;
        all.get_vector(rows);
        rows_[index].insert(rows_[index].end(), rows.begin(), rows.end());
        if (migration && e.empty()) out[index] = get_population<D>(all);
      }
    }
    if (error_) std::rethrow_exception(error_);
    if (!failed.empty()) throw std::runtime_error(failed);
    for (std::size_t g = log_.size(); g < rows_[0].size(); ++g) {
      std::vector<GenerationLog> at(count_);
      for (std::size_t k = 0; k < count_; ++k) at[k] = rows_[k][g];
      log_.push_back(combined_row(at));
    }
    if (!migration) return;
    const std::size_t generation = log_.back().generation;
    for (auto& island : islands_) {
      const auto from = migration_sources(island->index, count_, options_.islands.topology);
      std::vector<Population<D>> arrivals;
      for (std::size_t k : from) arrivals.push_back(out[k]);
      const auto taken = immigrate(island->state.population, std::span<const Population<D>>(arrivals), options_.ordering, rank_);
      for (std::size_t s = 0; s < from.size(); ++s) {
        rank_(arrivals[s]);
        double best = infinity;
        for (double f : arrivals[s].fitness) best = std::min(best, f);
        island->migrations.push_back({generation, from[s], island->index, arrivals[s].size(), taken[s], best});
      }
    }
  }

  // At a sync point: a checkpoint when one is due, the callback with the new rows (rank 0),
  // and the stop rules, decided on rank 0 for every process.
  std::optional<StopReason> after_sync(const GenerationCallback& on_generation) {
    if (options_.checkpoint_every > 0 && log_.back().generation % options_.checkpoint_every == 0) checkpoint(gather());
    return decide(on_generation);
  }

  std::optional<StopReason> decide(const GenerationCallback& on_generation) {
    std::uint8_t code = 0;  // 0 go on, 1 + StopReason, 255 the callback threw
    std::exception_ptr thrown;
    if (network_->rank() == 0) {
      try {
        for (; called_ < log_.size() && code == 0; ++called_)
          if (on_generation && on_generation(log_[called_]) == Action::stop) code = 1 + std::uint8_t(StopReason::callback);
        if (code == 0)
          if (const auto r = stop_reason(options_, log_, offspring_)) code = 1 + std::uint8_t(*r);
      } catch (...) {
        thrown = std::current_exception();
        code = 255;
      }
    }
    code = network_->broadcast(code);
    if (thrown) std::rethrow_exception(thrown);
    if (code == 255) throw std::runtime_error("genetic islands: the callback on rank 0 failed");
    if (code == 0) return std::nullopt;
    return StopReason(code - 1);
  }

  // Every island's checkpoint text, its migrations and the caller's annex, on rank 0 (in
  // island order; the annexes go to on_annex there). Empty elsewhere.
  std::vector<std::string> gather() {
    Bytes mine;
    for (const auto& island : islands_) {
      mine.put(island->index);
      mine.put_string(checkpoint_text(island->options.seed, start_.fingerprint, island->state));
      mine.put_span(std::span<const Migration>(island->migrations));
      mine.put_string(setup_.annex ? setup_.annex(island->index) : std::string());
    }
    Bytes all{network_->gather(mine.text)};
    if (network_->rank() != 0) return {};
    std::vector<std::string> texts(count_);
    migrations_.clear();
    for (std::size_t k = 0; k < count_; ++k) {
      const auto index = all.get<std::size_t>();
      texts[index] = all.get_string();
      std::vector<Migration> into;
      all.get_vector(into);
      migrations_.insert(migrations_.end(), into.begin(), into.end());
      const std::string annex = all.get_string();
      if (setup_.on_annex) setup_.on_annex(index, annex);
    }
    std::stable_sort(migrations_.begin(), migrations_.end(), [](const Migration& a, const Migration& b) {
      return a.generation < b.generation || (a.generation == b.generation && a.to < b.to);
    });
    return texts;
  }

  void checkpoint(const std::vector<std::string>& texts) {
    if (network_->rank() != 0) return;
    const std::string text = islands_checkpoint_text(texts, migrations_);
    start_.write_checkpoint ? start_.write_checkpoint(options_.checkpoint_path, text)
                            : write_replacing(options_.checkpoint_path, text);
  }

  IslandsResult<D> finish(const std::vector<std::string>& texts, StopReason reason) {
    IslandsResult<D> out;
    out.leader = network_->rank() == 0;
    if (!out.leader) return out;
    State<D> whole;
    whole.log = log_;
    whole.population.loci = problem_.loci().size();
    whole.population.objectives = problem_.objective_count();
    whole.population.constraints = constraint_count(problem_);
    whole.best = whole.archive = whole.population.shape();
    // The islands' best designs and archives as the run's: the best of the bests (the first
    // island's of equals), their archives merged in island order.
    Population<D> scratch;
    std::vector<std::size_t> members;
    for (std::size_t k = 0; k < count_; ++k) {
      CheckpointReader in("island " + std::to_string(k), texts[k]);
      State<D> island = read_checkpoint<D>(in, island_seed(options_.seed, k), start_.fingerprint,
                                           problem_.loci().size(), problem_.objective_count(),
                                           options_.population_size, constraint_count(problem_));
      rank_(island.population);
      for (auto* pop : {&island.best, &island.archive}) assess(*pop, options_.overall);
      const std::size_t n = whole.population.size();
      whole.population.resize(n + island.population.size());
      for (std::size_t i = 0; i < island.population.size(); ++i) whole.population.copy_from(island.population, i, n + i);
      if (keep_best(whole.best, island.best)) whole.best_generation = island.best_generation;
      update_archive(whole.archive, island.archive, options_.archive_size, rank_, scratch, members);
    }
    rank_(whole.population);
    out.result = result_of(std::move(whole), first_generation_, elapsed(), reason);
    out.islands = rows_;
    out.migrations = migrations_;
    return out;
  }

  const P& problem_;
  const Options& options_;
  const Start<D>& start_;
  const IslandSetup<P>& setup_;
  IslandNetwork local_;
  IslandNetwork* network_;
  std::size_t count_ = 1, workers_ = 1, offspring_ = 0;  // offspring_: evaluations a generation of all islands
  std::vector<std::unique_ptr<Island>> islands_;         // this process's
  std::vector<std::vector<GenerationLog>> rows_;         // every island's rows
  std::vector<GenerationLog> log_;                       // the archipelago's
  std::vector<Migration> migrations_;                    // every island's, on rank 0 after gather()
  std::size_t called_ = 0, first_generation_ = 0;        // rows given to the callback
  std::exception_ptr error_;
  Ranker rank_;
  std::chrono::steady_clock::time_point clock_;
  double elapsed_before_ = 0.0;
};

}  // namespace detail

// Runs options.islands.count islands until a stop rule of `options` (or the callback, on rank
// 0) ends them. A checkpoint (options.checkpoint_path) holds every island; `start` is as for
// optimize(), its initial genomes going to island 0. With a network every process of it makes
// this call with the same arguments; only rank 0's result is filled.
template <Problem P>
IslandsResult<P::dimension> optimize_islands(const P& problem, const Options& options,
                                             const GenerationCallback& on_generation = {},
                                             const Start<P::dimension>& start = {}, const IslandSetup<P>& setup = {}) {
  detail::Archipelago<P> archipelago(problem, options, start, setup);
  return archipelago.run(on_generation);
}

}  // namespace genetic
