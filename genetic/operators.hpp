#pragma once
// Variation: the offspring of two parents' genomes under the run's crossover and mutation.
#include <cstddef>
#include <span>
#include <variant>

#include "genetic/options.hpp"
#include "genetic/random.hpp"
#include "genetic/region.hpp"

namespace genetic {

// Mutates the gene with probability mutation_rate (every coordinate of a mutated gene moves).
template <std::size_t D>
void mutate(Gene<D>& gene, const Region<D>& region, const Options& options, Random& random) {
  if (random.uniform() >= options.mutation_rate) return;
  std::visit([&](const auto& m) { m.mutate(gene, region, random); }, options.mutation);
}

// Writes one offspring: crossover of a and b (or a copy of a), mutation, then hard regions
// return every gene to their nearest point. Differential evolution's crossover varies a with
// `donors` instead (b unused).
template <std::size_t D>
void make_child(std::span<const Gene<D>> a, std::span<const Gene<D>> b, std::span<const Locus<D>> loci,
                const Options& options, Random& random, std::span<Gene<D>> child, const Donors<D>& donors = {}) {
  const bool crossover = random.uniform() < options.crossover_rate;
  const auto* de = crossover ? std::get_if<DifferentialEvolution>(&options.crossover) : nullptr;
  if (de) de->vary(a, donors, random, child);
  for (std::size_t l = 0; l < loci.size(); ++l) {
    const Region<D>& region = loci[l].region;
    if (!de) child[l] = crossover ? cross(a[l], b[l], region, options.crossover, random) : a[l];
    mutate(child[l], region, options, random);
    if (region.hard()) child[l] = region.nearest(child[l]);
  }
}

}  // namespace genetic
