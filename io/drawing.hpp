#pragma once
// What a drawing of a design needs beyond its computed Geometry (kinematics/drawing.hpp): the
// design regions, and the names geometry.json gives to springs and dampers. io/ writes and
// reads them (geometry.json, the run directory); report/ draws them.
#include <array>
#include <string>
#include <string_view>

#include "kinematics/drawing.hpp"

namespace hardpoint::io {

// geometry.json's names of Element::Kind, in its order.
inline constexpr std::array<std::string_view, 3> kElementKinds{"spring", "damper", "coilover"};

// Where an optimization may move a pickup point (drawn on the corner it names), or, with
// `exclusion`, one of the keep-out solids it must stay outside.
struct Region {
  std::string point, axle, corner;
  enum class Shape { box, sphere, cylinder, ellipsoid } shape;
  Point3 min{}, max{};                // box
  Point3 centre{};                    // sphere, ellipsoid
  double radius = 0;                  // sphere, cylinder
  std::array<Point3, 2> ends{};       // cylinder: its axis's end points
  Point3 semi_axes{};                 // ellipsoid, along X, Y, Z
  bool exclusion = false;
};

}  // namespace hardpoint::io
