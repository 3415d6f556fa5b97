// Assembly of a self-contained HTML page: inline CSS and SVG only, nothing fetched.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hardpoint::report::html {

// The whole document; body is HTML.
std::string document(std::string_view title, std::string_view body);

// Inline SVGs in a grid whose columns are at least min_width px wide (they scale down to fit).
std::string figures(const std::vector<std::string>& svgs, int min_width = 390);

// A table of text cells (escaped here); cells that read as numbers are right-aligned.
std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

// A row of "name: value" facts, as in a page header.
std::string facts(const std::vector<std::pair<std::string, std::string>>& items);

}  // namespace hardpoint::report::html
