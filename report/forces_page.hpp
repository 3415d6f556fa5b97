// The HTML page of `hardpoint forces ... --plot out.html`: per load case the linkage at the pose
// with every member drawn by its force (tension and compression told apart, width by size),
// and per corner the members' forces and the chassis pickups' reactions (docs/forces.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "kinematics/forces.hpp"
#include "report/views.hpp"

namespace hardpoint::report {

struct ForcesPage {
  std::string title, version;
  std::vector<std::pair<std::string, std::string>> facts;  // model, pose, ...
  Geometry geometry;                                       // the linkage at the pose
  std::vector<CaseForces> cases;
  std::array<bool, 4> corners{};                           // corners the model has
  const Model* model = nullptr;                            // for a solid axle's layout
};

std::string forces_page_html(const ForcesPage& page);
void write_forces_page(const ForcesPage& page, const std::filesystem::path& out);

}  // namespace hardpoint::report
