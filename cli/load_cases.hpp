#pragma once
// The load cases of `hardpoint forces --case` and `hardpoint simulate --case` (docs/forces.md,
// "Load-case file" and "Named cases"): a file or a named steady-state case, and the named
// cases' options.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "kinematics/forces.hpp"
#include "tire/load_transfer.hpp"

namespace hardpoint::cli {

struct CaseArgs {
  std::string cases;          // --case FILE_OR_NAME
  tire::Manoeuvre manoeuvre;  // aero and LLTD; the accelerations come from the named case
  std::optional<double> lateral_g, longitudinal_g, vertical_g;
  std::optional<double> lltd_front;  // default: the front share of the model's roll stiffness
  bool inboard_brakes = false;
};

// --case (`what` its help) and the named cases' options.
CLI::Option* add_case_options(CLI::App* app, CaseArgs& a, const std::string& what);
// The cases of --case on `model` (read from `model_file`); InputError for a bad one.
std::vector<LoadCase> load_cases(const Model& model, const std::string& model_file, const CaseArgs& a);

}  // namespace hardpoint::cli
