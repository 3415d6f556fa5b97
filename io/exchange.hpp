#pragma once
// Hardpoints as other tools exchange them (docs/import.md): named points per axle and side plus
// what places the wheels, converted to and from a ModelSpec in this one place. The Chrono, Adams
// and CSV readers and writers only map their names and axes onto this layer.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/model.hpp"

namespace hardpoint::io {

// The wheel centre, the one point every format gives in place of the model's wheel parameters.
inline constexpr std::string_view kWheelCentre = "TIRE_WheelCentre";

struct ExchangeAxle {
  SuspensionType type = SuspensionType::DoubleWishbone;  // whose points `left` and `right` give
  // Thesis point names and kWheelCentre -> mm, ISO 8855, in the file's own origin. The right
  // side is empty when it mirrors the left.
  std::map<std::string, Vec3> left, right;
  std::optional<double> tire_diameter, rim_diameter, tire_width, static_camber, static_toe;
  std::optional<bool> rack;         // steered by a rack; unset: the format does not say
  std::optional<double> c_factor;   // mm of rack travel per steering-wheel revolution
};

struct Exchange {
  std::string name;
  std::array<ExchangeAxle, 2> axles;
  std::vector<std::string> unknown;  // "where: name" of every point the model has no use for
  std::vector<std::string> notes;    // what the reader assumed (e.g. a .sub without [UNITS]: mm)
  ExchangeAxle& axle(Axle a) { return axles[int(a)]; }
  const ExchangeAxle& axle(Axle a) const { return axles[int(a)]; }
};

// What a file does not give: command-line values first, then the base model's, then defaults
// (each default used is reported in `notes`).
struct ImportOptions {
  std::optional<ModelSpec> base;                  // --template MODEL.yaml
  std::array<ExchangeAxle, 2> overrides;          // --tire-diameter, --c-factor, ...
  void validate() const;                          // throws std::invalid_argument naming the field
};

// The model: points shifted so that the origin is on the ground under the front axle's contact
// patches; the wheel placed so that its centre is the file's wheel centre. Throws InputError
// naming `source` for missing points, inconsistent wheels or an implausible car (wrong units or
// axes: see check_plausible).
ModelSpec to_model_spec(const Exchange& ex, const ImportOptions& opt, const std::string& source,
                        std::vector<std::string>& notes);
Exchange from_model_spec(const ModelSpec& spec);

// Tracks, wheelbase, tyre size and the side of the left wheels of a car, against the range of
// real cars; the message says which unit or axis mistake would give the value found.
void check_plausible(const ModelSpec& spec, const std::string& source);

// Point names of a type (thesis) plus kWheelCentre, in the model's order.
std::vector<std::string> exchange_point_names(SuspensionType type = SuspensionType::DoubleWishbone);

}  // namespace hardpoint::io
