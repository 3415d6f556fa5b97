#pragma once
// Project Chrono vehicle JSON (docs/import.md): a vehicle file with its DoubleWishbone or
// MacPhersonStrut suspension templates and AntirollBarRSD anti-roll bars, or one template
// alone, in metres and ISO 8855 axes; tyre JSON files for the tyre size.
#include <filesystem>
#include <optional>
#include <vector>

#include "io/exchange.hpp"

namespace hardpoint::io {

// A "Vehicle" file (two axles, "Suspension Input File" searched upward from the vehicle's
// folder as in Chrono's data tree) or a "Suspension" template used for both axles, the rear
// `wheelbase` mm behind the front (required then).
Exchange read_chrono(const std::filesystem::path& file, std::optional<double> wheelbase);

// A RigidTire, FialaTire or TMeasyTire file: diameter, width and (TMeasy) rim diameter in mm.
struct TireSize {
  double diameter = 0, width = 0;
  std::optional<double> rim_diameter;
};
TireSize read_chrono_tire(const std::filesystem::path& file);

// Writes `vehicle` and, beside it, <stem>_front.json, <stem>_rear.json (DoubleWishbone or
// MacPhersonStrut templates: geometry, camber and toe only), <stem>_front_tire.json,
// <stem>_rear_tire.json, for a rack <stem>_<axle>_steering.json (RackPinion: the pinion radius
// from the c-factor) and for a U-bar <stem>_<axle>_antirollbar.json (AntirollBarRSD). An axle
// the templates cannot express (a rocker, a T-bar, a U-bar of another shape) is an InputError
// saying why. Returns the files written.
std::vector<std::filesystem::path> write_chrono(const Exchange& ex, const std::filesystem::path& vehicle);

}  // namespace hardpoint::io
