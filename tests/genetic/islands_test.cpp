// Islands (genetic/islands.hpp): one island is the plain run, migration on hand-made
// populations, the same run whatever the threads and processes (an in-process network of
// threads standing in for MPI ranks), and resume.
#include <gtest/gtest.h>

#include <barrier>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "genetic/islands.hpp"
#include "genetic/problems/benchmarks.hpp"
#include "genetic/problems/setups.hpp"
#include "tests/genetic/same_run.hpp"

namespace {

using genetic::Gene;
using genetic::Options;
using genetic::Population;

Options zdt_options() {
  genetic::problems::Benchmark zdt1("zdt1");
  Options o = genetic::problems::setup("nsga2", zdt1);
  o.seed = 42;
  o.population_size = 20;
  o.max_evaluations = 0;
  o.max_generations = 12;
  return o;
}

const genetic::problems::Benchmark& zdt1() {
  static const genetic::problems::Benchmark p("zdt1");
  return p;
}

template <std::size_t D>
void expect_same_islands(const genetic::IslandsResult<D>& a, const genetic::IslandsResult<D>& b) {
  test::expect_same_run(a.result, b.result);
  EXPECT_EQ(a.migrations, b.migrations);
  ASSERT_EQ(a.islands.size(), b.islands.size());
  for (std::size_t k = 0; k < a.islands.size(); ++k) {
    ASSERT_EQ(a.islands[k].size(), b.islands[k].size());
    for (std::size_t g = 0; g < a.islands[k].size(); ++g)
      EXPECT_EQ(a.islands[k][g].best_fitness, b.islands[k][g].best_fitness) << "island " << k << " generation " << g;
  }
}

TEST(Islands, OneIslandIsThePlainRun) {
  for (const std::size_t threads : {1u, 2u}) {
    Options o = zdt_options();
    o.threads = threads;
    o.stall_generations = 4;  // a rule checked every generation in both
    const auto plain = genetic::optimize(zdt1(), o);
    const auto islands = genetic::optimize_islands(zdt1(), o);
    test::expect_same_run(plain, islands.result);
    EXPECT_TRUE(islands.migrations.empty());
    ASSERT_EQ(islands.islands.size(), 1u);
    EXPECT_EQ(islands.islands[0].size(), plain.log.size());
  }
}

// Two islands of four one-objective individuals (fitness = the objective), genes naming them.
Population<1> population(std::vector<double> fitness, double tag) {
  Population<1> p;
  p.loci = 1;
  p.objectives = 1;
  p.resize(fitness.size());
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    p.genes[i] = {tag + double(i)};
    p.objective_values[i] = fitness[i];
    p.evaluated[i] = 1;
  }
  genetic::Ranker rank;
  rank(p);
  return p;
}

TEST(Islands, MigrationOnAHandMadePair) {
  genetic::Ranker rank;
  Population<1> a = population({3, 1, 4, 2}, 10), b = population({8, 5, 7, 6}, 20);
  // Each sends its two best, best first: a its individuals 1 (1) and 3 (2), b its 1 (5) and 3 (6).
  const Population<1> from_a = genetic::emigrants(a, genetic::Ordering::overall, 2);
  const Population<1> from_b = genetic::emigrants(b, genetic::Ordering::overall, 2);
  EXPECT_EQ(from_a.objective_values, (std::vector<double>{1, 2}));
  EXPECT_EQ(from_a.genes, (std::vector<Gene<1>>{{11}, {13}}));
  EXPECT_EQ(from_b.objective_values, (std::vector<double>{5, 6}));
  // Into b: of {8, 5, 7, 6} and {1, 2} the four best are 1, 2, 5, 6; 8 (slot 0) and 7 (slot 2)
  // lose their places, to 1 and 2 in that order.
  const Population<1> arrivals_b[] = {from_a};
  EXPECT_EQ(genetic::immigrate(b, std::span<const Population<1>>(arrivals_b), genetic::Ordering::overall, rank),
            (std::vector<std::size_t>{2}));
  EXPECT_EQ(b.objective_values, (std::vector<double>{1, 5, 2, 6}));
  EXPECT_EQ(b.genes, (std::vector<Gene<1>>{{11}, {21}, {13}, {23}}));
  EXPECT_EQ(b.fitness, (std::vector<double>{1, 5, 2, 6}));  // ranked again
  // Into a: 5 and 6 beat none of {3, 1, 4, 2}: nothing taken, a unchanged.
  const Population<1> arrivals_a[] = {from_b};
  EXPECT_EQ(genetic::immigrate(a, std::span<const Population<1>>(arrivals_a), genetic::Ordering::overall, rank),
            (std::vector<std::size_t>{0}));
  EXPECT_EQ(a.objective_values, (std::vector<double>{3, 1, 4, 2}));
  // The same arrivals again into b: copies of members, refused although they beat 5 and 6.
  EXPECT_EQ(genetic::immigrate(b, std::span<const Population<1>>(arrivals_b), genetic::Ordering::overall, rank),
            (std::vector<std::size_t>{0}));
  EXPECT_EQ(b.objective_values, (std::vector<double>{1, 5, 2, 6}));
}

