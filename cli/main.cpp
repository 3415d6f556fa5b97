#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <new>

#include "cli/commands.hpp"
#include "cli/report_command.hpp"
#include "cli/tire_commands.hpp"
#include "io/errors.hpp"

// Exit status (io/errors.hpp, README): 0 done (also --help, --version), 1 bad input (usage
// errors included), 2 ran but could not finish, 3 an input or output file failed.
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
  const auto report = [](const std::exception& e, int status) {
    fmt::print(stderr, "error: {}\n", e.what());
    return status;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help); its own codes (105, 106, ...) become 1.
    return app.exit(e) == 0 ? exit_status::done : exit_status::bad_input;
  } catch (const Incomplete& e) {
    return report(e, exit_status::incomplete);
  } catch (const IoError& e) {
    return report(e, exit_status::io_failure);
  } catch (const std::filesystem::filesystem_error& e) {
    return report(e, exit_status::io_failure);
  } catch (const std::bad_alloc& e) {
    return report(std::runtime_error("out of memory"), exit_status::incomplete);
  } catch (const std::exception& e) {
    return report(e, exit_status::bad_input);
  }
  return exit_status::done;
}
