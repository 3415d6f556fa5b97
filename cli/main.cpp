#include <fmt/format.h>

#include <exception>

#include "base/errors.hpp"
#include "cli/commands.hpp"
#include "cli/report_command.hpp"
#include "cli/tire_commands.hpp"

// Exit status (base/errors.hpp, README, docs/errors.md): 0 done (also --help, --version), 1 bad
// input (usage errors included), 2 ran but could not finish, 3 an input or output file failed,
// 4 an internal error.
int main(int argc, char** argv) {
  using namespace hardpoint;
  CLI::App app{"hardpoint: suspension kinematics analysis and optimization"};
  app.require_subcommand(1);
  app.set_version_flag("--version", HARDPOINT_VERSION);
  cli::add_simulate_commands(app);
  cli::add_optimize_command(app);
  cli::add_evaluate_commands(app);
  cli::add_report_command(app);
  cli::add_tire_commands(app);
  cli::add_exchange_commands(app);
  cli::add_studio_command(app);
  cli::add_pick_command(app);
  cli::add_forces_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help); its own codes (105, 106, ...) become 1.
    return app.exit(e) == 0 ? exit_status::done : exit_status::bad_input;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", error_message(e));
    return static_cast<int>(error_kind(e));
  }
  return exit_status::done;
}
