#pragma once
// Adams/Car subsystem files (.sub, TeimOrbit format; docs/import.md): the [HARDPOINT] table
// with or without a symmetry column, [UNITS], the camber and toe parameters; Adams' axes
// (X rearward, Y right, Z up) turned into ISO 8855.
#include <filesystem>
#include <vector>

#include "io/exchange.hpp"

namespace hardpoint::io {

// One subsystem file per axle; which axle from [SUBSYSTEM_HEADER] MINOR_ROLE, else the order
// given (front first).
Exchange read_adams(const std::vector<std::filesystem::path>& files);

// One subsystem per axle, in mm and Adams' axes: <stem>_front.sub and <stem>_rear.sub beside
// `file`; the double-wishbone template's names where it has the point, else hardpoint's own
// (the thesis name in lower case: rock_rodpnt), each axle's said in `notes`. Returns the files
// written.
std::vector<std::filesystem::path> write_adams(const Exchange& ex, const std::filesystem::path& file,
                                               std::vector<std::string>& notes);

}  // namespace hardpoint::io
