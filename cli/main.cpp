#include <fmt/format.h>

#include <exception>

#include "cli/commands.hpp"
#include "cli/report_command.hpp"
#include "cli/tire_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hardpoint: suspension kinematics analysis and optimization"};
  app.require_subcommand(1);
  app.set_version_flag("--version", HARDPOINT_VERSION);
  hardpoint::cli::add_simulate_commands(app);
  hardpoint::cli::add_optimize_command(app);
  hardpoint::cli::add_report_command(app);
  hardpoint::cli::add_tire_commands(app);
  hardpoint::cli::add_exchange_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hardpoint::cli::Incomplete& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
