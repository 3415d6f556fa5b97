#include "study/run.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "io/atomic_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"

namespace hardpoint::study {
namespace fs = std::filesystem;

void RunOptions::validate() const {
  if (dir.empty()) throw InputError("optimize: the run directory is missing (--out, or --resume RUN_DIR)");
  if (resume && !study_file.empty())
    throw InputError("optimize: give STUDY --out RUN_DIR, or --resume RUN_DIR, not both");
  if (!resume && study_file.empty()) throw InputError("optimize: the study file is missing (STUDY --out RUN_DIR)");
  if (checkpoint_every < 1) throw InputError("RunOptions: checkpoint_every must be at least 1, got 0");
}

namespace {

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

std::size_t best_individual(const genetic::Population<3>& pop) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < pop.size(); ++i)
    if (pop.feasible[i] && (!pop.feasible[best] || pop.fitness[i] < pop.fitness[best])) best = i;
  return best;
}

BestDesign best_design(const StudyProblem& problem, const genetic::Result<3>& result, const PolishResult<3>* polish) {
  const auto& pop = result.population;
  const std::size_t i = best_individual(pop);
  BestDesign b;
  b.feasible = pop.feasible[i];
  b.ga_fitness = pop.fitness[i];
  if (polish && !polish->starts.empty() && polish->starts[polish->best].after < b.ga_fitness) {
    const PolishStart<3>& s = polish->starts[polish->best];
    b.genome = s.genome;
    b.polished = true;
    b.fitness = s.after;
  } else if (b.feasible) {
    const auto g = pop.genome(i);
    b.genome.assign(g.begin(), g.end());
    b.individual = i;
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
    double sum = 0;
    for (const auto& c : r.baseline_curves) sum += c.fitness;
    r.best.fitness = sum / double(std::max<std::size_t>(r.baseline_curves.size(), 1));
  }
  if (r.best.feasible) r.sensitivity = sensitivity(p, r.best.genome);
  SweepOptions positions;
  positions.positions = true;
  const Model base = build_model(p.study().baseline), best = build_model(r.best_model);
  for (const auto& e : p.study().evaluations)
    r.sweeps.push_back({run_sweep(base, e.sweep, positions), run_sweep(best, e.sweep, positions),
                        ChannelLayout::make(base, e.sweep.swept, false).columns.size()});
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
  RunEvaluation evaluation = cb.start_evaluation ? cb.start_evaluation(*problem, ga.threads)
                                              : RunEvaluation{nullptr, true, fmt::format("{} threads", ga.threads)};
  if (!evaluation.leader) return RunSummary{.leader = false};  // an MPI worker: rank 0 wrote the run
  for (const std::string& w : problem->warnings()) note("warning: " + w);

  fs::create_directories(dir);
  const io::RunLock lock(dir);  // held until the run is written: a second run here is refused
  if (resuming && !fs::exists(checkpoint))
    throw InputError(fmt::format("{}: missing; the run cannot be resumed (start it again with --out)",
                                 checkpoint.string()));
  if (!resuming) io::clear_run(dir);  // a finished run's files, curves/ included, do not linger
  record.study_file = study_file.string();
  record.hardpoint_version = HARDPOINT_VERSION;
  record.ga = ga;
  record.overrides = overrides;
  record.complete = false;
  if (!resuming && !(fs::exists(dir / "study.yaml") && fs::equivalent(study_file, dir / "study.yaml")))
    fs::copy_file(study_file, dir / "study.yaml", fs::copy_options::overwrite_existing);
  io::write_record(dir, record);

  const auto stop = [&] { return cb.stop_requested && cb.stop_requested(); };
  // Infeasible designs by reason, one entry per generation; a resumed run starts from those of
  // the generations its checkpoint holds.
  std::vector<FailureCounts> failures;
  const auto resume_error = [&](const genetic::CheckpointError& e) {
    return InputError(fmt::format("{}; {} cannot be resumed", e.what(), dir.string()));
  };
  if (resuming) {
    try {
      const std::size_t generations = genetic::load_checkpoint<3>(checkpoint, ga.seed, fingerprint, problem->loci().size(),
                                                                  problem->objective_count(), ga.population_size)
                                          .log.size();
      failures = io::read_failures(dir, problem->study(), generations);
    } catch (const genetic::CheckpointError& e) {
      throw resume_error(e);
    }
  }
  if (!evaluation.evaluator)
    evaluation.evaluator = std::make_unique<genetic::ThreadEvaluator<StudyProblem>>(*problem, ga.threads);
  FailureCounter counter(*problem, *evaluation.evaluator, failures);
  genetic::Start<3> start;
  start.fingerprint = fingerprint;
  start.write_checkpoint = [&](const fs::path& file, const std::string& text) {
    io::write_failures(dir, problem->study(), failures);  // first: a crash between leaves it ahead, never behind
    io::write_file(file, text);
  };
  if (resuming) start.resume_from = checkpoint;
  else if (problem->study().include_baseline) start.initial_genomes.push_back(problem->baseline_genome());
  const genetic::Result<3> result = [&] {
    try {
      return genetic::optimize(*problem, ga, [&](const genetic::GenerationLog& row) {
        const bool more = !cb.on_generation || cb.on_generation(row);
        return stop() || !more ? genetic::Action::stop : genetic::Action::proceed;
      }, start, &counter);
    } catch (const genetic::CheckpointError& e) {
      throw resume_error(e);
    }
  }();
  record.complete = result.summary.stop_reason != genetic::StopReason::callback;
  // The polish stage runs after a complete GA; a resumed run redoes it from the same start, so
  // an interrupted polish resumes to the same result.
  std::optional<PolishResult<3>> polished;
  const PolishOptions& polish = problem->study().polish;
  const auto& pop = result.population;
  if (record.complete && polish.enabled && pop.feasible[best_individual(pop)]) {
    std::vector<std::size_t> from{best_individual(pop)};
    if (polish.from == PolishOptions::From::rank1) {
      from = result.pareto_set;
      std::sort(from.begin(), from.end(), [&](std::size_t i, std::size_t j) {
        return pop.fitness[i] < pop.fitness[j] || (pop.fitness[i] == pop.fitness[j] && i < j);
      });
    }
    std::vector<std::vector<genetic::Gene<3>>> starts;
    for (std::size_t i : from) starts.emplace_back(pop.genome(i).begin(), pop.genome(i).end());
    note(fmt::format("polish: BOBYQA from {} design{}, up to {} evaluations each", starts.size(),
                     starts.size() == 1 ? "" : "s", polish.evaluations));
    polished = study::polish(*problem, starts, polish, stop);
    record.complete = !polished->stopped;
  }

  const PolishResult<3>* polish_result = polished ? &*polished : nullptr;
  const RunResults results = run_results(*problem, result, polish_result);
  io::write_run(dir, *problem, result, record, failures, polish_result, results);
  RunSummary s;
  s.study_name = problem->study().name;
  s.where = evaluation.where;
  s.dir = dir;
  s.ga = result.summary;
  s.best_fitness = results.best.ga_fitness;
  s.convergence_generation = result.convergence_generation;
  s.complete = record.complete;
  s.feasible = results.best.feasible;
  if (resuming)  // the log has a row per generation, from 0
    s.resumed = RunSummary::Resumed{result.first_generation,
                                    result.summary.evaluations - result.log.at(result.first_generation).evaluations};
  if (polished)
    s.polish = RunSummary::Polish{polished->evaluations, polished->failed, polished->wall_seconds,
                                  polished->starts.front().before, polished->starts[polished->best].after};
  return s;
}

}  // namespace hardpoint::study
