#pragma once
// The MPI batch evaluator: rank 0 runs the genetic algorithm; each generation's batch is cut
// into one contiguous slice per rank, every rank evaluates its slice on its own threads
// (genetic::ThreadEvaluator) and the results come back to rank 0 in slice order. A result
// depends only on its genome, so the run is bit-identical to the threaded one whatever the
// number of ranks and threads.
//
// Messages (MPI_COMM_WORLD, rank 0 <-> worker): kSlice: uint64 count (0 ends the run) then,
// when count > 0, kGenes: count * loci * D doubles. Back, kResult: one status byte (0 ok,
// 1 the problem threw: the message follows) then count * objectives doubles, count *
// constraints doubles (genetic::Batch::constraint_values), count feasibility bytes and count uint32 failure codes (genetic::Batch::failure: why each
// infeasible one failed, so rank 0 need not evaluate it again to count it). Errors are MPI's
// default (fatal): a rank that dies makes mpirun end every rank, and the run directory keeps
// its last checkpoint (docs/scaling.md). Every wait tests and sleeps (mpi/wait.hpp): an idle
// rank does not spin.
#include <mpi.h>

#include <charconv>
#include <cstdint>
#include <limits>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "genetic/evaluator.hpp"
#include "base/errors.hpp"
#include "mpi/wait.hpp"

namespace hardpoint::mpi {

enum Tag : int { kSlice = 1, kGenes = 2, kResult = 3 };

inline int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
inline int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// Every rank's run must be rank 0's: rank 0's fingerprint goes to every rank and all of them
// learn the lowest rank whose own differs; then every rank throws InputError naming it (a
// rank reading another study, model or options would otherwise change the results quietly).
inline void require_same_run(std::uint64_t fingerprint) {
  std::uint64_t leader = fingerprint;
  MPI_Request request;
  MPI_Ibcast(&leader, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request);
  wait(request);
  const int none = std::numeric_limits<int>::max();
  int mine = leader == fingerprint ? none : world_rank(), first = none;
  MPI_Iallreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &request);
  wait(request);
  if (first == none) return;
  char text[17];
  const auto end = std::to_chars(text, text + 16, leader, 16).ptr;
  throw InputError("hardpoint-mpi: MPI rank " + std::to_string(first) +
                   " does not run what rank 0 runs (another study file, model file or option; rank 0's run " +
                   std::string(text, end) + "): every rank must read the same files with the same options");
}

// Individuals [first, first + count) of a batch of n for `rank` of `ranks`: contiguous slices
// whose sizes differ by at most one.
struct Slice {
  std::size_t first, count;
};
inline Slice slice_of(std::size_t n, int rank, int ranks) {
  const std::size_t r = static_cast<std::size_t>(rank), k = static_cast<std::size_t>(ranks);
  const std::size_t base = n / k, extra = n % k;
  return {r * base + std::min(r, extra), base + (r < extra ? 1 : 0)};
}

// Rank 0's evaluator. Its destructor ends the workers' serve() loops, so every way out of
// the run (done, stopped, an exception) releases them.
template <class P>
class Evaluator final : public genetic::Evaluator<P> {
  static constexpr std::size_t D = P::dimension;

