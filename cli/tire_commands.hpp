#pragma once
// `hardpoint tire` (peak force, its slip angle and the best camber of a .tir tire, with
// curves as CSV or an HTML page) and `hardpoint loads` (steady-state tire loads in a corner).
#include <CLI/CLI.hpp>

#include "kinematics/model.hpp"

namespace hardpoint::cli {

void add_tire_commands(CLI::App& app);

}  // namespace hardpoint::cli
