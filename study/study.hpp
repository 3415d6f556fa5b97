#pragma once
// A suspension optimization study (thesis 3.6): design variables (pickup points in regions),
// evaluations (motions), objectives (a channel against a target, weighted over the steps and
// scaled, eq. 30), and the genetic-algorithm set-up. StudyProblem is the bridge to the generic
// genetic library: genome -> model -> sweeps -> objective fitnesses.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "genetic/fitness.hpp"
#include "base/errors.hpp"
#include "genetic/ga.hpp"
#include "kinematics/kc_rig.hpp"
#include "kinematics/packaging.hpp"
#include "kinematics/sweep.hpp"
#include "study/constraints.hpp"
#include "study/polish.hpp"
#include "tire/magic_formula.hpp"

namespace hardpoint::study {

struct DesignVariable {
  std::string name;  // the point's, as its axle's layout names it
  Axle axle{};
  // Symmetric: the left point varies and the right one mirrors it. Otherwise only `side` varies.
  bool symmetric = true;
  Side side = Side::Left;
  genetic::Region<3> region = genetic::Region<3>::box({}, {});
  std::string key() const;  // e.g. CHAS_TiePnt_front; one-sided: CHAS_TiePnt_front_left / _right
};

struct Evaluation {
  std::string name;
  SweepSpec sweep;
  // A load case on the wheels at every step (`load:`): the sweep's member-force columns.
  std::optional<std::array<WheelLoad, 4>> load;
  // The K&C rig instead of a sweep (`kc:`, docs/study.md): one row, the summary sheet's
  // gradients (the kc_ channels) at the design position; `sweep` is then its one step, 0.
  std::optional<KcOptions> kc;
  std::string_view motion() const { return kc ? "kc" : motion_name(sweep.swept); }  // for tables
};

// A constant target from a tire (thesis 5.7), computed when the study is prepared
// (StudyProblem): the camber that maximizes the outside wheel's peak cornering force at `load`,
// or the Ackerman angle that puts both front tires at their peak-force slip angle together.
struct TireTarget {
  tire::Tire tire;
  enum class Of { Camber, Ackerman } of = Of::Camber;
  double load = 0, inside_load = 0, outside_load = 0;  // N: the camber's; the Ackerman angle's
  std::string where;  // "file:line: objectives[i].target.tire", for its warnings
};

// What an objective's channel should be at each step.
struct Target {
  enum class Kind {
    Constant,     // value
    Tire,         // value, computed from `tire` by StudyProblem
    Table,        // (input, value) pairs, linear interpolation
    Baseline,     // the baseline design's own curve + value
    BaselineStatic,  // the baseline design's value at the static step + value, at every step
    Static,       // the candidate's own value at the static step + value (variation only)
    Channel,      // another channel of the same evaluation + value (constraints between channels)
  };
  Kind kind = Kind::Constant;
  double value = 0;
  std::vector<std::pair<double, double>> table;
  std::string channel;
  std::optional<TireTarget> tire;
};

struct Weight {
  enum class Kind {
    Constant,  // value at every step
    Table,     // (input, weight) pairs, linear interpolation; must cover the motion range
    Falloff,   // exp(-(input / value)^2 / 2): falls away from the static position
  };
  Kind kind = Kind::Constant;
  double value = 1;
  std::vector<std::pair<double, double>> table;
};

struct Objective {
  std::string name;
  std::size_t evaluation = 0;  // index into Study::evaluations
  std::string channel;         // a column of that evaluation, e.g. toe_fl
  Target target;
  Weight weight;
  double scaling = 1;
  // Both: every deviation counts. Above / Below: only steps where the channel is above /
  // below its target count (a one-sided constraint as a penalty).
  enum class Penalty { Both, Above, Below } penalty = Penalty::Both;
};

// Automatic objective normalization (the thesis's future work): each objective's scaling is
// multiplied by 1 / its spread (max - min of its unscaled fitness) over a sample of the initial
// population, or by 1 / the baseline design's unscaled fitness, so that hand-tuned scalings are
// not needed (a study's own scalings then weight the normalized objectives).
enum class Normalize { none, initial_spread, baseline };
constexpr auto names(Normalize) {
  return std::to_array<std::pair<std::string_view, Normalize>>(
      {{"none", Normalize::none}, {"initial_spread", Normalize::initial_spread}, {"baseline", Normalize::baseline}});
}
// The initial-population sample: the baseline and this many designs drawn as the GA draws its
// initial population, from seed 0, so the factors depend on the study file only (not on --seed).
inline constexpr std::size_t normalization_samples = 100;

// The factors of `mode` from unscaled objective values: `sample` rows (feasible designs) for
// initial_spread, `baseline` for baseline. A factor whose spread or baseline value is not above
// zero_spread stays 1 and its objective's index goes to `degenerate`.
inline constexpr double zero_spread = 1e-12;
std::vector<double> normalization_factors(Normalize mode, const std::vector<std::vector<double>>& sample,
                                          const std::vector<double>& baseline, std::vector<std::size_t>& degenerate);

// How a study's sweeps are solved (docs/study.md, "Solver tolerance").
struct EvaluationOptions {
  // Newton's tolerance on every constraint residual of the study's sweeps, mm. Looser than
  // SolverOptions::tolerance (1e-10, simulate): about one Newton iteration fewer per step,
  // while the channels stay within 1e-6 deg and 1e-4 mm of the 1e-10 solve (tests/study).
  double solver_tolerance = 1e-7;
  static constexpr double max_solver_tolerance = 1e-3;  // mm: above this the channels drift visibly
  void validate() const;  // throws std::invalid_argument naming the field
};

struct Study {
  std::string name;
  ModelSpec baseline;
  std::vector<DesignVariable> design;
  std::vector<Evaluation> evaluations;
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;  // docs/study.md "Constraints"
  std::vector<Objective> bounded;       // objectives turned into constraints (Constraint::objective)
  genetic::Options ga;
  PolishOptions polish;  // local refinement after the GA (off unless the study file asks)
  EvaluationOptions evaluation;
  Normalize normalize = Normalize::none;
  // The baseline model's packaging limits (kinematics/packaging.hpp) as hard constraints; false
  // leaves them out (a study of kinematics alone).
  bool packaging = true;
  bool include_baseline = true;  // the baseline design is one of the initial individuals
  std::vector<std::string> warnings;  // found while reading the study (see StudyProblem::warnings)
};

// A study that cannot be prepared; the message names the objective, point or evaluation.
struct StudyError : InputError {
  using InputError::InputError;
};

// Why a design is infeasible (docs/study.md "Infeasible designs"): its model cannot be built,
// a step of one of the study's evaluations cannot be assembled (which evaluation, step, corner
// and solver status), or an objective is not finite.
struct FailureReason {
  // InstantAxis: a step's instantaneous roll or pitch axis did not settle (sweep.hpp).
  enum class Kind { Model, Sweep, NonFinite, InstantAxis } kind = Kind::Model;
  std::size_t evaluation = 0;  // Sweep, InstantAxis: index into Study::evaluations
  Corner corner{};             // Sweep
  SolveStatus status{};        // Sweep
  // Sweep, InstantAxis: the step that failed, index into the evaluation's sweep values();
  // unknown in an infeasible.csv written before steps were logged.
  std::optional<std::size_t> step = std::nullopt;
  auto operator<=>(const FailureReason&) const = default;
};

// A reason as one number and back (StudyProblem::failure_code: genetic::Batch::failure): the
// evaluation gets the code's top 8 bits, so a study has at most max_evaluations of them.
inline constexpr std::size_t max_evaluations = 256;
std::uint32_t code_of(const FailureReason& reason);
FailureReason reason_of(std::uint32_t code);

// A design that cannot be assembled or swept: the genetic library makes it infeasible.
struct Infeasible : std::runtime_error {
  Infeasible(const std::string& what, FailureReason why) : std::runtime_error(what), reason(why) {}
  FailureReason reason;
};

// One objective's curves for a design: the channel, its target and weight at every step.
struct ObjectiveCurve {
  std::vector<double> input, output, target, weight;
  double fitness = 0;
};

// One constraint at a design: the value it bounds (at the tightest step when it bounds every
// step: `step`, an index into the evaluation's steps) and its violation (0: kept).
struct ConstraintValue {
  double value = 0, violation = 0;
  std::optional<std::size_t> step;
};

class StudyProblem {
 public:
  static constexpr std::size_t dimension = 3;
  using Gene = genetic::Gene<3>;
  struct Workspace {
    ModelSpec spec;
    std::vector<SweepResult> results;
    std::vector<double> output, target, counted;  // one objective's steps (fitness())
    std::vector<double> constraints;              // evaluate() without constraint values asked
    std::vector<double> input, channel;           // one constraint's curve
    Model model;                                  // the design swept last
  };
  using EvaluationError = Infeasible;

