#pragma once
// Each subcommand of `hardpoint` registers itself on the app; main() runs the one chosen.
#include <CLI/CLI.hpp>
#include <stdexcept>

#include "base/errors.hpp"

namespace hardpoint::cli {

void add_simulate_commands(CLI::App& app);  // simulate, check
void add_optimize_command(CLI::App& app);
void add_evaluate_commands(CLI::App& app);  // evaluate, sensitivity: one design under a study
void add_exchange_commands(CLI::App& app);  // import, export
void add_studio_command(CLI::App& app);     // the design studio's server
void add_pick_command(CLI::App& app);       // pick: a design of a run's archive as a model file
void add_forces_commands(CLI::App& app);    // forces (member forces for load cases), kc (K&C rig)

// A command that ran but could not finish (a sweep that stopped early) throws Incomplete
// (base/errors.hpp) after writing what it did finish: exit status 2.
using hardpoint::Incomplete;

}  // namespace hardpoint::cli
