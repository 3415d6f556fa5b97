// The HTML page of `hardpoint simulate ... --plot out.html [--compare OTHER]`: every channel
// over the swept input, corners (or axles) overlaid, and with two designs both overlaid
// (colour per corner, the second design dashed); then the three-view drawing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "kinematics/registry.hpp"
#include "report/views.hpp"   // Geometry, Wheel

namespace hardpoint::report {

struct ChannelTable {                       // one design's sweep
  std::string label;                        // e.g. file name of the model
  std::vector<Column> columns;              // columns[0] is the input; positions are not plotted
  std::vector<std::vector<double>> rows;
};

struct SimulationPage {
  std::string title, version;
  std::vector<ChannelTable> designs;        // one, or two to compare (same input column)
  std::vector<Geometry> geometry;           // drawn in the same order; may be empty
};

// Throws std::invalid_argument for designs that sweep different inputs or rows that do not
// match their columns.
std::string simulation_page_html(const SimulationPage& page);
void write_simulation_page(const SimulationPage& page, const std::filesystem::path& out);

}  // namespace hardpoint::report
