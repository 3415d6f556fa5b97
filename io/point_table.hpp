#pragma once
// Hardpoint tables as spreadsheets give them (CSV, docs/import.md): a header row naming the
// columns name, x, y, z and optionally side and axle; one point per row, mm, ISO 8855.
#include <filesystem>
#include <optional>

#include "io/exchange.hpp"

namespace hardpoint::io {

// Rows without an axle column belong to `axle`; without a side column to the left (the right
// mirrors it). Commas or semicolons separate the cells; cells may be double-quoted.
Exchange read_point_table(const std::filesystem::path& file, Axle axle = Axle::Front);
void write_point_table(const Exchange& ex, const std::filesystem::path& file);

}  // namespace hardpoint::io
