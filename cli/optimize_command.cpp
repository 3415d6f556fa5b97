// `hardpoint optimize STUDY --out RUN_DIR` and `hardpoint optimize --resume RUN_DIR`.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <limits>
#include <chrono>
#include <cmath>
#include <optional>
#include <csignal>
#include <filesystem>
#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/evaluation.hpp"
#include "study/run.hpp"

namespace hardpoint::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop = true; }

std::string duration(double s) {
  if (!std::isfinite(s)) return "?";
  return s < 120 ? fmt::format("{:.0f}s", s) : fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
}

// One progress line on stderr, at most twice a second: redrawn in place on a terminal,
// a new line every 10 s otherwise (logs stay readable).
class Progress {
 public:
  Progress(const genetic::Options& o, bool quiet) : options_(o), quiet_(quiet), tty_(::isatty(2)) {}
  void operator()(const genetic::GenerationLog& r) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(tty_ ? 500 : 10000) && r.generation != 0) return;
    last_ = now;
    const double rate = r.elapsed_seconds > 0 ? double(r.evaluations) / r.elapsed_seconds : 0;
    double remaining = std::numeric_limits<double>::infinity();
    if (options_.max_generations > 0 && r.generation > 0)
      remaining = r.elapsed_seconds / double(r.generation) * double(options_.max_generations - r.generation);
    if (options_.max_evaluations > 0 && rate > 0)
      remaining = std::min(remaining, double(options_.max_evaluations - r.evaluations) / rate);
    if (options_.max_seconds > 0) remaining = std::min(remaining, options_.max_seconds - r.elapsed_seconds);
    fmt::print(stderr, "{}gen {} | {:.0f} eval/s | best {:.5g} | mean {:.5g} | pressure {:.3f} | failed {} | {} elapsed, ~{} left{}",
               tty_ ? "\r\033[K" : "", r.generation, rate, r.best_fitness, r.mean_fitness, r.selection_pressure,
               r.failed_evaluations, duration(r.elapsed_seconds), duration(remaining), tty_ ? "" : "\n");
  }
  ~Progress() {
    if (!quiet_ && tty_) fmt::print(stderr, "\n");
  }

 private:
  const genetic::Options& options_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point last_{};
};

// The command's arguments; every setting given is an override recorded in run.json.
struct OptimizeArgs {
  std::string study, out, resume;  // STUDY and --out, or --resume
  study::Overrides overrides;
  bool no_polish = false;
  bool quiet = false;  // no progress line, no polish line
};

void optimize(const OptimizeArgs& a) {
  study::RunOptions o;
  o.resume = !a.resume.empty();
  o.dir = o.resume ? a.resume : a.out;
  o.study_file = a.study;
  o.overrides = a.overrides;
  if (a.no_polish) o.overrides.polish = false;
  study::RunCallbacks cb;
  std::optional<Progress> progress;
  cb.on_generation = [&](const genetic::GenerationLog& row) {
    if (progress) (*progress)(row);
    return true;
  };
  cb.stop_requested = [] { return g_stop.load(); };
  cb.note = [&](const std::string& text) {
    if (!a.quiet || text.starts_with("warning: ")) fmt::print(stderr, "{}\n", text);
  };
  cb.start_evaluation = [&](const study::StudyProblem& problem, std::size_t threads, std::uint64_t fingerprint) {
    study::RunEvaluation e = start_evaluation(problem, threads, fingerprint);
    if (e.leader) progress.emplace(problem.study().ga, a.quiet);
    return e;
  };
  g_stop = false;
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const study::RunSummary r = study::run(o, cb);
  progress.reset();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!r.leader) return;
  const auto& s = r.ga;
  if (r.resumed)
    fmt::print("resumed at generation {}: {} evaluations in this run\n", r.resumed->generation, r.resumed->evaluations);
  fmt::print("{}: {} generations, {} evaluations ({} failed) in {} on {} ({:.0f} eval/s)\n"
             "best overall fitness {:.6g}, converged at generation {}; results in {}\n",
             r.study_name, s.generations, s.evaluations, s.failed_evaluations, duration(s.wall_seconds), r.where,
             double(s.evaluations) / std::max(s.wall_seconds, 1e-9), r.best_fitness, r.convergence_generation,
             r.dir.string());
  if (r.polish)
    fmt::print("polish: {} evaluations ({} failed) in {}: best overall fitness {:.6g} -> {:.6g}\n",
               r.polish->evaluations, r.polish->failed, duration(r.polish->wall_seconds), r.polish->before,
               r.polish->after);
  if (!r.complete)
    throw Incomplete(fmt::format("stopped by a signal; results so far written; continue with: hardpoint optimize --resume {}",
                                 r.dir.string()));
  if (!r.feasible)
    throw Incomplete(fmt::format("no feasible design among those evaluated{}; the run is written with the baseline "
                                 "as its best design and no best.yaml ({})",
                                 r.violated_most.empty() ? "" : "; the least infeasible breaks " + r.violated_most,
                                 r.dir.string()));
}

}  // namespace

// A whole number from min to max in plain digits: CLI11's own conversion would let "-1" or
// "18446744073709551616" through as some other number.
CLI::Validator whole(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [=](const std::string& text) {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || end != text.data() + text.size() || v < min || v > max)
          return fmt::format("expected a whole number from {} to {}, got '{}'", min, max, text);
        return std::string();
      },
      fmt::format("{}..{}", min, max));
}

void add_optimize_command(CLI::App& app) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand("optimize", "Run an optimization study (docs/study.md)");
  cmd->add_option("study", a->study, "Study file (YAML)");
  cmd->add_option("--out", a->out, "Run directory to write");
  cmd->add_option("--resume", a->resume, "Continue an interrupted run from its directory");
  cmd->add_option("--threads", a->overrides.threads, "Evaluation threads (results do not depend on it)")->check(whole(1, 1024));
  cmd->add_option("--seed", a->overrides.seed, "Random seed: one seed fixes the run")
      ->check(whole(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--population", a->overrides.population, "Population size")->check(whole(2, 1000000));
  cmd->add_option("--generations", a->overrides.generations, "Stop after this many generations")->check(whole(0, 1000000000));
  cmd->add_option("--evaluations", a->overrides.evaluations, "Stop before exceeding this many evaluations (0: no limit)")
      ->check(whole(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--time-limit", a->overrides.time_limit, "Stop after this many seconds")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-polish", a->no_polish, "Skip the study's polish stage (kept by --resume)");
  cmd->add_flag("--quiet", a->quiet, "No progress line");
  cmd->callback([a] { optimize(*a); });
}

}  // namespace hardpoint::cli
