// How the kinematic channel and motion-input columns are named, and their axis labels (the
// units themselves come from the channel registry, kinematics/registry.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hardpoint::report {

// A result column: "<channel>_<corner>" (fl fr rl rr), "<channel>_<axle>" (front rear) or a
// plain vehicle channel (where `where` is empty).
struct ChannelColumn {
  std::string channel, where;
};

bool is_corner(std::string_view name);   // fl fr rl rr

// nullopt for a position column "<POINT>_<corner>_x|y|z", which is not a channel.
std::optional<ChannelColumn> parse_channel_column(const std::string& column);

// Axis labels: "toe [deg]"; "heave [mm]" for the input column "heave_mm", and "steering wheel
// angle [deg]" for "steer_deg".
std::string channel_label(const std::string& channel, const std::string& unit);
std::string input_label(const std::string& input);

}  // namespace hardpoint::report
