#pragma once
// Checkpoint files: the whole run state as text, doubles as hexfloats so they round-trip
// exactly. Random streams are derived from (seed, generation, individual), so the seed and the
// last logged generation are the generator state; ranks and fitness are recomputed on load.
// The caller's fingerprint of its problem is written in and checked on load (a checkpoint of
// another problem of the same shape is refused), and a checksum of the whole text ends the
// file (a truncated or altered file is refused).
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/errors.hpp"
#include "genetic/log.hpp"
#include "genetic/population.hpp"

namespace genetic {

template <std::size_t D>
struct State {
  Population<D> population;
  std::vector<GenerationLog> log;
  Population<D> best;              // the best feasible design evaluated so far (0 or 1: archive.hpp)
  std::size_t best_generation = 0;  // the generation that evaluated it
  Population<D> archive;           // the non-dominated feasible designs evaluated so far
};

// A checkpoint that cannot be read, is corrupt or belongs to another run: bad input.
struct CheckpointError : hardpoint::InputError {
  using hardpoint::InputError::InputError;
};

// Writes text to path whole or not at all (the caller may pass its own file writer).
using FileWriter = std::function<void(const std::filesystem::path&, const std::string&)>;

namespace detail {

inline constexpr std::string_view checkpoint_magic = "hardpoint-genetic-checkpoint";
inline constexpr std::uint64_t checkpoint_version = 3;

// FNV-1a, 64 bits: enough to tell a damaged file, not a defence against a forged one.
inline std::uint64_t checksum(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A temporary beside path, renamed over it.
inline void write_replacing(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc | std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary);
      throw CheckpointError("checkpoint " + path.string() + ": write failed");
    }
  }
  std::filesystem::rename(temporary, path);
}

inline void put(std::ostream& out, double x) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::hex).ptr;
  out << ' ' << std::string_view(buffer, static_cast<std::size_t>(end - buffer));
}
inline void put(std::ostream& out, std::uint64_t x) { out << ' ' << x; }

// Reads the checkpoint line by line, reporting the file, line and expectation on any error.
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CheckpointError("checkpoint " + path.string() + ": cannot open for reading");
    std::ostringstream text;
    text << in.rdbuf();
    text_ = text.str();
    in_.str(text_);
  }
  // A checkpoint's text from elsewhere (a part of a file, a message); `name` stands for the file.
  CheckpointReader(std::string name, std::string text) : path_(std::move(name)), text_(std::move(text)) {
    in_.str(text_);
  }
  // Starts the next line, which must begin with `keyword` (nothing to check when empty).
  void line(std::string_view keyword, std::string_view expected) {
    std::string text;
    ++number_;
    start_ = in_.tellg();
    if (!std::getline(in_, text)) fail(expected, "end of file");
    fields_.clear();
    fields_.str(text);
    what_ = expected;
    if (!keyword.empty() && word() != keyword) fail(expected, text);
  }
  // The last line: the checksum of everything before it, then nothing.
  void verify_checksum() {
    line("checksum", "'checksum <16 hex digits>'");
    const std::string w = word();
    std::uint64_t stored = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), stored, 16);
    if (r.ec != std::errc{} || r.ptr != w.data() + w.size()) fail(what_, "'" + w + "'");
    if (stored != checksum(std::string_view(text_).substr(0, static_cast<std::size_t>(start_))))
      throw CheckpointError("checkpoint " + path_.string() +
                            ": the checksum does not match the content; the file is damaged");
    std::string rest;
    if (fields_ >> rest || in_ >> rest) fail("the end of the file after the checksum", "'" + rest + "'");
  }
  std::size_t size() const { return text_.size(); }
  std::string name() const { return path_.string(); }
  // The next `bytes` bytes as they are, after the current line (e.g. an embedded checkpoint).
  std::string take(std::size_t bytes) {
    std::string out(std::min(bytes, text_.size()), '\0');
    in_.read(out.data(), static_cast<std::streamsize>(out.size()));
    if (static_cast<std::size_t>(in_.gcount()) != bytes) fail(std::to_string(bytes) + " bytes", "end of file");
    number_ += static_cast<std::size_t>(std::count(out.begin(), out.end(), '\n'));
    return out;
  }
  std::string word() {
    std::string w;
    if (!(fields_ >> w)) fail(what_, "a missing field");
    return w;
  }
  template <class T>
  T number() {
    const std::string w = word();
    T value{};
    std::from_chars_result r;
    if constexpr (std::is_floating_point_v<T>)
      r = std::from_chars(w.data(), w.data() + w.size(), value, std::chars_format::hex);
    else
      r = std::from_chars(w.data(), w.data() + w.size(), value);
    if (r.ec != std::errc{} || r.ptr != w.data() + w.size()) fail(what_, "'" + w + "'");
    return value;
  }
  [[noreturn]] void fail(std::string_view expected, std::string_view got) const {
    throw CheckpointError("checkpoint " + path_.string() + " line " + std::to_string(number_) +
                             ": expected " + std::string(expected) + ", got " + std::string(got));
  }

 private:
  std::filesystem::path path_;
  std::string text_;
  std::istringstream in_, fields_;
  std::streampos start_ = 0;
  std::string what_;
  std::size_t number_ = 0;
};