  // Validates the study against its baseline (channels exist, tables cover the ranges, the
  // baseline assembles over every evaluation); throws StudyError.
  explicit StudyProblem(Study study);

  std::size_t objective_count() const { return study_.objectives.size(); }
  // The hard constraints (Deb's rules in the genetic library): the study's, then the model's
  // packaging (packaging_rim, packaging_links); the soft ones are penalties on the objectives.
  std::size_t constraint_count() const { return hard_.size() + packaging_names_.size(); }
  const std::vector<genetic::Locus<3>>& loci() const { return loci_; }
  Workspace make_workspace() const;
  // The objectives (each with the soft constraints' penalties) and the hard constraints'
  // violations (0: kept), in the order of hard_constraints().
  void evaluate(std::span<const Gene> genome, Workspace& ws, std::span<double> objectives,
                std::span<double> constraints) const;
  void evaluate(std::span<const Gene> genome, Workspace& ws, std::span<double> objectives) const;
  // Every constraint: the study's (Study::constraints), then the packaging ones. Their names,
  // whether each is hard, their values and violations at a design (throws Infeasible like
  // evaluate()), and the value as a phrase ("roll_centre_z_rear at heave +0 mm = 342.1 mm (min
  // 60, max 110)").
  std::vector<std::string> constraint_names() const;
  bool hard(std::size_t constraint) const;
  std::vector<ConstraintValue> constraint_values(std::span<const Gene> genome) const;
  std::string describe(std::size_t constraint, const ConstraintValue& v) const;
  // The hard constraint a design breaks most (by its violation), as describe() says it with its
  // name; empty when it keeps them all. For "no feasible design" messages.
  std::string violated_most(std::span<const Gene> genome) const;
  // The packaging checks beyond their limits at a design, per evaluation index, and one of
  // them as a phrase ("heave rl: UPRI_TiePnt and the rim by 3.20 mm at heave +50 mm").
  std::vector<std::pair<std::size_t, PackagingViolation>> packaging_violations(std::span<const Gene> genome) const;
  std::string describe(std::size_t evaluation, const PackagingViolation& v) const;
  // Why evaluate() threw, for the genetic library to pass back with the batch (reason_of()).
  std::uint32_t failure_code(const Infeasible& e) const { return code_of(e.reason); }

