#pragma once
// The options of `hardpoint forces --case` and `hardpoint simulate --case` (docs/forces.md,
// "Load-case file" and "Named cases"); study/load_cases.hpp turns them into load cases.
#include <CLI/CLI.hpp>

#include <string>

#include "study/load_cases.hpp"

namespace hardpoint::cli {

using CaseArgs = study::LoadCaseRequest;

// --case (`what` its help) and the named cases' options.
CLI::Option* add_case_options(CLI::App* app, CaseArgs& a, const std::string& what);

}  // namespace hardpoint::cli
