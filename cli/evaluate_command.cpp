// `hardpoint evaluate STUDY --design MODEL_OR_BEST_YAML [--csv FILE]`: one design scored under
// a study, without optimizing.
#include <fmt/format.h>

#include <filesystem>

#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/model_file.hpp"
#include "io/study_file.hpp"

namespace hardpoint::cli {
namespace {

struct EvaluateArgs {
  std::string study, design, csv;
};

void evaluate(const EvaluateArgs& a) {
  const study::StudyProblem problem(io::read_study(a.study));
  const study::Study& s = problem.study();
  const auto genome = problem.genome_of(io::read_model_spec(a.design));
  for (std::size_t i = 0; i < genome.size(); ++i) {
    const auto& region = problem.loci()[i].region;
    const auto inside = region.nearest(genome[i]);
    if (region.hard() && (Vec3(inside[0], inside[1], inside[2]) - Vec3(genome[i][0], genome[i][1], genome[i][2])).norm() > 1e-9)
      fmt::print(stderr, "warning: {}: design {} lies outside its hard region\n", a.design, s.design[i].key());
  }
  std::vector<study::ObjectiveCurve> curves;
  try {
    curves = problem.curves(genome);
  } catch (const study::Infeasible& e) {
    throw InputError(fmt::format("{}: the design cannot be evaluated under {}: {}", a.design, a.study, e.what()));
  }
  double sum = 0;
  for (const auto& c : curves) sum += c.fitness;
  const double overall = sum / double(curves.size());  // eq. 31
  std::string table = "objective,motion,channel,unit,scaling,fitness,share\n";
  fmt::print("{:<28} {:<9} {:<24} {:>14} {:>8}\n", "objective", "motion", "channel", "fitness", "share %");
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const study::Objective& o = s.objectives[i];
    const std::string motion(motion_name(s.evaluations[o.evaluation].sweep.swept));
    const double share = sum > 0 ? 100 * curves[i].fitness / sum : 0.0;
    fmt::print("{:<28} {:<9} {:<24} {:>14.6g} {:>8.2f}\n", o.name, motion, o.channel, curves[i].fitness, share);
    table += fmt::format("{},{},{},{},{:.17g},{:.17g},{:.6g}\n", o.name, motion, o.channel, channel_unit(o.channel),
                         o.scaling, curves[i].fitness, share);
  }
  fmt::print("overall fitness (eq. 31) {:.10g}\n", overall);
  if (!a.csv.empty()) io::write_file(a.csv, table);
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand("evaluate", "Score one design under a study's objectives (docs/study.md)");
  cmd->add_option("study", a->study, "Study file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--design", a->design, "Model file of the design, e.g. a run's best.yaml")->required()->check(CLI::ExistingFile);
  cmd->add_option("--csv", a->csv, "Also write the objective table here");
  cmd->callback([a] { evaluate(*a); });
}

}  // namespace hardpoint::cli
