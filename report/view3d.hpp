// The interactive 3-D view of the linkage through a sweep (simulate --plot, the report, the
// studio): report/view3d.js, drawn with three.js (both inlined in the page: nothing is fetched),
// draws every point and link the geometry provides, coloured by body, springs and dampers as
// such, the wheels, the ground; per design and per step. docs/report.md describes it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "report/simulation_page.hpp"   // ChannelTable
#include "report/views.hpp"             // Geometry

namespace hardpoint::report {

// One design through one sweep, as the script draws it.
struct Animation {
  std::string label;
  std::vector<std::string> points;              // point keys, e.g. "UPRI_LowPnt_fl"
  std::vector<std::array<int, 2>> segments;     // pairs of indices into points
  struct Wheel {
    int centre;                 // index of the wheel centre in points
    std::array<int, 2> carrier; // two more points of the wheel carrier: they turn the spin axis
    Vec3 axis;                  // unit spin axis at the static position
    double diameter, width;
  };
  std::vector<Wheel> wheels;
  struct Element {
    std::string kind;           // spring, damper or coilover (io::kElementKinds)
    int from, to;               // indices into points: the moving end, the chassis end
  };
  std::vector<Element> elements;
  std::vector<double> rest;                     // x y z of every point at the static position
  std::vector<double> input;                    // the swept input per step
  std::vector<std::vector<double>> xyz;         // per step, x y z of every point (mm)
};

// Every point of `g` that the sweep has position columns for ("<key>_x|y|z"), g's links
// between them, and its wheels; one step per sweep row. A sweep without position columns
// gives one step: the static geometry.
Animation animation(const Geometry& g, const ChannelTable& sweep);

// The design as the script reads it (positions to 0.001 mm).
nlohmann::json to_json(const Animation& a);

// One sweep of one or more designs (the first solid, the others dashed).
struct SweepScene {
  std::string input;                 // axis label of the swept input, e.g. "heave [mm]"
  std::vector<Animation> designs;
};

// The view's HTML: its stage, controls, legend, data and scripts (three.js and view3d.js);
// with several sweeps a selector. window.hardpointView is the view (view3d.js's API).
// Throws std::invalid_argument if there is nothing to draw.
std::string view3d_html(const std::vector<SweepScene>& sweeps);

}  // namespace hardpoint::report
