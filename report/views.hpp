// The three-view drawing of one or more suspension designs at their static position (thesis
// Figures 76-78). ISO 8855 axes: X forward, Y left, Z up, in mm.
#pragma once

#include <vector>

#include "io/drawing.hpp"
#include "report/svg.hpp"

namespace hardpoint::report {

// The drawn data (kinematics/drawing.hpp, io/drawing.hpp); these names keep the drawing code short.
using Vec3 = Point3;
using hardpoint::Element;
using hardpoint::Geometry;
using io::Region;
using hardpoint::Wheel;

// Front views of the front and of the rear axle (looking along -X, from the front: +Y to the
// right), a side view of the left corners (from the left: +X to the left) and a top view of all
// four (from above: +X to the right, +Y up). Design i is drawn in style::design_colour(i).
// Springs and dampers (Geometry::elements) are drawn as their symbols, not as plain links.
// A view with nothing to draw (e.g. the rear axle of a front-axle model) is left out.
// Overlays are lines drawn over the designs in every view that shows their corner (members
// coloured by their force, docs/forces.md).
struct OverlayLine {
  std::string corner;
  Vec3 from, to;
};
struct Overlay {
  std::string name;  // legend entry
  Style style;
  std::vector<OverlayLine> lines;
};
std::vector<Plot> three_views(const std::vector<Geometry>& designs, const std::vector<Region>& regions,
                              const std::vector<Overlay>& overlays = {});

}  // namespace hardpoint::report
