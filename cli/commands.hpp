#pragma once
// Each subcommand of `hardpoint` registers itself on the app; main() runs the one chosen.
#include <CLI/CLI.hpp>
#include <stdexcept>

namespace hardpoint::cli {

void add_simulate_commands(CLI::App& app);  // simulate, check
void add_optimize_command(CLI::App& app);
void add_exchange_commands(CLI::App& app);  // import, export

// Thrown by a command that ran but could not finish its work (a sweep that stopped early):
// what it did finish is written, and hardpoint exits with status 2.
struct Incomplete : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace hardpoint::cli
