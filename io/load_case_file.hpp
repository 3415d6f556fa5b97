#pragma once
// The load-case file of `hardpoint forces --case FILE` (YAML, docs/forces.md): named cases, each
// with every corner's load from the road on the tyre in the ground frame.
#include <filesystem>
#include <vector>

#include "io/model_file.hpp"
#include "kinematics/forces.hpp"

namespace hardpoint::io {

// Every case must give every corner `model` has, and no other; InputError names the file, line
// and key of what is missing, unknown or not a number.
std::vector<LoadCase> read_load_cases(const std::filesystem::path& file, const Model& model);

}  // namespace hardpoint::io
