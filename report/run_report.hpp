// The HTML report of an optimization run directory (issue 5; thesis Figures 47-59, 67-78).
#pragma once

#include <filesystem>
#include <string>

#include "io/run_dir.hpp"

namespace hardpoint::report {

std::string run_report_html(const io::RunDir& run);

// Reads run_dir (throws naming the file that is missing or malformed) and writes the page
// to out atomically.
void write_run_report(const std::filesystem::path& run_dir, const std::filesystem::path& out);

}  // namespace hardpoint::report
