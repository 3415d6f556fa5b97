#pragma once
// `hardpoint tire` (peak force, its slip angle and the best camber of a .tir tire, with
// curves as CSV or an HTML page) and `hardpoint loads` (steady-state tire loads in a corner).
#include <CLI/CLI.hpp>

#include "kinematics/model.hpp"

namespace hardpoint::cli {

void add_tire_commands(CLI::App& app);

// The LLTD as the front share of the model's static roll stiffness (docs/tire.md): InputError
// naming `file` without spring rates on both axles. Returns where it came from, for the output.
std::string lltd_from_model(const Model& model, const std::string& file, double& lltd);

}  // namespace hardpoint::cli
