// The HTML page of `hardpoint kc ... --plot out.html`: the summary sheet of gradients at the
// design position, then per event toe, camber and the pad forces over its input, corners
// overlaid (docs/forces.md, "K&C rig").
#pragma once

#include <filesystem>
#include <string>

#include "kinematics/kc_rig.hpp"

namespace hardpoint::report {

std::string kc_page_html(const Model& model, const KcResult& r, const std::string& title, const std::string& version);
void write_kc_page(const Model& model, const KcResult& r, const std::string& title, const std::string& version,
                   const std::filesystem::path& out);

}  // namespace hardpoint::report
