#pragma once
// What a drawing of a design needs, as plain data: the points of every corner, the links
// between them, the wheels and the design regions. io/ writes and reads it (geometry.json,
// the run directory); report/ draws it.
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hardpoint::io {

using Point3 = std::array<double, 3>;  // mm, ISO 8855 axes

struct Wheel {
  Point3 centre, axis;  // axis: unit spin axis, pointing outward
  double diameter, width;
  std::vector<std::string> carrier = {};  // the point keys on the wheel carrier (the upright), which turn it
};

// A spring, a damper, or both on one axis (a coil-over, a strut), drawn as its symbol between
// two point keys instead of the plain line of its link.
struct Element {
  enum class Kind { spring, damper, coilover } kind;
  std::string from, to;  // the moving end, the chassis end
};
inline constexpr std::array<std::string_view, 3> kElementKinds{"spring", "damper", "coilover"};  // geometry.json

struct Geometry {
  std::string label;
  std::map<std::string, Point3> points;                      // key "<POINT>_<corner>", e.g. "UPRI_LowPnt_fl"
  std::vector<std::pair<std::string, std::string>> links;    // pairs of point keys drawn as lines
  std::map<std::string, Wheel> wheels;                       // key: corner fl fr rl rr
  std::vector<Element> elements = {};
  std::map<std::string, std::string> corners = {};           // each point key's corner (fl fr rl rr)
};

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
