// Axis labels of a sweep's channel and input columns (names and units from the channel
// registry, kinematics/registry.hpp).
#pragma once

#include <string>

#include "kinematics/registry.hpp"

namespace hardpoint::report {

std::string channel_label(const ChannelInfo& c);  // "toe [deg]"
std::string column_label(const Column& c);        // "anti_dive_fl [%]"
// "heave [mm]", "roll [deg]", "pitch [deg]"; "steering wheel angle [deg]" for steer.
std::string input_label(Motion m);

}  // namespace hardpoint::report
