#pragma once
// A design at its static position, as the drawings need it: every point of every corner, the
// links between them and the wheels. One source for the simulate page and geometry.json.
#include <nlohmann/json.hpp>

#include "kinematics/motion.hpp"
#include "io/drawing.hpp"

namespace hardpoint::io {

Geometry static_geometry(const Model& model, const std::string& label);
// The same at a motion state (the wheels drawn at their static camber and toe, moved with
// their centres); nullopt when a corner cannot be assembled there.
std::optional<Geometry> geometry_at(const Model& model, const std::string& label, const MotionState& state);
nlohmann::json to_json(const Geometry& g);

}  // namespace hardpoint::io