TEST(Islands, MigrationUnderParetoOrderingKeepsTheNonDominated) {
  // Two objectives; the island's (1, 1) dominates everything, (4, 4) is dominated by every
  // other. The arrival (0, 5) is non-dominated in the pool; it takes (4, 4)'s slot.
  Population<1> island;
  island.loci = 1;
  island.objectives = 2;
  island.resize(3);
  island.objective_values = {2, 3, 1, 1, 4, 4};
  island.genes = {{0}, {1}, {2}};
  island.evaluated = {1, 1, 1};
  genetic::Ranker rank;
  rank(island);
  Population<1> arrival;
  arrival.loci = 1;
  arrival.objectives = 2;
  arrival.resize(1);
  arrival.objective_values = {0, 5};
  arrival.genes = {{9}};
  arrival.evaluated = {1};
  const Population<1> arrivals[] = {arrival};
  EXPECT_EQ(genetic::immigrate(island, std::span<const Population<1>>(arrivals), genetic::Ordering::pareto, rank),
            (std::vector<std::size_t>{1}));
  EXPECT_EQ(island.genes, (std::vector<Gene<1>>{{0}, {1}, {9}}));
}

TEST(Islands, TopologiesAndBlocks) {
  EXPECT_EQ(genetic::migration_sources(0, 4, genetic::Topology::ring), (std::vector<std::size_t>{3}));
  EXPECT_EQ(genetic::migration_sources(2, 4, genetic::Topology::ring), (std::vector<std::size_t>{1}));
  EXPECT_EQ(genetic::migration_sources(2, 4, genetic::Topology::fully_connected), (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_TRUE(genetic::migration_sources(0, 1, genetic::Topology::ring).empty());
  // 5 islands over 3 processes: 2, 2, 1; every island once.
  EXPECT_EQ(genetic::island_block(5, 0, 3).first, 0u);
  EXPECT_EQ(genetic::island_block(5, 1, 3).first, 2u);
  EXPECT_EQ(genetic::island_block(5, 2, 3).first, 4u);
  EXPECT_EQ(genetic::island_block(5, 2, 3).count, 1u);
  EXPECT_EQ(genetic::island_block(2, 3, 4).count, 0u);  // more processes than islands: some idle
  EXPECT_EQ(genetic::island_seed(7, 0), 7u);
  EXPECT_NE(genetic::island_seed(7, 1), genetic::island_seed(7, 2));
}

// `ranks` processes on threads of this one, meeting at a barrier: an IslandNetwork as MPI ranks
// are, without MPI.
class ThreadNetwork {
 public:
  explicit ThreadNetwork(std::size_t ranks) : slots_(ranks), sync_(std::ptrdiff_t(ranks)) {}
  class Rank final : public genetic::IslandNetwork {
   public:
    Rank(ThreadNetwork& n, std::size_t r) : n_(n), r_(r) {}
    std::size_t size() const override { return n_.slots_.size(); }
    std::size_t rank() const override { return r_; }
    std::string all_gather(const std::string& mine) override { return n_.gather(r_, mine, true); }
    std::string gather(const std::string& mine) override { return n_.gather(r_, mine, r_ == 0); }
    std::uint8_t broadcast(std::uint8_t v) override {
      const std::string all = n_.gather(r_, std::string(1, char(v)), true);
      return std::uint8_t(all[0]);
    }

   private:
    ThreadNetwork& n_;
    std::size_t r_;
  };

 private:
  std::string gather(std::size_t r, const std::string& mine, bool wanted) {
    slots_[r] = mine;
    sync_.arrive_and_wait();
    std::string all;
    if (wanted)
      for (const auto& s : slots_) all += s;
    sync_.arrive_and_wait();
    return all;
  }
  std::vector<std::string> slots_;
  std::barrier<> sync_;
};

template <class P>
genetic::IslandsResult<P::dimension> over_ranks(const P& problem, const Options& o, std::size_t ranks,
                                                const genetic::Start<P::dimension>& start = {},
                                                const genetic::GenerationCallback& callback = {}) {
  ThreadNetwork network(ranks);
  std::vector<genetic::IslandsResult<P::dimension>> results(ranks);
  std::vector<std::exception_ptr> errors(ranks);
  {
    std::vector<std::jthread> processes;
    for (std::size_t r = 0; r < ranks; ++r)
      processes.emplace_back([&, r] {
        ThreadNetwork::Rank rank(network, r);
        genetic::IslandSetup<P> setup;
        setup.network = &rank;
        try {
          results[r] = genetic::optimize_islands(problem, o, callback, start, setup);
        } catch (...) {
          errors[r] = std::current_exception();
        }
      });
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  for (std::size_t r = 1; r < ranks; ++r) EXPECT_FALSE(results[r].leader);
  return std::move(results[0]);
}

Options four_islands() {
  Options o = zdt_options();
  o.islands = {.count = 4, .migration_interval = 3, .migrants = 2, .topology = genetic::Topology::ring};
  o.max_generations = 10;  // the last sync is not a migration
  return o;
}

TEST(Islands, FourIslandsAreTheSameRunOnAnyThreadsAndRanks) {
  Options o = four_islands();
  const auto reference = genetic::optimize_islands(zdt1(), o);
  ASSERT_EQ(reference.result.population.size(), 4 * o.population_size);
  EXPECT_EQ(reference.result.summary.evaluations, 4 * o.population_size * 11);
  // Migrations after generations 3, 6 and 9, one per island each (ring).
  ASSERT_EQ(reference.migrations.size(), 12u);
  EXPECT_EQ(reference.migrations[0].generation, 3u);
  EXPECT_EQ(reference.migrations[0].from, 3u);
  EXPECT_EQ(reference.migrations[0].to, 0u);
  EXPECT_EQ(reference.migrations.back().generation, 9u);
  std::size_t accepted = 0;
  for (const auto& m : reference.migrations) accepted += m.accepted;
  EXPECT_GT(accepted, 0u);
  // The islands are not copies of one another (own seeds).
  EXPECT_NE(reference.islands[0].back().best_fitness, reference.islands[1].back().best_fitness);
  for (const std::size_t threads : {2u, 3u, 8u}) {
    SCOPED_TRACE(threads);
    o.threads = threads;
    expect_same_islands(reference, genetic::optimize_islands(zdt1(), o));
  }
  for (const std::size_t ranks : {2u, 3u, 4u, 6u}) {
    for (const std::size_t threads : {1u, 2u}) {
      SCOPED_TRACE(testing::Message() << ranks << " ranks x " << threads << " threads");
      o.threads = threads;
      expect_same_islands(reference, over_ranks(zdt1(), o, ranks));
    }
  }
}

TEST(Islands, TheArchipelagoRowIsThatOfAllItsIndividuals) {
  Options o = four_islands();
  o.islands.topology = genetic::Topology::fully_connected;
  const auto run = genetic::optimize_islands(zdt1(), o);
  // The last row against the final populations together (every individual of ZDT1 is feasible).
  const auto& pop = run.result.population;
  double sum = 0, best = genetic::infinity;
  for (double f : pop.fitness) sum += f, best = std::min(best, f);
  const double mean = sum / double(pop.size());
  double squares = 0;
  for (double f : pop.fitness) squares += (f - mean) * (f - mean);
  const auto& last = run.result.log.back();
  EXPECT_EQ(last.feasible, pop.size());
  EXPECT_EQ(last.best_fitness, best);
  EXPECT_NEAR(last.mean_fitness, mean, 1e-12 * mean);
  EXPECT_NEAR(last.fitness_std, std::sqrt(squares / double(pop.size())), 1e-9 * mean);
  // Fully connected: each island hears from the three others at each of the 3 migrations.
  EXPECT_EQ(run.migrations.size(), 3u * 4 * 3);
}

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::path(HARDPOINT_BINARY_DIR) / name;
}

TEST(Islands, ResumedRunEqualsUninterruptedOnOtherRanks) {
  Options o = four_islands();
  o.max_generations = 14;
  const auto whole = genetic::optimize_islands(zdt1(), o);
  for (const std::size_t ranks : {1u, 2u}) {
    SCOPED_TRACE(ranks);
    Options first = o;
    first.checkpoint_path = scratch("islands_resume.checkpoint").string();
    first.checkpoint_every = 4;
    // Stopped by the callback at generation 5, which the islands pass before they meet (syncs
    // at 3, 4, 6, ...): the run stops at the sync whose rows include it, generation 6.
    const auto stopped = over_ranks(zdt1(), first, ranks, {}, [](const genetic::GenerationLog& row) {
      return row.generation >= 5 ? genetic::Action::stop : genetic::Action::proceed;
    });
    EXPECT_EQ(stopped.result.summary.stop_reason, genetic::StopReason::callback);
    EXPECT_EQ(stopped.result.summary.generations, 6u);
    genetic::Start<genetic::problems::Benchmark::dimension> start;
    start.resume_from = first.checkpoint_path;
    const auto resumed = over_ranks(zdt1(), first, 3 - ranks, start);  // on the other number of ranks
    EXPECT_EQ(resumed.result.first_generation, 6u);
    expect_same_islands(whole, resumed);
  }
}

TEST(Islands, CheckpointsOfAnotherShapeAreRefused) {
  Options o = four_islands();
  o.max_generations = 3;
  o.checkpoint_path = scratch("islands_shape.checkpoint").string();
  genetic::optimize_islands(zdt1(), o);
  genetic::Start<genetic::problems::Benchmark::dimension> start;
  start.resume_from = o.checkpoint_path;
  Options three = o;
  three.islands.count = 3;
  EXPECT_THROW(
      {
        try {
          genetic::optimize_islands(zdt1(), three, {}, start);
        } catch (const genetic::CheckpointError& e) {
          EXPECT_NE(std::string(e.what()).find("islands 3"), std::string::npos) << e.what();
          throw;
        }
      },
      genetic::CheckpointError);
  Options one = o;
  one.islands.count = 1;
  EXPECT_THROW(genetic::optimize_islands(zdt1(), one, {}, start), genetic::CheckpointError);
  Options other_seed = o;
  other_seed.seed = 43;
  EXPECT_THROW(genetic::optimize_islands(zdt1(), other_seed, {}, start), genetic::CheckpointError);
}

TEST(Islands, OptionsNameTheBadField) {
  const auto message = [](auto change) {
    Options o;
    change(o.islands);
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([](auto& i) { i.count = 0; }).find("islands.count"), std::string::npos);
  EXPECT_NE(message([](auto& i) { i.migration_interval = 0; }).find("islands.migration_interval"), std::string::npos);
  EXPECT_NE(message([](auto& i) { i.migrants = 100; }).find("islands.migrants"), std::string::npos);
  EXPECT_EQ(message([](auto& i) { i.count = 8; }), "accepted");
}

// A problem exception on one island ends the run on every process, with the island's message.
struct Failing {
  static constexpr std::size_t dimension = 1;
  struct Workspace {};
  struct EvaluationError : std::runtime_error {
    using std::runtime_error::runtime_error;
  };
  std::vector<genetic::Locus<1>> loci_{{"x", genetic::Region<1>::box({0}, {1})}};
  std::size_t objective_count() const { return 1; }
  const std::vector<genetic::Locus<1>>& loci() const { return loci_; }
  Workspace make_workspace() const { return {}; }
  void evaluate(std::span<const Gene<1>> g, Workspace&, std::span<double> f) const {
    if (g[0][0] > 0.999) throw std::logic_error("a bug at x > 0.999");
    f[0] = g[0][0];
  }
};

TEST(Islands, AnExceptionOnOneRankEndsEveryRank) {
  Options o;
  o.population_size = 200;  // some island draws an x above 0.999 by generation 20
  o.max_generations = 20;
  o.islands = {.count = 4, .migration_interval = 2, .migrants = 1};
  EXPECT_THROW(
      {
        try {
          over_ranks(Failing{}, o, 2);
        } catch (const std::exception& e) {
          EXPECT_NE(std::string(e.what()).find("a bug at x > 0.999"), std::string::npos) << e.what();
          throw;
        }
      },
      std::exception);
}

}  // namespace
