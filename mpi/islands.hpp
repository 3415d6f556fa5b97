#pragma once
// The genetic library's islands over MPI ranks (genetic/islands.hpp): each rank holds a block
// of islands and evolves them on its own threads; the ranks meet only at the sync points
// (migrations, checkpoints, the end) through the collectives below, each waited on without
// spinning (mpi/wait.hpp).
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "genetic/islands.hpp"
#include "mpi/wait.hpp"

namespace hardpoint::mpi {

class IslandNetwork final : public genetic::IslandNetwork {
 public:
  IslandNetwork() {
    int r = 0, n = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    rank_ = static_cast<std::size_t>(r);
    size_ = static_cast<std::size_t>(n);
  }
  std::size_t size() const override { return size_; }
  std::size_t rank() const override { return rank_; }
  std::string all_gather(const std::string& mine) override { return collect(mine, true); }
  std::string gather(const std::string& mine) override { return collect(mine, false); }
  std::uint8_t broadcast(std::uint8_t value) override {
    MPI_Request request;
    MPI_Ibcast(&value, 1, MPI_UINT8_T, 0, MPI_COMM_WORLD, &request);
    wait(request);
    return value;
  }

 private:
  // Every rank's bytes in rank order, on every rank (all) or on rank 0.
  std::string collect(const std::string& mine, bool all) {
    const int n = static_cast<int>(size_);
    int size = static_cast<int>(mine.size());
    std::vector<int> sizes(size_), offsets(size_);
    MPI_Request request;
    if (all) MPI_Iallgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD, &request);
    else MPI_Igather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
    wait(request);
    std::size_t total = 0;
    for (int r = 0; r < n; ++r) {
      offsets[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(sizes[r]);
    }
    std::string out(all || rank_ == 0 ? total : 0, '\0');
    if (all)
      MPI_Iallgatherv(mine.data(), size, MPI_CHAR, out.data(), sizes.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD,
                      &request);
    else
      MPI_Igatherv(mine.data(), size, MPI_CHAR, out.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD,
                   &request);
    wait(request);
    return out;
  }

  std::size_t rank_ = 0, size_ = 1;
};

}  // namespace hardpoint::mpi
