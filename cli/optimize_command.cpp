// `hardpoint optimize STUDY --out RUN_DIR` and `hardpoint optimize --resume RUN_DIR`.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <limits>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/evaluation.hpp"
#include "cli/optimize.hpp"
#include "io/atomic_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"

namespace hardpoint::cli {
namespace {

namespace fs = std::filesystem;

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

// With --resume the run continues from its checkpoint with the settings it started with:
// --threads, --generations, --evaluations and --time-limit apply (they do not change the
// path of the run, only where it stops), --seed and --population must not differ.
void apply_resume_options(const OptimizeArgs& a, const io::RunRecord& record, genetic::Options& ga) {
  const auto refuse = [&](const char* option, auto given, auto recorded) {
    if (given != recorded)
      throw InputError(fmt::format("optimize --resume: {} {} differs from the run's {}; a resumed run keeps its "
                                   "seed and population (start a new run instead)", option, given, recorded));
  };
  if (a.seed) refuse("--seed", *a.seed, record.ga.seed);
  if (a.population) refuse("--population", *a.population, record.ga.population_size);
  ga.seed = record.ga.seed;
  ga.population_size = record.ga.population_size;
  ga.max_generations = a.generations.value_or(record.ga.max_generations);
  ga.max_evaluations = a.evaluations.value_or(record.ga.max_evaluations);
  ga.max_seconds = a.time_limit.value_or(record.ga.max_seconds);
  ga.threads = a.threads.value_or(record.ga.threads);
}

}  // namespace

OptimizeOutcome run_optimize(const OptimizeArgs& a) {
  const bool resuming = !a.resume.empty();
  if (resuming == !a.study.empty() || (!resuming && a.out.empty()))
    throw InputError("optimize: give STUDY --out RUN_DIR, or --resume RUN_DIR");
  const fs::path dir = resuming ? fs::path(a.resume) : fs::path(a.out);
  io::RunRecord record;
  if (resuming) {
    record = io::read_record(dir);
    if (record.complete) throw InputError(fmt::format("{}: this run is complete; nothing to resume", dir.string()));
  }
  const fs::path study_file = resuming ? fs::path(record.study_file) : fs::absolute(a.study);
  study::Study study = io::read_study(study_file);
  genetic::Options& ga = study.ga;
  if (resuming) {
    apply_resume_options(a, record, ga);
  } else {
    if (a.threads) ga.threads = *a.threads;
    if (a.seed) ga.seed = *a.seed;
    if (a.population) ga.population_size = *a.population;
    if (a.generations) ga.max_generations = *a.generations;
    if (a.evaluations) ga.max_evaluations = *a.evaluations;
    if (a.time_limit) ga.max_seconds = *a.time_limit;
  }
  const fs::path checkpoint = dir / "checkpoint.ga";
  ga.checkpoint_path = checkpoint.string();
  ga.checkpoint_every = 25;
  ga.validate();
  const std::uint64_t fingerprint = io::study_fingerprint(study_file, study);

  std::optional<study::StudyProblem> problem;
  try {
    problem.emplace(std::move(study));
  } catch (const study::StudyError& e) {
    throw InputError(fmt::format("{}: {}", study_file.string(), e.what()));
  }
  Evaluation evaluation = start_evaluation(*problem, problem->study().ga.threads);
  if (!evaluation.leader) return OptimizeOutcome{false, {}, {}, {}, {}, 0, 0, false, false, std::nullopt, std::nullopt};  // an MPI worker: rank 0 wrote the run
  for (const std::string& w : problem->warnings()) fmt::print(stderr, "warning: {}\n", w);

  fs::create_directories(dir);
  const io::RunLock lock(dir);  // held until the run is written: a second run here is refused
  if (resuming && !fs::exists(checkpoint))
    throw InputError(fmt::format("{}: missing; the run cannot be resumed (start it again with --out)",
                                 checkpoint.string()));
  if (!resuming) io::clear_run(dir);  // a finished run's files, curves/ included, do not linger
  record.study_file = study_file.string();
  record.hardpoint_version = HARDPOINT_VERSION;
  record.ga = problem->study().ga;
  record.complete = false;
  if (!resuming && !(fs::exists(dir / "study.yaml") && fs::equivalent(study_file, dir / "study.yaml")))
    fs::copy_file(study_file, dir / "study.yaml", fs::copy_options::overwrite_existing);
  io::write_record(dir, record);

  g_stop = false;
  if (a.handle_signals) {
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
  }
  const genetic::Options& opts = problem->study().ga;
  // Infeasible designs by reason, one entry per generation; a resumed run starts from those of
  // the generations its checkpoint holds.
  std::vector<study::FailureCounts> failures;
  if (resuming) {
    try {
      const std::size_t generations = genetic::load_checkpoint<3>(checkpoint, opts.seed, fingerprint, problem->loci().size(),
                                                                  problem->objective_count(), opts.population_size)
                                          .log.size();
      failures = io::read_failures(dir, problem->study(), generations);
    } catch (const genetic::CheckpointError& e) {
      throw InputError(fmt::format("{}; {} cannot be resumed", e.what(), dir.string()));
    }
  }
  if (!evaluation.evaluator) evaluation.evaluator = std::make_unique<genetic::ThreadEvaluator<study::StudyProblem>>(*problem, opts.threads);
  study::FailureCounter counter(*problem, *evaluation.evaluator, failures);
  genetic::Start<3> start;
  start.fingerprint = fingerprint;
  start.write_checkpoint = [&](const fs::path& file, const std::string& text) {
    io::write_failures(dir, problem->study(), failures);  // first: a crash between leaves it ahead, never behind
    io::write_file(file, text);
  };
  if (resuming) start.resume_from = checkpoint;
  else if (problem->study().include_baseline) start.initial_genomes.push_back(problem->baseline_genome());
  const genetic::Result<3> result = [&] {
    Progress progress(opts, a.quiet);
    try {
      return genetic::optimize(*problem, opts, [&](const genetic::GenerationLog& row) {
        progress(row);
        const bool more = !a.on_generation || a.on_generation(row);
        return g_stop || !more ? genetic::Action::stop : genetic::Action::proceed;
      }, start, &counter);
    } catch (const genetic::CheckpointError& e) {
      throw InputError(fmt::format("{}; {} cannot be resumed", e.what(), dir.string()));
    }
  }();
  record.complete = result.summary.stop_reason != genetic::StopReason::callback;
  // The polish stage runs after a complete GA; a resumed run redoes it from the same start, so
  // an interrupted polish resumes to the same result.
  std::optional<study::PolishResult<3>> polished;
  const study::PolishOptions& polish = problem->study().polish;
  const bool any_feasible = result.best.size() > 0;
  if (record.complete && polish.enabled && !a.no_polish && any_feasible) {
    // From the best design ever evaluated, or from every rank-1 member of the final population.
    const auto& pop = result.population;
    std::vector<std::vector<genetic::Gene<3>>> starts{{result.best.genome(0).begin(), result.best.genome(0).end()}};
    if (polish.from == study::PolishOptions::From::rank1) {
      std::vector<std::size_t> from = result.pareto_set;
      std::sort(from.begin(), from.end(), [&](std::size_t i, std::size_t j) {
        return pop.fitness[i] < pop.fitness[j] || (pop.fitness[i] == pop.fitness[j] && i < j);
      });
      starts.clear();
      for (std::size_t i : from) starts.emplace_back(pop.genome(i).begin(), pop.genome(i).end());
    }
    if (!a.quiet) fmt::print(stderr, "polish: BOBYQA from {} design{}, up to {} evaluations each\n", starts.size(),
                             starts.size() == 1 ? "" : "s", polish.evaluations);
    polished = study::polish(*problem, starts, polish, [] { return g_stop.load(); }, problem->study().ga.overall);
    record.complete = !polished->stopped;
  }
  if (a.handle_signals) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }

