#pragma once
// The K&C rig's curves and summary sheet (`hardpoint kc`) as CSV and JSON (docs/forces.md).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "kinematics/kc_rig.hpp"

namespace hardpoint::io {

// One row per event, step and corner: event,input,value,corner,toe_deg,camber_deg,
// wheel_centre_x_mm,wheel_centre_y_mm,wheel_centre_z_mm,contact_patch_y_mm,pad_force_N.
void write_kc_csv(const KcResult& r, const std::filesystem::path& file);
// The summary sheet as CSV: gradient,unit,fl,fr,rl,rr (per axle: front,rear), definition.
void write_kc_summary_csv(const KcResult& r, const std::filesystem::path& file);
nlohmann::json kc_json(const Model& model, const KcResult& r);
// What the rig leaves out of the model, said wherever its values would be (the command's
// warning, the JSON's left_out, the page): its solid axles, not on its pads yet. Empty: nothing.
std::string kc_left_out(const Model& model);

}  // namespace hardpoint::io
