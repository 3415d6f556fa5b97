#pragma once
// Shared by the importer targets: what `hardpoint import` does after reading, the model made
// from the points with what no file gives (tyre sizes, c-factor, vehicle data) from options.
#include "io/exchange.hpp"
#include "io/model_file.hpp"

namespace hardpoint::fuzz {

// --template examples/gt3/gt3.yaml, for the GT3 seeds (Adams, CSV).
inline io::ImportOptions gt3_template() {
  static const ModelSpec gt3 = io::read_model_spec(std::filesystem::path(HARDPOINT_SOURCE_DIR) / "examples/gt3/gt3.yaml");
  io::ImportOptions options;
  options.base = gt3;
  return options;
}

// --tire-diameter 620 --c-factor 60, for the Chrono template (one tyre size front and rear).
inline io::ImportOptions one_tyre() {
  io::ImportOptions options;
  for (auto& axle : options.overrides) axle.tire_diameter = 620, axle.c_factor = 60;
  return options;
}

inline void import_model(const io::Exchange& ex, const io::ImportOptions& options) {
  std::vector<std::string> notes;
  io::to_model_spec(ex, options, "fuzz", notes);
}

}  // namespace hardpoint::fuzz
