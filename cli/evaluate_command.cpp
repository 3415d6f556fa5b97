// `hardpoint evaluate STUDY --design MODEL_OR_BEST_YAML [--csv FILE]`: one design scored under
// a study, without optimizing; `hardpoint sensitivity STUDY --design ... [--csv FILE]`: the
// derivatives of its objectives with respect to every design coordinate.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/output.hpp"
#include "io/atomic_file.hpp"
#include "io/model_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"
#include "study/sensitivity.hpp"

namespace hardpoint::cli {
namespace {

struct DesignArgs {
  std::string study, design, csv;
  double step = study::SensitivityOptions{}.step;
  bool quiet = false;
};

// The study's problem and the design's genome (a point outside its hard region is a warning).
struct Design {
  study::StudyProblem problem;
  std::vector<study::StudyProblem::Gene> genome;
};

Design read_design(const DesignArgs& a) {
  Design d{[&] {
              try {
                return study::StudyProblem(io::read_study(a.study));
              } catch (const study::StudyError& e) {
                throw InputError(fmt::format("{}: {}", a.study, e.what()));
              }
            }(),
            {}};
  d.genome = d.problem.genome_of(io::read_model_spec(a.design));
  for (std::size_t i = 0; i < d.genome.size(); ++i) {
    const auto& region = d.problem.loci()[i].region;
    if (region.hard() && !region.allowed(d.genome[i]))
      fmt::print(stderr, "warning: {}: design {} lies outside its hard region or inside one of its exclusions\n",
                 a.design, d.problem.study().design[i].key());
  }
  return d;
}

[[noreturn]] void cannot_evaluate(const DesignArgs& a, const study::Infeasible& e) {
  throw InputError(fmt::format("{}: the design cannot be evaluated under {}: {}", a.design, a.study, e.what()));
}

// Every constraint's value and violation, and the packaging checks beyond their limits.
void print_constraints(const Design& d, const People& say) {
  const std::vector<std::string> names = d.problem.constraint_names();
  if (names.empty()) return;
  const auto values = d.problem.constraint_values(d.genome);
  std::size_t broken = 0;
  say("\n{:<28} {:<5} {:>12}  {}\n", "constraint", "type", "violation", "value");
  for (std::size_t k = 0; k < names.size(); ++k) {
    broken += d.problem.hard(k) && values[k].violation > 0;
    say("{:<28} {:<5} {:>12.6g}  {}\n", names[k], d.problem.hard(k) ? "hard" : "soft", values[k].violation,
        d.problem.describe(k, values[k]));
  }
  for (const auto& [e, v] : d.problem.packaging_violations(d.genome)) say("packaging, {}\n", d.problem.describe(e, v));
  say("{}\n", broken == 0 ? "every hard constraint kept: a feasible design"
                          : fmt::format("{} hard constraint{} broken: an infeasible design", broken, broken == 1 ? "" : "s"));
}

void evaluate(const DesignArgs& a) {
  const Design d = read_design(a);
  const study::Study& s = d.problem.study();
  std::vector<study::ObjectiveCurve> curves;
  try {
    curves = d.problem.curves(d.genome);
  } catch (const study::Infeasible& e) {
    cannot_evaluate(a, e);
  }
  double sum = 0;
  std::vector<double> fitness;
  for (const auto& c : curves) sum += c.fitness, fitness.push_back(c.fitness);
  const double overall = s.ga.overall(fitness);  // eq. 31 unless the study's overall says otherwise
  std::string table = "objective,motion,channel,unit,scaling,fitness,share\n";
  const People say({a.csv}, a.quiet);
  say("{:<28} {:<9} {:<24} {:>14} {:>8}\n", "objective", "motion", "channel", "fitness", "share %");
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const study::Objective& o = s.objectives[i];
    const std::string motion(s.evaluations[o.evaluation].motion());
    const double share = sum > 0 ? 100 * curves[i].fitness / sum : 0.0;
    say("{:<28} {:<9} {:<24} {:>14.6g} {:>8.2f}\n", o.name, motion, o.channel, curves[i].fitness, share);
    table += fmt::format("{},{},{},{},{},{},{:.6g}\n", o.name, motion, o.channel, column_unit(*find_column(o.channel)),
                         o.scaling, curves[i].fitness, share);
  }
  say("overall fitness ({}) {:.10g}\n",
      s.ga.overall.kind == genetic::Overall::Kind::mean ? "mean, eq. 31" : genetic::name(s.ga.overall.kind), overall);
  print_constraints(d, say);
  if (!a.csv.empty()) io::write_file(a.csv, table);
}

void sensitivity(const DesignArgs& a) {
  const Design d = read_design(a);
  study::Sensitivity sens;
  try {
    sens = study::sensitivity(d.problem, d.genome, {a.step});
  } catch (const study::Infeasible& e) {
    cannot_evaluate(a, e);
  }
  const auto& objectives = d.problem.study().objectives;
  const People say({a.csv}, a.quiet);
  say("d(fitness)/d(coordinate) per mm, central differences at +-{0} and +-{1} mm, extrapolated\n", sens.step,
      sens.step / 2);
  say("{:<34} {:>10} {:>9} {:>13}  {}\n", "coordinate", "value mm", "diff", "overall", "largest objective");
  for (const auto& r : sens.rows) {
    const auto top = std::max_element(r.objectives.begin(), r.objectives.end(),
                                      [](double x, double y) { return std::abs(x) < std::abs(y); });
    say("{:<34} {:>10.3f} {:>9} {:>13.5g}  {} {:.5g}\n", r.coordinate, r.value,
               study::difference_name(r.difference), r.overall, objectives[std::size_t(top - r.objectives.begin())].name,
               *top);
  }
  if (!a.csv.empty()) io::write_sensitivity(a.csv, d.problem.study(), sens);
}

CLI::App* design_command(CLI::App& app, const char* name, const char* help, DesignArgs& a, const char* csv) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("study", a.study, "Study file (YAML)")->required();
  cmd->add_option("--design", a.design, "Model file of the design, e.g. a run's best.yaml")->required();
  cmd->add_option("--csv", a.csv, csv);
  cmd->add_flag("--quiet", a.quiet, "No table on the terminal (warnings still on stderr)");
  return cmd;
}

}  // namespace

void add_evaluate_commands(CLI::App& app) {
  auto e = std::make_shared<DesignArgs>();
  design_command(app, "evaluate", "Score one design under a study's objectives (docs/study.md)", *e,
                 "Also write the objective table here")
      ->callback([e] { evaluate(*e); });
  auto s = std::make_shared<DesignArgs>();
  CLI::App* cmd = design_command(app, "sensitivity",
                                 "Derivatives of a design's objectives with respect to every design coordinate (docs/study.md)",
                                 *s, "Also write the table here (the columns of a run's sensitivity.csv)");
  cmd->add_option("--step", s->step, "Finite-difference step, mm (1e-4 to 10; differences at it and at half of it, extrapolated)");
  cmd->callback([s] { sensitivity(*s); });
}

}  // namespace hardpoint::cli
