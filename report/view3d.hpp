// The interactive 3-D view of the linkage through a sweep (simulate --plot, the report): a
// canvas and a small script written for the page (no library, nothing fetched) that draws every
// point and segment the geometry provides, per design and per step, and the wheels as discs.
// Drag rotates, the wheel zooms, buttons give the front, side, top and isometric views, a
// slider with play/pause steps through the sweep. docs/report.md describes it.
#pragma once

#include <array>
#include <string>
#include <vector>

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
  std::vector<double> rest;                     // x y z of every point at the static position
  std::vector<double> input;                    // the swept input per step
  std::vector<std::vector<double>> xyz;         // per step, x y z of every point (mm)
};

// Every point of `g` that the sweep has position columns for ("<key>_x|y|z"), g's links
// between them, and its wheels; one step per sweep row. A sweep without position columns
// gives one step: the static geometry.
Animation animation(const Geometry& g, const ChannelTable& sweep);

// One sweep of one or more designs (drawn in style::design_colour order).
struct SweepScene {
  std::string input;                 // axis label of the swept input, e.g. "heave [mm]"
  std::vector<Animation> designs;
};

// The view's HTML: a canvas, its controls and the script; with several sweeps a selector.
// Throws std::invalid_argument if there is nothing to draw.
std::string view3d_html(const std::vector<SweepScene>& sweeps);

}  // namespace hardpoint::report
