#include "study/run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"

namespace hardpoint::study {
namespace fs = std::filesystem;

void RunOptions::validate() const {
  if (dir.empty()) throw InputError("optimize: the run directory is missing (--out, or --resume RUN_DIR)");
  if (io::is_stdout(dir))
    throw InputError("optimize: a run is a directory of files; give its name, not '-' (standard output cannot hold one)");
  if (resume && !study_file.empty())
    throw InputError("optimize: give STUDY --out RUN_DIR, or --resume RUN_DIR, not both");
  if (!resume && study_file.empty()) throw InputError("optimize: the study file is missing (STUDY --out RUN_DIR)");
  if (checkpoint_every < 1) throw InputError("RunOptions: checkpoint_every must be at least 1, got 0");
}

namespace {

// One island's evaluations on threads, counting why designs fail (one FailureCounts a
// generation), the counts carried to rank 0 as text: a line a generation of "code:count" pairs.
class IslandEvaluator final : public genetic::Evaluator<StudyProblem> {
 public:
  IslandEvaluator(const StudyProblem& p, std::size_t threads) : threads_(p, threads), counter_(p, threads_, log_) {}
  void evaluate(const genetic::Batch<3>& batch) override { counter_.evaluate(batch); }
  std::string text() const {
    std::string t;
    for (const FailureCounts& counts : log_) {
      for (const auto& [reason, n] : counts) t += fmt::format("{}:{} ", code_of(reason), n);
      t += '\n';
    }
    return t;
  }
  static std::vector<FailureCounts> read(const std::string& text) {
    std::vector<FailureCounts> log;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      FailureCounts& counts = log.emplace_back();
      std::istringstream pairs(line);
      std::uint32_t code = 0;
      std::size_t n = 0;
      char colon = 0;
      while (pairs >> code >> colon >> n) counts[reason_of(code)] += n;
    }
    return log;
  }

 private:
  genetic::ThreadEvaluator<StudyProblem> threads_;
  std::vector<FailureCounts> log_;
  FailureCounter counter_;
};

// The run's counts a generation: those read back for the generations up to `first` (a resumed
// run's checkpoint; empty for a new run), then every island's since, summed.
std::vector<FailureCounts> island_failures(const std::vector<FailureCounts>& before,
                                           const std::vector<std::vector<FailureCounts>>& islands) {
  std::vector<FailureCounts> all = before;
  for (const auto& island : islands)
    for (std::size_t g = 0; g < island.size(); ++g) {
      if (all.size() <= before.size() + g) all.emplace_back();
      for (const auto& [reason, n] : island[g]) all[before.size() + g][reason] += n;
    }
  return all;
}

// A resume keeps the run's path (seed, population: refused when they differ) and every
// override it recorded; where the run stops may change, and is recorded in turn.
Overrides resumed_overrides(const Overrides& given, const io::RunRecord& record) {
  const auto refuse = [&](const char* option, auto value, auto recorded) {
    if (value != recorded)
      throw InputError(fmt::format("optimize --resume: {} {} differs from the run's {}; a resumed run keeps its "
                                   "seed and population (start a new run instead)", option, value, recorded));
  };
  if (given.seed) refuse("--seed", *given.seed, record.ga.seed);
  if (given.population) refuse("--population", *given.population, record.ga.population_size);
  Overrides o = record.overrides;
  for (auto field : {&Overrides::threads, &Overrides::generations, &Overrides::evaluations})
    if (given.*field) o.*field = given.*field;
  if (given.time_limit) o.time_limit = given.time_limit;
  if (given.polish) o.polish = given.polish;
  return o;
}

void apply(const Overrides& o, Study& study) {
  genetic::Options& ga = study.ga;
  if (o.threads) ga.threads = *o.threads;
  if (o.seed) ga.seed = *o.seed;
  if (o.population) ga.population_size = *o.population;
  if (o.generations) ga.max_generations = *o.generations;
  if (o.evaluations) ga.max_evaluations = *o.evaluations;
  if (o.time_limit) ga.max_seconds = *o.time_limit;
  if (o.polish) study.polish.enabled = *o.polish;
}

}  // namespace

BestDesign best_design(const StudyProblem& problem, const genetic::Result<3>& result, const PolishResult<3>* polish) {
  BestDesign b;
  b.feasible = result.best.size() > 0;
  b.ga_fitness = b.feasible ? result.best.fitness[0] : genetic::infinity;
  if (polish && !polish->starts.empty() && polish->starts[polish->best].after < b.ga_fitness) {
    const PolishStart<3>& s = polish->starts[polish->best];
    b.genome = s.genome;
    b.polished = true;
    b.fitness = s.after;
  } else if (b.feasible) {
    const auto g = result.best.genome(0);
    b.genome.assign(g.begin(), g.end());
    b.fitness = b.ga_fitness;
  } else {
    b.genome = problem.baseline_genome();
  }
  return b;
}

