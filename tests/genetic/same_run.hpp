#pragma once
// Two runs of the genetic library compared in everything but the clock.
#include <gtest/gtest.h>

#include "genetic/ga.hpp"

namespace test {

template <std::size_t D>
void expect_same_run(const genetic::Result<D>& a, const genetic::Result<D>& b) {
  EXPECT_EQ(a.population.genes, b.population.genes);
  EXPECT_EQ(a.population.objective_values, b.population.objective_values);
  EXPECT_EQ(a.population.feasible, b.population.feasible);
  EXPECT_EQ(a.population.rank, b.population.rank);
  EXPECT_EQ(a.pareto_set, b.pareto_set);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t g = 0; g < a.log.size(); ++g) {
    EXPECT_EQ(a.log[g].generation, b.log[g].generation);
    EXPECT_EQ(a.log[g].evaluations, b.log[g].evaluations);
    EXPECT_EQ(a.log[g].failed_evaluations, b.log[g].failed_evaluations);
    EXPECT_EQ(a.log[g].best_fitness, b.log[g].best_fitness) << g;
    EXPECT_EQ(a.log[g].mean_fitness, b.log[g].mean_fitness) << g;
    EXPECT_EQ(a.log[g].fitness_std, b.log[g].fitness_std) << g;
    EXPECT_EQ(a.log[g].ranks, b.log[g].ranks) << g;
    EXPECT_EQ(a.log[g].rank1_size, b.log[g].rank1_size) << g;
  }
  EXPECT_EQ(a.convergence_generation, b.convergence_generation);
  EXPECT_EQ(a.summary.evaluations, b.summary.evaluations);
  EXPECT_EQ(a.summary.stop_reason, b.summary.stop_reason);
}

}  // namespace test
