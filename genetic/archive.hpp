#pragma once
// What a run keeps of every design it evaluated, whatever its replacement throws away: the
// best feasible design (least overall fitness) and a bounded archive of the non-dominated
// feasible ones. Both are updated from each batch in individual order, so they depend only
// on the evaluations (any thread count, any evaluator, a resume from a checkpoint).
#include <algorithm>
#include <cstddef>
#include <vector>

#include "genetic/population.hpp"

namespace genetic {

// Makes `best` (0 or 1 individual) the feasible individual of least fitness among it and the
// assessed `batch` (the earlier of equals); true when one of the batch took its place.
template <std::size_t D>
bool keep_best(Population<D>& best, const Population<D>& batch) {
  std::size_t found = batch.size();
  double least = best.size() ? best.fitness[0] : infinity;
  for (std::size_t i = 0; i < batch.size(); ++i)
    if (batch.feasible[i] && batch.fitness[i] < least)
      found = i, least = batch.fitness[i];
  if (found == batch.size()) return false;
  best.resize(1);
  best.copy_from(batch, found, 0);
  return true;
}

// Adds the feasible individuals of the assessed `batch` that no member dominates or equals
// (in objectives) to `archive`, dropping the members they dominate; beyond `capacity` the most
// crowded members go, one at a time (Ranker::prune), except the member of least fitness.
template <std::size_t D>
void update_archive(Population<D>& archive, const Population<D>& batch, std::size_t capacity, Ranker& ranker,
                    Population<D>& scratch, std::vector<std::size_t>& members) {
  if (capacity == 0) return;
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (!batch.feasible[i]) continue;
    const auto f = batch.objectives_of(i);
    bool kept = true;
    for (std::size_t a = 0; a < archive.size() && kept; ++a) {
      const auto g = archive.objectives_of(a);
      kept = !dominates(g, f) && !std::equal(f.begin(), f.end(), g.begin());
    }
    if (!kept) continue;
    std::size_t n = 0;
    for (std::size_t a = 0; a < archive.size(); ++a)
      if (!dominates(f, archive.objectives_of(a))) {
        if (a != n) archive.copy_from(archive, a, n);
        ++n;
      }
    archive.resize(n);
    archive.push_back(batch, i);
  }
  if (archive.size() <= capacity) return;
  const auto least = std::size_t(std::min_element(archive.fitness.begin(), archive.fitness.end()) - archive.fitness.begin());
  members.clear();
  for (std::size_t a = 0; a < archive.size(); ++a)
    if (a != least) members.push_back(a);
  ranker.prune(archive, members, capacity - 1);
  members.push_back(least);
  std::sort(members.begin(), members.end());
  scratch = archive.shape();
  scratch.resize(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) scratch.copy_from(archive, members[k], k);
  std::swap(archive, scratch);
}

}  // namespace genetic
