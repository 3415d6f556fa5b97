// `hardpoint pick RUN_DIR --design N -o MODEL` (or `--best OBJECTIVE`): one design of a run's
// archive (archive.csv, the non-dominated feasible designs it evaluated) as a model file.
#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "cli/commands.hpp"
#include "io/model_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"

namespace hardpoint::cli {
namespace {

struct PickArgs {
  std::string run, best, out;
  std::optional<std::size_t> design;
};

void pick(const PickArgs& a) {
  if (a.design.has_value() == !a.best.empty()) throw InputError("pick: give --design N or --best OBJECTIVE");
  const io::RunDir run = io::read_run_dir(a.run);
  const io::Individuals& archive = run.archive;
  const std::size_t n = archive.overall.size();
  if (n == 0)
    throw InputError(fmt::format("{}: the run has no archive (archive.csv, written by runs of this version) or it "
                                 "holds no design", a.run));
  std::size_t chosen = 0;
  if (a.design) {
    if (*a.design >= n)
      throw InputError(fmt::format("pick --design {}: the archive of {} has designs 0 to {}", *a.design, a.run, n - 1));
    chosen = *a.design;
  } else {
    const auto it = archive.fitness.find(a.best);
    if (it == archive.fitness.end()) {
      std::vector<std::string> names;
      for (const auto& o : run.objectives) names.push_back(o.name);
      throw InputError(fmt::format("pick --best {}: not an objective of the run (its objectives: {})", a.best,
                                   fmt::join(names, ", ")));
    }
    chosen = std::size_t(std::min_element(it->second.begin(), it->second.end()) - it->second.begin());
  }
  // The design variables as the run's study has them: its coordinates by their column names.
  const study::StudyProblem problem(io::read_study(io::read_record(a.run).study_file));
  std::vector<study::StudyProblem::Gene> genome;
  for (const study::DesignVariable& v : problem.study().design) {
    study::StudyProblem::Gene g{};
    for (int k = 0; k < 3; ++k) {
      const std::string name = fmt::format("{}_{}", v.key(), "xyz"[k]);
      const auto c = std::find(archive.coordinate_names.begin(), archive.coordinate_names.end(), name);
      if (c == archive.coordinate_names.end())
        throw InputError(fmt::format("{}/archive.csv: no column {}; the study has changed since the run", a.run, name));
      g[std::size_t(k)] = archive.coordinates[chosen][std::size_t(c - archive.coordinate_names.begin())];
    }
    genome.push_back(g);
  }
  ModelSpec spec = problem.design(genome);
  spec.name = fmt::format("{} — design {} of the archive of {}", problem.study().baseline.name, chosen,
                          problem.study().name);
  io::write_model_spec(spec, a.out);
  fmt::print("design {} of {} (overall fitness {:.6g}{}) written to {}\n", chosen, n, archive.overall[chosen],
             a.best.empty() ? "" : fmt::format(", the least {} of the archive", a.best), a.out);
}

}  // namespace

void add_pick_command(CLI::App& app) {
  auto a = std::make_shared<PickArgs>();
  CLI::App* cmd = app.add_subcommand("pick", "Write one design of a run's archive as a model file (docs/study.md)");
  cmd->add_option("run", a->run, "Run directory (hardpoint optimize --out)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--design", a->design, "The design's index in archive.csv (the report's parallel coordinates)");
  cmd->add_option("--best", a->best, "Instead: the archive's design of least fitness of this objective");
  cmd->add_option("-o,--out", a->out, "Model file to write")->required();
  cmd->callback([a] { pick(*a); });
}

}  // namespace hardpoint::cli