 public:
  Evaluator(const P& problem, std::size_t threads) : local_(problem, threads), ranks_(world_size()) {}
  ~Evaluator() override {
    std::uint64_t stop = 0;
    for (int r = 1; r < ranks_; ++r) MPI_Send(&stop, 1, MPI_UINT64_T, r, kSlice, MPI_COMM_WORLD);
  }
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  void evaluate(const genetic::Batch<D>& batch) override {
    const std::size_t n = batch.size();
    std::vector<MPI_Request> sent;
    counts_.assign(static_cast<std::size_t>(ranks_), 0);
    for (int r = 1; r < ranks_; ++r) {
      const Slice s = slice_of(n, r, ranks_);
      counts_[r] = s.count;
      sent.emplace_back();
      MPI_Isend(&counts_[r], 1, MPI_UINT64_T, r, kSlice, MPI_COMM_WORLD, &sent.back());
      if (s.count == 0) continue;
      const auto genes = batch.genes.subspan(s.first * batch.loci, s.count * batch.loci);
      sent.emplace_back();
      MPI_Isend(genes.data(), static_cast<int>(genes.size() * D), MPI_DOUBLE, r, kGenes, MPI_COMM_WORLD,
                &sent.back());
    }
    // Every result is received even after an error, so no rank is left blocked in a send.
    std::exception_ptr error;
    try {
      local_.evaluate(batch.slice(0, slice_of(n, 0, ranks_).count));
    } catch (...) {
      error = std::current_exception();
    }
    wait_all(sent);
    for (int r = 1; r < ranks_; ++r) {
      const Slice s = slice_of(n, r, ranks_);
      if (s.count == 0) continue;
      MPI_Status status = probe(r, kResult);
      int bytes = 0;
      MPI_Get_count(&status, MPI_BYTE, &bytes);
      buffer_.resize(static_cast<std::size_t>(bytes));
      MPI_Recv(buffer_.data(), bytes, MPI_BYTE, r, kResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const std::string problem = unpack(batch.slice(s.first, s.count));
      if (!problem.empty() && !error)
        error = std::make_exception_ptr(std::runtime_error("MPI rank " + std::to_string(r) + ": " + problem));
    }
    if (error) std::rethrow_exception(error);
  }

 private:
  // Copies a worker's reply in buffer_ into its slice; returns what went wrong, if anything.
  std::string unpack(const genetic::Batch<D>& out) const {
    if (!buffer_.empty() && buffer_[0] == 1) return std::string(buffer_.begin() + 1, buffer_.end());
    const std::size_t objectives = out.objective_values.size() * sizeof(double),
                      values = objectives + out.constraint_values.size() * sizeof(double),
                      codes = out.size() * sizeof(std::uint32_t);
    if (buffer_.size() != 1 + values + out.size() + codes || buffer_[0] != 0)
      return "a reply of " + std::to_string(buffer_.size()) + " bytes, expected " +
             std::to_string(1 + values + out.size() + codes);
    std::memcpy(out.objective_values.data(), buffer_.data() + 1, objectives);
    std::memcpy(out.constraint_values.data(), buffer_.data() + 1 + objectives, values - objectives);
    std::memcpy(out.feasible.data(), buffer_.data() + 1 + values, out.size());
    if (!out.failure.empty()) std::memcpy(out.failure.data(), buffer_.data() + 1 + values + out.size(), codes);
    return {};
  }

  genetic::ThreadEvaluator<P> local_;
  int ranks_;
  std::vector<std::uint64_t> counts_;  // kept alive until the sends complete
  std::vector<char> buffer_;
};

// A worker rank: evaluates the slices rank 0 sends, on `threads` threads, until rank 0 ends
// the run. An exception of the problem (other than its EvaluationError) goes back to rank 0.
template <class P>
void serve(const P& problem, std::size_t threads) {
  constexpr std::size_t D = P::dimension;
  genetic::ThreadEvaluator<P> local(problem, threads);
  const std::size_t loci = problem.loci().size(), objectives = problem.objective_count(),
                    constraints = genetic::constraint_count(problem);
  std::vector<genetic::Gene<D>> genes;
  std::vector<double> values;  // every objective value, then every constraint value
  std::vector<std::uint8_t> feasible;
  std::vector<std::uint32_t> failure;
  std::vector<char> reply;
  for (;;) {
    std::uint64_t count = 0;
    MPI_Request request;
    MPI_Irecv(&count, 1, MPI_UINT64_T, 0, kSlice, MPI_COMM_WORLD, &request);
    wait(request);
    if (count == 0) return;
    genes.resize(count * loci);
    MPI_Recv(genes.data(), static_cast<int>(genes.size() * D), MPI_DOUBLE, 0, kGenes, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    values.resize(count * (objectives + constraints));
    feasible.resize(count);
    failure.resize(count);
    try {
      const std::span<double> all(values);
      local.evaluate({loci, objectives, genes, all.first(count * objectives), feasible, failure, constraints,
                      all.subspan(count * objectives)});
      const std::size_t bytes = values.size() * sizeof(double);
      reply.assign(1 + bytes + count + count * sizeof(std::uint32_t), 0);
      std::memcpy(reply.data() + 1, values.data(), bytes);
      std::memcpy(reply.data() + 1 + bytes, feasible.data(), count);
      std::memcpy(reply.data() + 1 + bytes + count, failure.data(), count * sizeof(std::uint32_t));
    } catch (const std::exception& e) {
      const std::string message = e.what();
      reply.assign(1, 1);
      reply.insert(reply.end(), message.begin(), message.end());
    }
    MPI_Isend(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD, &request);
    wait(request);
  }
}

}  // namespace hardpoint::mpi
