#pragma once
// What a drawing of a design needs, as plain data, and its computation: every point of every
// corner at a pose, the links between them, the springs and dampers, the wheels. The linkage's
// layout (suspension.hpp) says what is drawn; a solve says where. io/ writes it (geometry.json,
// the run directory) and reads it back, report/ and the studio draw it; neither computes it.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kinematics/motion.hpp"

namespace hardpoint {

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

struct Geometry {
  std::string label;
  std::map<std::string, Point3> points;                      // key "<POINT>_<corner>", e.g. "UPRI_LowPnt_fl"
  std::vector<std::pair<std::string, std::string>> links;    // pairs of point keys drawn as lines
  std::map<std::string, Wheel> wheels;                       // key: corner fl fr rl rr
  std::vector<Element> elements = {};
  std::map<std::string, std::string> corners = {};           // each point key's corner (fl fr rl rr)
};

// The design at its static position; throws std::invalid_argument when it cannot be solved.
Geometry static_geometry(const Model& model, const std::string& label);
// The same at a motion state (the wheels drawn at their static camber and toe, moved with
// their centres); nullopt when a corner cannot be assembled there.
std::optional<Geometry> geometry_at(const Model& model, const std::string& label, const MotionState& state);

}  // namespace hardpoint
