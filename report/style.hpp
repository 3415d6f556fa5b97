// The colours and line styles every report page uses, so that baseline, optimized and target
// look the same in every plot and drawing.
#pragma once

#include <string>
#include <string_view>

namespace hardpoint::report::style {

inline const std::string baseline = "#1f5fa8";    // blue
inline const std::string optimized = "#d6402b";   // red
inline const std::string target = "#222222";      // black, dashed
inline const std::string target_dash = "6 4";
inline const std::string weight = "#3a9a3a";      // green, thin, right-hand axis
inline const std::string weight_fill = "rgba(58,154,58,0.07)";
inline const std::string region = "#8a5cc2";      // design regions, translucent fill
inline const std::string region_fill = "rgba(138,92,194,0.12)";
inline const std::string exclusion = "#444444";   // keep-out regions: grey, dashed, hatched grey fill
inline const std::string exclusion_dash = "4 3";
inline const std::string exclusion_fill = "rgba(60,60,60,0.22)";
inline const std::string population = "#a8a8a8"; // Pareto plots: individuals not in rank 1

// Designs in a comparison: the first solid, the second dashed; colours are baseline/optimized.
inline const std::string& design_colour(size_t index) { return index == 0 ? baseline : optimized; }
inline std::string design_dash(size_t index) { return index == 0 ? "" : "7 4"; }

// Corners and axles overlaid in one plot of a simulation page; vehicle channels in dark grey.
inline std::string corner_colour(std::string_view corner) {
  if (corner == "fl" || corner == "front") return "#1f5fa8";
  if (corner == "fr" || corner == "rear") return "#e08a1e";
  if (corner == "rl") return "#2e9a4a";
  if (corner == "rr") return "#8a5cc2";
  return "#333333";
}

}  // namespace hardpoint::report::style