// text followed by its checksum line.
inline std::string with_checksum(const std::string& text) {
  char hex[17];
  const auto end = std::to_chars(hex, hex + 16, checksum(text), 16).ptr;
  return text + "checksum " + std::string(hex, end) + '\n';
}

}  // namespace detail

namespace detail {

// One line per individual: "individual <evaluated>", its genes, objectives and constraints.
template <std::size_t D>
void put_individuals(std::ostream& out, const Population<D>& pop) {
  for (std::size_t i = 0; i < pop.size(); ++i) {
    out << "individual " << int{pop.evaluated[i]};
    for (const auto& gene : pop.genome(i))
      for (double x : gene) put(out, x);
    for (double f : pop.objectives_of(i)) put(out, f);
    for (double g : pop.constraints_of(i)) put(out, g);
    out << '\n';
  }
}

}  // namespace detail

// The checkpoint text of a state.
template <std::size_t D>
std::string checkpoint_text(std::uint64_t seed, std::uint64_t fingerprint, const State<D>& state) {
  const auto& pop = state.population;
  std::ostringstream out;
  out << detail::checkpoint_magic << ' ' << detail::checkpoint_version << "\nseed " << seed << "\nproblem "
      << fingerprint << "\nshape " << D << ' ' << pop.loci << ' ' << pop.objectives << ' ' << pop.constraints << ' '
      << pop.size() << "\nlog " << state.log.size() << '\n';
  for (const auto& r : state.log) {
    out << "row";
    for (std::uint64_t v : {r.generation, r.evaluations, r.failed_evaluations, r.feasible, r.ranks, r.rank1_size})
      detail::put(out, v);
    for (double v :
         {r.best_fitness, r.best_ever_fitness, r.mean_fitness, r.fitness_std, r.selection_pressure, r.elapsed_seconds})
      detail::put(out, v);
    out << '\n';
  }
  detail::put_individuals(out, pop);
  out << "best " << state.best.size() << ' ' << state.best_generation << '\n';
  detail::put_individuals(out, state.best);
  out << "archive " << state.archive.size() << '\n';
  detail::put_individuals(out, state.archive);
  return detail::with_checksum(out.str());
}

// Writes the state whole or not at all, with `write` or else to a temporary renamed over path.
template <std::size_t D>
void save_checkpoint(const std::filesystem::path& path, std::uint64_t seed, std::uint64_t fingerprint,
                     const State<D>& state, const FileWriter& write = {}) {
  const std::string text = checkpoint_text(seed, fingerprint, state);
  write ? write(path, text) : detail::write_replacing(path, text);
}