  const bool feasible = io::write_run(dir, *problem, result, record, failures, polished ? &*polished : nullptr);
  OptimizeOutcome o{true,
                    problem->study().name,
                    evaluation.where,
                    dir,
                    result.summary,
                    any_feasible ? result.best.fitness[0] : genetic::infinity,
                    result.convergence_generation,
                    record.complete,
                    feasible,
                    std::nullopt,
                    std::nullopt};
  if (!feasible) {  // the least infeasible design (Deb's rules: the least violation) says why
    std::vector<std::size_t> order;
    genetic::sort_best_first(result.population, genetic::Ordering::overall, order);
    if (result.population.evaluated[order[0]]) o.violated_most = problem->violated_most(result.population.genome(order[0]));
  }
  if (resuming)  // the log has a row per generation, from 0
    o.resumed = OptimizeOutcome::Resumed{result.first_generation,
                                         result.summary.evaluations - result.log.at(result.first_generation).evaluations};
  if (polished)
    o.polish = OptimizeOutcome::Polish{polished->evaluations, polished->failed, polished->wall_seconds,
                                       polished->starts.front().before, polished->starts[polished->best].after};
  return o;
}

namespace {

void optimize(const OptimizeArgs& a) {
  const OptimizeOutcome o = run_optimize(a);
  if (!o.leader) return;
  const auto& s = o.summary;
  if (o.resumed)
    fmt::print("resumed at generation {}: {} evaluations in this run\n", o.resumed->generation, o.resumed->evaluations);
  fmt::print("{}: {} generations, {} evaluations ({} failed) in {} on {} ({:.0f} eval/s)\n"
             "best overall fitness {:.6g}, converged at generation {}; results in {}\n",
             o.study_name, s.generations, s.evaluations, s.failed_evaluations, duration(s.wall_seconds), o.where,
             double(s.evaluations) / std::max(s.wall_seconds, 1e-9), o.best_fitness, o.convergence_generation,
             o.dir.string());
  if (o.polish)
    fmt::print("polish: {} evaluations ({} failed) in {}: best overall fitness {:.6g} -> {:.6g}\n",
               o.polish->evaluations, o.polish->failed, duration(o.polish->wall_seconds), o.polish->before,
               o.polish->after);
  if (!o.complete)
    throw Incomplete(fmt::format("stopped by a signal; results so far written; continue with: hardpoint optimize --resume {}",
                                 o.dir.string()));
  if (!o.feasible)
    throw Incomplete(fmt::format("no feasible design in the final population{}; the run is written with the baseline "
                                 "as its best design and no best.yaml ({})",
                                 o.violated_most.empty() ? "" : "; the least infeasible breaks " + o.violated_most,
                                 o.dir.string()));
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
  cmd->add_option("--threads", a->threads, "Evaluation threads (results do not depend on it)")->check(whole(1, 1024));
  cmd->add_option("--seed", a->seed, "Random seed: one seed fixes the run")
      ->check(whole(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--population", a->population, "Population size")->check(whole(2, 1000000));
  cmd->add_option("--generations", a->generations, "Stop after this many generations")->check(whole(0, 1000000000));
  cmd->add_option("--evaluations", a->evaluations, "Stop before exceeding this many evaluations (0: no limit)")
      ->check(whole(0, std::numeric_limits<std::uint64_t>::max()));
  cmd->add_option("--time-limit", a->time_limit, "Stop after this many seconds")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-polish", a->no_polish, "Skip the study's polish stage");
  cmd->add_flag("--quiet", a->quiet, "No progress line");
  cmd->callback([a] { optimize(*a); });
}

}  // namespace hardpoint::cli
