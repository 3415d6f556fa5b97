#pragma once
// The forces of `hardpoint forces` as CSV (one row per member, pickup and bar of each corner of
// each case) and JSON (docs/forces.md).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "kinematics/forces.hpp"

namespace hardpoint::io {

void write_forces_csv(const Model& model, const std::vector<CaseForces>& cases, const std::filesystem::path& file);
nlohmann::json forces_json(const Model& model, const MotionState& state, const std::vector<CaseForces>& cases);

}  // namespace hardpoint::io