  const Study& study() const { return study_; }
  std::vector<Gene> baseline_genome() const;
  std::vector<Gene> genome_of(const ModelSpec& spec) const;  // the design variables' points in spec
  ModelSpec design(std::span<const Gene> genome) const;  // the baseline with the genes applied
  // Why a design is infeasible (evaluates it); nullopt when it is feasible.
  std::optional<FailureReason> failure(std::span<const Gene> genome, Workspace& ws) const;
  // Every objective's curves for a design (throws Infeasible like evaluate()).
  std::vector<ObjectiveCurve> curves(std::span<const Gene> genome) const;
  // Warnings a user should see: the study's own, and regions that miss the baseline point.
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The automatic normalization factors per objective (empty with Normalize::none); study()'s
  // scalings already include them.
  const std::vector<double>& normalization() const { return normalization_; }

 private:
  void sweep_all(std::span<const Gene> genome, Workspace& ws) const;
  // Evaluation e, a K&C one, on `model` into out (its layout set): the rig's gradients as one
  // row; a step the rig cannot solve throws Infeasible (evaluation, corner and status).
  void run_kc(const Model& model, std::size_t e, SweepResult& out) const;
  // Fitness (eq. 30) of term i from the sweeps in ws; fills ws.output and ws.target. The terms
  // are the objectives, then the bounded objectives (Study::bounded).
  double fitness(std::size_t i, Workspace& ws) const;
  const Objective& term(std::size_t i) const;
  // Constraint k at the design swept into ws.
  ConstraintValue constraint_value(std::size_t k, Workspace& ws) const;
  // Computes normalization_ and multiplies the scalings by it (study_.normalize).
  void normalize();

  Study study_;
  std::vector<genetic::Locus<3>> loci_;
  std::vector<SweepOptions> sweep_options_;           // per evaluation
  // Per evaluation, a K&C one's: the rig's options (the events its read columns need, one step
  // each) and its columns.
  std::vector<std::optional<KcOptions>> kc_;
  std::vector<ChannelLayout> kc_layout_;
  std::vector<std::size_t> column_, target_column_;   // per term
  std::vector<std::vector<double>> fixed_target_, weight_;  // per term, per step
  std::vector<std::size_t> constraint_column_, constraint_step_;  // per constraint
  std::vector<std::size_t> hard_, soft_;              // indices into study_.constraints
  std::optional<Packaging> packaging_;                // the baseline's checks, when the study keeps them
  std::vector<std::string> packaging_names_;          // its constraints
  std::vector<std::vector<std::size_t>> packaging_at_;  // per evaluation: its columns (Packaging::locate)
  // The packaging's excess over every evaluation of the design swept into ws.
  Packaging::Excess packaging_excess(const Workspace& ws) const;
  std::vector<std::vector<double>> grid_;             // per evaluation
  std::vector<std::string> warnings_;
  std::vector<double> normalization_;
};

// Linear interpolation in (x, y) pairs sorted by x; x outside the table is an error.
double interpolate(const std::vector<std::pair<double, double>>& table, double x);

}  // namespace hardpoint::study