RunResults run_results(const StudyProblem& p, const genetic::Result<3>& result, const PolishResult<3>* polish) {
  RunResults r;
  r.best = best_design(p, result, polish);
  r.baseline = p.baseline_genome();
  r.best_model = p.design(r.best.genome);
  r.best_model.name = p.study().baseline.name + " — optimized by " + p.study().name;
  r.baseline_curves = p.curves(r.baseline);
  r.best_curves = p.curves(r.best.genome);
  if (!r.best.feasible) {
    std::vector<double> fitness;
    for (const auto& c : r.baseline_curves) fitness.push_back(c.fitness);
    r.best.fitness = p.study().ga.overall(fitness);
    // The least infeasible design of the final population (Deb's rules: the least violation) says why.
    std::vector<std::size_t> order;
    genetic::sort_best_first(result.population, genetic::Ordering::overall, order);
    if (!order.empty() && result.population.evaluated[order[0]])
      r.violated_most = p.violated_most(result.population.genome(order[0]));
  }
  if (!p.constraint_names().empty()) r.constraints = p.constraint_values(r.best.genome);
  if (r.best.feasible) r.sensitivity = sensitivity(p, r.best.genome);
  SweepOptions positions;
  positions.positions = true;
  const Model base = build_model(p.study().baseline), best = build_model(r.best_model);
  r.baseline_geometry = static_geometry(base, "baseline");
  r.best_geometry = static_geometry(best, "best");
  for (const auto& e : p.study().evaluations) {
    positions.load = e.load;
    r.sweeps.push_back({run_sweep(base, e.sweep, positions), run_sweep(best, e.sweep, positions),
                        ChannelLayout::make(base, e.sweep.swept, false, {}, e.load.has_value()).columns.size()});
  }
  return r;
}

