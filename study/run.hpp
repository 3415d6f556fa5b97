#pragma once
// The life cycle of an optimization run, for `hardpoint optimize`, hardpoint-mpi and Python's
// hardpoint.optimize() alike; io/run_dir only reads and writes the run directory's files.
//
//   study::RunOptions o;
//   o.study_file = "study.yaml";  o.dir = "runs/x";      // a new run, or: o.dir = ...; o.resume = true
//   o.overrides.generations = 200;  o.overrides.polish = false;  // as --generations 200 --no-polish
//   const study::RunSummary s = study::run(o, callbacks);
//
// run() (1) reads the study (or, resuming, run.json and the study it names), applies the
// overrides and validates the options; (2) takes the run directory's lock (a second run into it
// is refused while the first lives), clears a new run's directory and records run.json:
// the study, the effective GA options and every override given, so that a resume keeps them
// all (--no-polish included); a resume may change where the run stops (threads, generations,
// evaluations, time limit: recorded in turn) but not its seed or population; (3) runs the GA
// with a checkpoint every `checkpoint_every` generations (infeasible.csv first, so that a
// crash leaves it ahead, never behind), then the study's polish stage unless it is off;
// (4) computes what the run directory holds beyond the GA's result (best_design(), the
// objectives' curves, constraints, sensitivities, drawings, sweeps: RunResults) and has io/
// write the directory.
// A run stopped by a callback or a signal is written whole and resumable (complete = false).
// Bad input throws InputError, file failures IoError (base/errors.hpp). The library never
// prints: people's text goes to callbacks.note.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/drawing.hpp"
#include "kinematics/sweep.hpp"
#include "genetic/islands.hpp"
#include "study/infeasible.hpp"
#include "study/polish.hpp"
#include "study/sensitivity.hpp"
#include "study/study.hpp"

namespace hardpoint::study {

// Settings given beside the study file (the command line's, optimize()'s arguments): each
// one given overrides the study's and is recorded in run.json.
struct Overrides {
  std::optional<std::size_t> threads, population, generations, evaluations;
  std::optional<std::uint64_t> seed;
  std::optional<double> time_limit;  // seconds
  std::optional<bool> polish;        // false: skip the study's polish stage (--no-polish)
  bool operator==(const Overrides&) const = default;
};

struct RunOptions {
  std::filesystem::path study_file;  // a new run's study; empty when resuming
  std::filesystem::path dir;         // the run directory
  bool resume = false;               // continue the run in dir from its checkpoint
  Overrides overrides;
  std::size_t checkpoint_every = 25;  // generations between checkpoints
  void validate() const;              // throws InputError naming the bad field
};

// Where a run's evaluations go: this process's threads, or MPI ranks (hardpoint-mpi).
struct RunEvaluation {
  std::unique_ptr<genetic::Evaluator<StudyProblem>> evaluator;  // null: the genetic library's threads
  bool leader = true;  // false on an MPI worker rank: it evaluates but writes nothing
  std::string where;   // for people, e.g. "2 threads" or "4 ranks x 2 threads"
  // The processes a study's islands spread over (ga.islands.count > 1): every one of them then
  // evolves its islands and only the leader writes. Null: this process holds them all.
  std::unique_ptr<genetic::IslandNetwork> network;
  std::size_t ranks = 1;  // processes of the run, recorded in run.json and summary.json
};

struct RunCallbacks {
  // After every generation; false stops the run (written, resumable).
  std::function<bool(const genetic::GenerationLog&)> on_generation;
  // Polled between generations and polish evaluations; true stops the run as above.
  std::function<bool()> stop_requested;
  // Warnings ("warning: ...") and progress ("polish: ...") for people.
  std::function<void(const std::string&)> note;
  // Called by every process once the problem is built, with the run's fingerprint (its study,
  // model and options: io::run_fingerprint) for the processes to check they run the same;
  // empty: `threads` threads here.
  std::function<RunEvaluation(const StudyProblem&, std::size_t threads, std::uint64_t fingerprint)> start_evaluation;
};

struct RunSummary {
  bool leader = true;  // false on an MPI worker rank, which wrote nothing
  std::string study_name, where;
  std::filesystem::path dir;
  genetic::Summary ga;
  double best_fitness = 0;  // the GA's best overall fitness (before a polish)
  std::size_t convergence_generation = 0;
  bool complete = false;  // false when stopped early: a resume continues it
  bool feasible = false;  // false when no design is feasible (no best.yaml)
  std::string violated_most;  // then: what the least infeasible design breaks most (StudyProblem::violated_most)
  struct Resumed {
    std::size_t generation = 0, evaluations = 0;  // where the resumed run began; evaluations in it
  };
  std::optional<Resumed> resumed;
  struct Polish {
    std::size_t evaluations = 0, failed = 0;
    double wall_seconds = 0, before = 0, after = 0;  // best overall fitness before and after
  };
  std::optional<Polish> polish;  // when the polish stage ran
};

RunSummary run(const RunOptions& options, const RunCallbacks& callbacks = {});

// The run's best design: the polish's best when it improved on the GA's, else the feasible design
// of lowest overall fitness of all the GA evaluated (genetic::Result::best); the baseline when
// none is feasible.
struct BestDesign {
  std::vector<genetic::Gene<3>> genome;
  bool feasible = false;
  bool polished = false;
  double fitness = 0;     // overall fitness of the design (the baseline's when none is feasible)
  double ga_fitness = 0;  // the GA's best overall fitness
};
BestDesign best_design(const StudyProblem& problem, const genetic::Result<3>& result,
                       const PolishResult<3>* polish);

// What the run directory holds beyond the GA's result, computed here and written by io/.
struct RunResults {
  BestDesign best;
  std::string violated_most;  // without a feasible design: what the least infeasible breaks most
  std::vector<genetic::Gene<3>> baseline;
  ModelSpec best_model;  // the best design's model, named "<baseline> — optimized by <study>"
  std::vector<ObjectiveCurve> baseline_curves, best_curves;
  std::vector<ConstraintValue> constraints;  // every constraint's at the best design
  std::optional<Sensitivity> sensitivity;  // of the best design, when it is feasible
  Geometry baseline_geometry, best_geometry;  // at the static position, labelled "baseline" and "best"
  struct Sweeps {
    SweepResult baseline, best;  // with positions
    std::size_t first_position = 0;  // the first column of positions in both
  };
  std::vector<Sweeps> sweeps;  // per evaluation of the study
};
RunResults run_results(const StudyProblem& problem, const genetic::Result<3>& result,
                       const PolishResult<3>* polish);

}  // namespace hardpoint::study