namespace detail {

// `count` individual lines into pop (whose shape is set).
template <std::size_t D>
void read_individuals(CheckpointReader& in, Population<D>& pop, std::size_t count) {
  pop.resize(count);
  const std::size_t values = pop.loci * D + pop.objectives + pop.constraints;
  for (std::size_t i = 0; i < count; ++i) {
    in.line("individual", "'individual <0|1>' and " + std::to_string(values) + " hexfloats");
    pop.evaluated[i] = in.number<std::uint8_t>() != 0;
    for (auto& gene : pop.genome(i))
      for (double& x : gene) x = in.number<double>();
    for (double& f : pop.objectives_of(i)) f = in.number<double>();
    for (double& g : pop.constraints_of(i)) g = in.number<double>();
  }
}

// The state in a checkpoint's text, checked as load_checkpoint() says. The caller assesses the
// populations (fitness, violation and feasibility are not stored).
template <std::size_t D>
State<D> read_checkpoint(CheckpointReader& in, std::uint64_t seed, std::uint64_t fingerprint, std::size_t loci,
                         std::size_t objectives, std::size_t population_size, std::size_t constraints = 0) {
  const auto expect = [&](std::string_view field, std::uint64_t wanted) {
    const auto got = in.number<std::uint64_t>();
    if (got != wanted) in.fail(std::string(field) + " " + std::to_string(wanted), std::to_string(got));
  };
  in.line(detail::checkpoint_magic, "'hardpoint-genetic-checkpoint 3'");
  expect("version", detail::checkpoint_version);
  in.line("seed", "'seed <the options' seed>'");
  expect("seed", seed);
  in.line("problem", "'problem <fingerprint>'");
  const auto got = in.number<std::uint64_t>();
  if (got != fingerprint)
    throw CheckpointError("checkpoint " + in.name() +
                          " was written for another problem (another study, other design variables)");
  in.line("shape", "'shape <dimension> <loci> <objectives> <constraints> <population_size>'");
  expect("dimension", D);
  expect("loci", loci);
  expect("objectives", objectives);
  expect("constraints", constraints);
  expect("population_size", population_size);
  in.line("log", "'log <rows>'");
  State<D> state;
  const auto rows = in.number<std::size_t>();
  if (rows > in.size()) in.fail("a row count the file can hold", std::to_string(rows));
  state.log.resize(rows);
  if (state.log.empty()) in.fail("at least one log row", "0");
  for (auto& r : state.log) {
    in.line("row", "'row' and 6 integers and 6 hexfloats");
    for (std::size_t* v :
         {&r.generation, &r.evaluations, &r.failed_evaluations, &r.feasible, &r.ranks, &r.rank1_size})
      *v = in.number<std::size_t>();
    for (double* v : {&r.best_fitness, &r.best_ever_fitness, &r.mean_fitness, &r.fitness_std,
                      &r.selection_pressure, &r.elapsed_seconds})
      *v = in.number<double>();
  }
  for (auto* pop : {&state.population, &state.best, &state.archive}) {
    pop->loci = loci;
    pop->objectives = objectives;
    pop->constraints = constraints;
  }
  detail::read_individuals(in, state.population, population_size);
  in.line("best", "'best <0|1> <generation>'");
  const auto best = in.number<std::size_t>();
  if (best > 1) in.fail("'best <0|1> <generation>'", std::to_string(best));
  state.best_generation = in.number<std::size_t>();
  detail::read_individuals(in, state.best, best);
  in.line("archive", "'archive <members>'");
  const auto members = in.number<std::size_t>();
  if (members > in.size()) in.fail("a member count the file can hold", std::to_string(members));
  detail::read_individuals(in, state.archive, members);
  in.verify_checksum();
  return state;
}

}  // namespace detail

// Reads a checkpoint written for the same seed, problem fingerprint and shape; throws
// CheckpointError naming the file, line and what was expected otherwise.
template <std::size_t D>
State<D> load_checkpoint(const std::filesystem::path& path, std::uint64_t seed, std::uint64_t fingerprint,
                         std::size_t loci, std::size_t objectives, std::size_t population_size,
                         std::size_t constraints = 0) {
  detail::CheckpointReader in(path);
  return detail::read_checkpoint<D>(in, seed, fingerprint, loci, objectives, population_size, constraints);
}

}  // namespace genetic
