#include "report/html.hpp"

#include <cctype>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "report/svg.hpp"

namespace hardpoint::report::html {
namespace {

constexpr std::string_view css = R"(
body { font-family: sans-serif; margin: 0 auto; padding: 16px 24px; max-width: 1500px; color: #1a1a1a; }
h1 { font-size: 22px; margin: 4px 0 8px; }
h2 { font-size: 18px; margin: 28px 0 8px; border-bottom: 1px solid #ccc; padding-bottom: 4px; }
h3 { font-size: 15px; margin: 18px 0 6px; }
p.note { color: #444; font-size: 13px; margin: 4px 0 10px; }
.warning { background: #fff3cd; border: 1px solid #e0b84a; padding: 8px 12px; margin: 10px 0; }
.facts { display: flex; flex-wrap: wrap; gap: 4px 22px; font-size: 14px; margin: 6px 0 10px; }
.facts b { font-weight: 600; }
.grid { display: grid; gap: 12px 18px; }
.grid svg { max-width: 100%; height: auto; display: block; margin: 0 auto; }
table { border-collapse: collapse; font-size: 13px; margin: 6px 0 12px; }
th, td { border: 1px solid #d0d0d0; padding: 3px 8px; }
th { background: #f0f0f0; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
)";

bool numeric(const std::string& cell) {
  size_t i = cell[0] == '-' || cell[0] == '+' ? 1 : 0;
  return i < cell.size() && (std::isdigit(static_cast<unsigned char>(cell[i])) || cell[i] == '.');
}

}  // namespace

std::string document(std::string_view title, std::string_view body) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n"
      "<style>{}</style>\n</head>\n<body>\n{}\n</body>\n</html>\n",
      escape(title), css, body);
}

std::string figures(const std::vector<std::string>& svgs, int min_width) {
  std::string out = fmt::format(
      "<div class=\"grid\" style=\"grid-template-columns: repeat(auto-fill, minmax(min({}px, 100%), 1fr))\">\n",
      min_width);
  for (const auto& svg : svgs) out += "<div>" + svg + "</div>\n";
  return out + "</div>\n";
}

std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "<table>\n<tr>";
  for (const auto& h : header) out += "<th>" + escape(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const auto& cell : row)
      out += (!cell.empty() && numeric(cell) ? "<td class=\"num\">" : "<td>") + escape(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string facts(const std::vector<std::pair<std::string, std::string>>& items) {
  std::string out = "<div class=\"facts\">";
  for (const auto& [name, value] : items) out += "<span><b>" + escape(name) + ":</b> " + escape(value) + "</span>";
  return out + "</div>\n";
}

}  // namespace hardpoint::report::html
