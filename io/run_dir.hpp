#pragma once
// The optimization run directory (docs/study.md lists its files), written and read here only:
// the record of what was run, the GA's log and populations, the best design as a model file,
// the tables of the thesis (Tables 21, 22) and every objective's curves. All written through
// io/atomic_file; every reader error is an InputError naming the file and the line or key.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/drawing.hpp"
#include "kinematics/registry.hpp"
#include "study/infeasible.hpp"
#include "study/run.hpp"
#include "study/sensitivity.hpp"

namespace hardpoint::io {

struct RunRecord {
  std::string study_file;     // absolute path of the study that was run
  std::string hardpoint_version;
  genetic::Options ga;        // the effective options (study file plus command-line overrides)
  study::Overrides overrides; // every override given (command line, optimize()), kept by a resume
  bool complete = false;      // false: stopped by a signal; resumable with --resume
  std::size_t ranks = 1;      // processes of the run (hardpoint-mpi's MPI ranks), the last part when resumed
};

// Writes every file of the run from what study::run computed (study/run.hpp): with a polish
// stage, polish.csv and summary.json's "polish"; without a feasible best design, no best.yaml
// and no sensitivity.csv. `failures` holds one FailureCounts per generation of result.log
// (study::FailureCounter). With several islands (`islands`), islands.csv and migrations.csv.
void write_run(const std::filesystem::path& dir, const study::StudyProblem& problem,
               const genetic::Result<3>& result, const RunRecord& record,
               const std::vector<study::FailureCounts>& failures, const study::PolishResult<3>* polish,
               const study::RunResults& results, const genetic::IslandsResult<3>* islands = nullptr);

// sensitivity.csv: one row per design coordinate: coordinate, value_mm, step_mm, difference,
// overall, then f_<objective> for every objective: d(fitness)/d(coordinate) per mm.
void write_sensitivity(const std::filesystem::path& file, const study::Study& study, const study::Sensitivity& s);

// infeasible.csv: every generation's FailureCounts, one row per generation and reason. Written
// with every checkpoint (before it), so a resumed run keeps the counts of the generations
// before its checkpoint; read_failures returns the first `generations` of them.
void write_failures(const std::filesystem::path& dir, const study::Study& study,
                    const std::vector<study::FailureCounts>& failures);
std::vector<study::FailureCounts> read_failures(const std::filesystem::path& dir, const study::Study& study,
                                                std::size_t generations);

// Removes the files a previous run left in dir (curves/ included), before a new run is written.
void clear_run(const std::filesystem::path& dir);

// Held while a run writes dir (dir/.lock, flock): a second run into dir is refused while the
// first lives; the lock goes with the process, however it ends.
class RunLock {
 public:
  explicit RunLock(const std::filesystem::path& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_;
};

// Identifies what a checkpoint belongs to: the study file's text and the design variables
// (keys and regions), so a resume with another study, or an edited one, is refused.
std::uint64_t study_fingerprint(const std::filesystem::path& study_file, const study::Study& study);
// Identifies a run among the processes that share it (hardpoint-mpi): the study's fingerprint,
// its baseline model (as a model file) and the options that shape the run (all but threads).
std::uint64_t run_fingerprint(std::uint64_t study_fingerprint, const study::Study& study, const genetic::Options& ga);

// run.json, read back by --resume.
void write_record(const std::filesystem::path& dir, const RunRecord& record);
RunRecord read_record(const std::filesystem::path& dir);

// A region shape's kind and defining numbers (mm): box: min, max; sphere: centre, radius;
// cylinder: the axis's two ends, radius; ellipsoid: centre, semi-axes.
std::pair<const char*, std::vector<double>> shape_numbers(const genetic::Shape<3>& s);

// The study's design regions as geometry.json gives them (docs/report.md): point, axle, corner,
// type and its numbers, the ground at z = 0; a keep-out solid follows its region, "exclude".
nlohmann::json region_json(const study::StudyProblem& problem);

// curves/<this>: the objective's name with anything but letters, digits, '_' and '-' made '_'.
std::string curve_file_name(const std::string& objective);

// What `hardpoint report` reads back.
struct Summary {
  std::string study, stop_reason, hardpoint_version;
  std::uint64_t seed = 0;
  long long threads = 0, population = 0, generations = 0, evaluations = 0, failed_evaluations = 0,
            convergence_generation = 0;
  double evaluations_per_second = 0, wall_seconds = 0, best_overall_fitness = 0, baseline_overall_fitness = 0;
  bool complete = false;
  long long ranks = 1;                                            // processes (absent before it was kept: 1)
  std::string overall = "mean";                                   // how the objectives combine (summary.json "overall")
  std::optional<long long> best_generation;                       // the generation that evaluated the best design
  std::string normalize = "none";                                 // the study's automatic normalization
  std::vector<std::pair<std::string, double>> normalization;     // its factor per objective
  // Data rows of each table (population.csv, curves/toe.csv, ...), as written; empty for a run
  // written before the counts were kept.
  std::map<std::string, long long> rows;
};

// The polish stage (summary.json's "polish", polish.csv), when the run had one.
struct Polish {
  bool present = false;
  long long evaluations = 0, failed_evaluations = 0, starts = 0;
  double ga_best_overall_fitness = 0, best_overall_fitness = 0, wall_seconds = 0;
  std::vector<double> evaluation, best;  // polish.csv: evaluations so far (all starts), best so far of its start
};

// summary.json's "infeasible": the run's infeasible designs by reason (most frequent first).
struct Infeasible {
  struct Reason {
    // evaluation and step ("heave +30 mm"; empty when not logged): for kinds "sweep" and
    // "instant_axis"; corner and status: for "sweep"
    std::string kind, evaluation, step, corner, status;
    long long count = 0;
  };
  long long total = 0;
  std::vector<Reason> reasons;
  bool present = false;  // false for run directories written before it
};

// sensitivity.csv as read back: per coordinate the overall's and every objective's derivative.
struct Sensitivity {
  std::vector<std::string> coordinates, objectives, difference;
  std::vector<double> overall;
  std::vector<std::vector<double>> values;  // per coordinate, per objective
  double step = 0;
  bool present = false;  // false for run directories written before it
};

// A run of several islands: summary.json's "islands", islands.csv and migrations.csv.
struct Islands {
  bool present = false;  // false for one island (no islands.csv) and run directories written before
  long long count = 1, migration_interval = 0, migrants = 0;
  std::string topology;
  std::vector<std::vector<double>> generation, best;  // per island
  struct Migration {
    double generation, from, to, sent, accepted, best_sent;
  };
  std::vector<Migration> migrations;
};

struct Convergence {
  std::vector<double> generation, failed_evaluations, best, mean, selection_pressure;
  std::vector<double> best_ever;  // the best of every design evaluated so far (best, before it was logged)
};

struct Curve {
  std::string input;   // the input column, e.g. "heave_mm"
  std::vector<double> x, baseline, best, target, weight;
};

struct Objective {
  std::string name, motion, channel, input, unit;
  double scaling, baseline_fitness, baseline_share, best_fitness, best_share;
  Curve curve;
  Column channel_column, input_column;  // what `channel` and `input` name (registry.hpp)
};

// A row of points.csv (thesis Table 22).
struct PickupPoint {
  std::string point, axle;
  Point3 baseline, best, delta;
  double distance;
};

// population.csv, pareto.csv or archive.csv: the fitness f_i of every objective per individual,
// its overall fitness and its design coordinates (<POINT>_<axle>_x|y|z, as the header names them).
struct Individuals {
  std::vector<long long> rank;
  std::vector<bool> feasible;
  std::map<std::string, std::vector<double>> fitness;   // by objective name
  std::vector<double> overall;
  std::vector<std::string> coordinate_names;
  std::vector<std::vector<double>> coordinates;  // per individual
};

// Positions per step of one of the study's sweeps (geometry.json "sweeps"), baseline then best.
struct SweepPositions {
  std::string name;                                       // the evaluation's name
  std::vector<Column> columns;                            // the input, then positions
  std::vector<std::vector<std::vector<double>>> designs;  // per design, its rows
};

struct RunDir {
  Summary summary;
  Convergence convergence;
  Islands islands;
  Polish polish;
  Infeasible infeasible;
  Sensitivity sensitivity;
  std::vector<Objective> objectives;   // in the order of objectives.csv
  std::vector<PickupPoint> points;
  Individuals population, pareto;
  Individuals archive;                 // the non-dominated feasible designs of the run (empty before archives)
  std::vector<Geometry> designs;       // baseline, best
  std::vector<Region> regions;
  std::vector<SweepPositions> sweeps;          // empty for run directories written before them
};

RunDir read_run_dir(const std::filesystem::path& dir);

}  // namespace hardpoint::io
