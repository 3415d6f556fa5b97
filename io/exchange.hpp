#pragma once
// Hardpoints as other tools exchange them (docs/import.md): named points per axle and side plus
// what places the wheels, converted to and from a ModelSpec in this one place. The Chrono, Adams
// and CSV readers and writers only map their names and axes onto this layer.
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "kinematics/model.hpp"

namespace hardpoint::io {

// The wheel centre, the one point every format gives in place of the model's wheel parameters.
inline constexpr std::string_view kWheelCentre = "TIRE_WheelCentre";

// What an axle's points belong to: its type, how its spring is driven, its anti-roll bar
// (kinematics/suspension.hpp).
struct ExchangeLayout {
  SuspensionType type = SuspensionType::DoubleWishbone;
  ActuationSpec actuation;
  BarSpec bar;
  bool operator==(const ExchangeLayout&) const;  // the same points and the same labels (bar stiffness too)
};

struct ExchangeAxle {
  // Thesis point names and kWheelCentre -> mm, ISO 8855, in the file's own origin. The right
  // side is empty when it mirrors the left.
  std::map<std::string, Vec3> left, right;
  // Set by a format that names it (a Chrono template); else the --template model's, or the one
  // layout whose points are those given (layout_of).
  std::optional<ExchangeLayout> layout;
  std::optional<double> tire_diameter, rim_diameter, tire_width, static_camber, static_toe;
  std::optional<bool> rack;         // steered by a rack; unset: the format does not say
  std::optional<double> c_factor;   // mm of rack travel per steering-wheel revolution
  // The axle's own points, of neither side and not mirrored: a Pitman-arm steering's linkage
  // (kPitmanPointNames; Adams' `single` symmetry, a table's side `single`). Given: it steers so.
  std::map<std::string, Vec3> single;
  std::optional<double> box_ratio;  // the Pitman arm's: steering-wheel deg per arm deg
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

// Point names of every layout (thesis) plus kWheelCentre, in the model's order.
std::vector<std::string> exchange_point_names();

// The layouts a file's point names can describe, each once, a double A-arm with a direct
// coil-over first; layout_of: the first whose points (kWheelCentre aside) are exactly `names`.
std::span<const ExchangeLayout> exchange_layouts();
std::optional<ExchangeLayout> layout_of(const std::vector<std::string>& names);

// What of the model no exchange format carries (its vehicle data, spring rates, bushings,
// tyre stiffness, packaging solids), for `export` to name: --template gives them back.
std::vector<std::string> not_exchanged(const ModelSpec& spec);

// What a format that carries points alone (CSV, Adams) loses of `ex`: per axle, a layout its
// points do not tell (read back as layout_of(points)) and a bar stiffness, for the output.
std::vector<std::string> not_carried_by_points(const Exchange& ex);

}  // namespace hardpoint::io
