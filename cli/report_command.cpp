#include "cli/report_command.hpp"

#include <filesystem>
#include <memory>

#include "report/run_report.hpp"

namespace hardpoint::cli {

void add_report_command(CLI::App& app) {
  struct Args {
    std::filesystem::path run_dir, out = "report.html";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write the HTML report (convergence, objective curves, Pareto set, drawings) of an optimization run");
  cmd->add_option("run_dir", args->run_dir, "Run directory written by `hardpoint optimize`")
      ->required();
  cmd->add_option("-o,--out", args->out, "HTML file to write")->capture_default_str();
  cmd->callback([args] { report::write_run_report(args->run_dir, args->out); });
}

}  // namespace hardpoint::cli