RunSummary run(const RunOptions& options, const RunCallbacks& cb) {
  options.validate();
  const fs::path& dir = options.dir;
  const bool resuming = options.resume;
  const auto note = [&](const std::string& text) {
    if (cb.note) cb.note(text);
  };
  io::RunRecord record;
  Overrides overrides = options.overrides;
  if (resuming) {
    record = io::read_record(dir);
    if (record.complete) throw InputError(fmt::format("{}: this run is complete; nothing to resume", dir.string()));
    overrides = resumed_overrides(overrides, record);
  }
  const fs::path study_file = resuming ? fs::path(record.study_file) : fs::absolute(options.study_file);
  Study study = io::read_study(study_file);
  if (resuming) {  // the run's settings (run.json), then its overrides and those given now
    study.ga.seed = record.ga.seed;
    study.ga.population_size = record.ga.population_size;
    study.ga.max_generations = record.ga.max_generations;
    study.ga.max_evaluations = record.ga.max_evaluations;
    study.ga.max_seconds = record.ga.max_seconds;
    study.ga.threads = record.ga.threads;
  }
  apply(overrides, study);
  const fs::path checkpoint = dir / "checkpoint.ga";
  study.ga.checkpoint_path = checkpoint.string();
  study.ga.checkpoint_every = options.checkpoint_every;
  study.ga.validate();
  const std::uint64_t fingerprint = io::study_fingerprint(study_file, study);

  std::optional<StudyProblem> problem;
  try {
    problem.emplace(std::move(study));
  } catch (const StudyError& e) {
    throw InputError(fmt::format("{}: {}", study_file.string(), e.what()));
  }
  const genetic::Options& ga = problem->study().ga;
  const bool islands = ga.islands.count > 1;
  RunEvaluation evaluation =
      cb.start_evaluation ? cb.start_evaluation(*problem, ga.threads, io::run_fingerprint(fingerprint, problem->study(), ga))
                          : RunEvaluation{nullptr, true, fmt::format("{} threads", ga.threads), nullptr, 1};
  if (islands) evaluation.where = fmt::format("{} islands on {}", ga.islands.count, evaluation.where);
  RunSummary worker;  // what a process that writes nothing returns
  worker.leader = false;
  if (!evaluation.leader && !islands) return worker;  // an MPI worker: rank 0 wrote the run
  const bool leader = evaluation.leader;  // with islands every process evolves some, the leader writes
  if (leader) {
    for (const std::string& w : problem->warnings()) note("warning: " + w);
  }

  std::optional<io::RunLock> lock;  // held until the run is written: a second run here is refused
  if (leader) {
    std::error_code made;
    fs::create_directories(dir, made);
    if (made || !fs::is_directory(dir))  // said with the directory first, not libstdc++'s "filesystem error: ..."
      throw IoError(fmt::format("{}: cannot create the run directory: {}", dir.string(),
                                made ? made.message() : "a file of that name is in the way"));
    lock.emplace(dir);
    if (resuming && !fs::exists(checkpoint))
      throw InputError(fmt::format("{}: missing; the run cannot be resumed (start it again with --out)",
                                   checkpoint.string()));
    if (resuming)  // run.json and the checkpoint both hold the seed and population: run.json's fault if an intact one disagrees
      if (const std::optional<genetic::CheckpointHeader> h = genetic::checkpoint_header(checkpoint))
        for (auto [key, used, written, overridden] :
             {std::tuple{"seed", ga.seed, h->seed, record.overrides.seed.has_value()},
              {"population", std::uint64_t(ga.population_size), std::uint64_t(h->population_size),
               record.overrides.population.has_value()}})
          if (used != written)
            throw InputError(fmt::format("{}: \"{}{}\": expected {}, the value its run's checkpoint {} was written with, "
                                         "got {}; run.json was edited or is another run's",
                                         (dir / "run.json").string(), overridden ? "overrides." : "", key, written,
                                         checkpoint.string(), used));
    if (!resuming) io::clear_run(dir);  // a finished run's files, curves/ included, do not linger
    record.study_file = study_file.string();
    record.hardpoint_version = HARDPOINT_VERSION;
    record.ga = ga;
    record.overrides = overrides;
    record.complete = false;
    record.ranks = evaluation.ranks;
    if (!resuming && !(fs::exists(dir / "study.yaml") && fs::equivalent(study_file, dir / "study.yaml")))
      fs::copy_file(study_file, dir / "study.yaml", fs::copy_options::overwrite_existing);
    io::write_record(dir, record);
  }

  const auto stop = [&] { return cb.stop_requested && cb.stop_requested(); };
  // Infeasible designs by reason, one entry per generation; a resumed run starts from those of
  // the generations its checkpoint holds.
  std::vector<FailureCounts> failures;
  const auto resume_error = [&](const genetic::CheckpointError& e) {
    return InputError(fmt::format("{}; {} cannot be resumed", e.what(), dir.string()));
  };
  if (resuming && leader) {
    try {
      std::vector<genetic::Migration> migrations;
      const std::size_t generations =
          genetic::load_islands_checkpoint<3>(checkpoint, ga, fingerprint, problem->loci().size(),
                                              problem->objective_count(), genetic::constraint_count(*problem),
                                              migrations)[0].log.size();
      failures = io::read_failures(dir, problem->study(), generations);
    } catch (const genetic::CheckpointError& e) {
      throw resume_error(e);
    }
  }
  genetic::Start<3> start;
  start.fingerprint = fingerprint;
  if (resuming) start.resume_from = checkpoint;
  else if (problem->study().include_baseline) start.initial_genomes.push_back(problem->baseline_genome());
  const auto on_generation = [&](const genetic::GenerationLog& row) {
    const bool more = !cb.on_generation || cb.on_generation(row);
    return stop() || !more ? genetic::Action::stop : genetic::Action::proceed;
  };
  std::optional<genetic::IslandsResult<3>> archipelago;
  const genetic::Result<3> result = [&] {
    try {
      if (islands) {
        // Each island counts its own failures; rank 0 gets the counts with the islands.
        std::vector<IslandEvaluator*> counters(ga.islands.count, nullptr);
        std::vector<std::vector<FailureCounts>> counted(ga.islands.count);
        const std::vector<FailureCounts> before = failures;
        genetic::IslandSetup<StudyProblem> setup;
        setup.network = evaluation.network.get();
        setup.evaluator = [&](std::size_t k, std::size_t threads) {
          auto e = std::make_unique<IslandEvaluator>(*problem, threads);
          counters[k] = e.get();
          return std::unique_ptr<genetic::Evaluator<StudyProblem>>(std::move(e));
        };
        setup.annex = [&](std::size_t k) { return counters[k]->text(); };
        setup.on_annex = [&](std::size_t k, const std::string& text) {
          counted[k] = IslandEvaluator::read(text);
          failures = island_failures(before, counted);
        };
        start.write_checkpoint = [&](const fs::path& file, const std::string& text) {
          io::write_failures(dir, problem->study(), failures);  // first: a crash between leaves it ahead, never behind
          io::write_file(file, text);
        };
        archipelago = genetic::optimize_islands(*problem, ga, on_generation, start, setup);
        return archipelago->result;
      }
      if (!evaluation.evaluator)
        evaluation.evaluator = std::make_unique<genetic::ThreadEvaluator<StudyProblem>>(*problem, ga.threads);
      FailureCounter counter(*problem, *evaluation.evaluator, failures);
      start.on_restarts = [&](std::span<const genetic::Restart> starts) {
        // The counts of the starts not kept belong to no generation of the run's log.
        std::vector<FailureCounts> kept;
        std::string list;
        for (std::size_t k = 0, at = 0; k < starts.size(); at += starts[k++].generations + 1) {
          const genetic::Restart& r = starts[k];
          if (r.kept) kept.assign(failures.begin() + at, failures.begin() + at + r.generations + 1);
          list += fmt::format("{}{}{}", k ? ", " : "", r.violation > 0 ? fmt::format("violation {:.4g}", r.violation)
                                                                       : fmt::format("{:.4g}", r.best_fitness),
                              r.kept ? " (kept)" : "");
        }
        failures = std::move(kept);
        note(fmt::format("restarts: {} starts of {} evaluations, best of each: {}; the kept one continues", starts.size(),
                         ga.restarts.evaluations, list));
      };
      start.write_checkpoint = [&](const fs::path& file, const std::string& text) {
        io::write_failures(dir, problem->study(), failures);  // first: a crash between leaves it ahead, never behind
        io::write_file(file, text);
      };
      return genetic::optimize(*problem, ga, on_generation, start, &counter);
    } catch (const genetic::CheckpointError& e) {
      throw resume_error(e);
    }
  }();
  if (!leader) return worker;  // an MPI rank of the islands: rank 0 writes the run
  record.complete = result.summary.stop_reason != genetic::StopReason::callback;
  // The polish stage runs after a complete GA; a resumed run redoes it from the same start, so
  // an interrupted polish resumes to the same result.
  std::optional<PolishResult<3>> polished;
  const PolishOptions& polish = problem->study().polish;
  const auto& pop = result.population;
  if (record.complete && polish.enabled && result.best.size() > 0) {
    // From the best design ever evaluated, or from every rank-1 member of the final population.
    std::vector<std::vector<genetic::Gene<3>>> starts{{result.best.genome(0).begin(), result.best.genome(0).end()}};
    if (polish.from == PolishOptions::From::rank1) {
      std::vector<std::size_t> from = result.pareto_set;
      std::sort(from.begin(), from.end(), [&](std::size_t i, std::size_t j) {
        return pop.fitness[i] < pop.fitness[j] || (pop.fitness[i] == pop.fitness[j] && i < j);
      });
      starts.clear();
      for (std::size_t i : from) starts.emplace_back(pop.genome(i).begin(), pop.genome(i).end());
    }
    note(fmt::format("polish: {} from {} design{}, up to {} evaluations each",
                     problem->constraint_count() > 0 ? "COBYLA" : "BOBYQA", starts.size(), starts.size() == 1 ? "" : "s",
                     polish.evaluations));
    polished = study::polish(*problem, starts, polish, stop, problem->study().ga.overall);
    record.complete = !polished->stopped;
  }

  const PolishResult<3>* polish_result = polished ? &*polished : nullptr;
  const RunResults results = run_results(*problem, result, polish_result);
  io::write_run(dir, *problem, result, record, failures, polish_result, results, archipelago ? &*archipelago : nullptr);
  RunSummary s;
  s.study_name = problem->study().name;
  s.where = evaluation.where;
  s.dir = dir;
  s.ga = result.summary;
  s.best_fitness = results.best.ga_fitness;
  s.convergence_generation = result.convergence_generation;
  s.complete = record.complete;
  s.feasible = results.best.feasible;
  s.violated_most = results.violated_most;
  if (resuming)  // the log has a row per generation, from 0
    s.resumed = RunSummary::Resumed{result.first_generation,
                                    result.summary.evaluations - result.log.at(result.first_generation).evaluations};
  if (polished)
    s.polish = RunSummary::Polish{polished->evaluations, polished->failed, polished->wall_seconds,
                                  polished->starts.front().before, polished->starts[polished->best].after};
  return s;
}

}  // namespace hardpoint::study
