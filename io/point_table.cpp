#include "io/point_table.hpp"

#include <fmt/format.h>

#include <sstream>

#include "io/atomic_file.hpp"
#include "io/model_file.hpp"
#include "base/input_text.hpp"
#include "base/numbers.hpp"

namespace hardpoint::io {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The cells of line n of `file`; a quote left open is refused (it would swallow the separators).
std::vector<std::string> cells(const std::string& line, char sep, const std::string& file, int n) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == sep && !quoted) out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  if (quoted) throw InputError(fmt::format("{}:{}: a quote (\") is not closed on this line", file, n));
  for (auto& cell : out) {
    const auto a = cell.find_first_not_of(" \t"), b = cell.find_last_not_of(" \t");
    cell = a == std::string::npos ? "" : cell.substr(a, b - a + 1);
  }
  return out;
}

}  // namespace

Exchange read_point_table(const std::filesystem::path& file, Axle axle) {
  std::istringstream in(read_input(file, kMaxInputBytes, "a hardpoint table"));
  const std::string f = file.string();
  std::string line;
  int n = 1;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}:1: empty file; expected a header row name,x,y,z", f));
  const char sep = line.find(';') != std::string::npos && line.find(',') == std::string::npos ? ';' : ',';
  std::vector<std::string> header = cells(line, sep, f, 1);
  for (auto& h : header) h = lower(h);
  for (std::size_t i = 0; i < header.size(); ++i)
    if (!header[i].empty() && std::find(header.begin(), header.begin() + long(i), header[i]) != header.begin() + long(i))
      throw InputError(fmt::format("{}:1: the column {} is given twice", f, header[i]));
  auto col = [&](const char* name) -> std::optional<std::size_t> {
    const auto it = std::ranges::find(header, name);
    return it == header.end() ? std::nullopt : std::optional(std::size_t(it - header.begin()));
  };
  const auto name = col("name"), x = col("x"), y = col("y"), z = col("z"), side = col("side"), axle_col = col("axle");
  if (!name || !x || !y || !z)
    throw InputError(fmt::format("{}:1: the header row must name the columns name, x, y, z (and optionally side, axle); "
                                 "got {}", f, fmt::join(header, ", ")));
  const std::vector<std::string> known = exchange_point_names();
  Exchange ex;
  ex.name = file.stem().string();
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r,;") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> c = cells(line, sep, f, n);
    if (c.size() != header.size())
      throw InputError(fmt::format("{}:{}: {} cells for {} columns", f, n, c.size(), header.size()));
    auto number = [&](std::size_t i, const char* what) {
      double v = 0;
      if (const std::string problem = read_number(c[i], v); !problem.empty())
        throw InputError(fmt::format("{}:{}: {} (mm): {}", f, n, what, number_error(c[i], problem)));
      return v;
    };
    const Vec3 p(number(*x, "x"), number(*y, "y"), number(*z, "z"));
    Axle a = axle;
    if (axle_col) {
      const std::string v = lower(c[*axle_col]);
      if (v == "front" || v == "f") a = Axle::Front;
      else if (v == "rear" || v == "r") a = Axle::Rear;
      else throw InputError(fmt::format("{}:{}: axle '{}': expected front or rear", f, n, c[*axle_col]));
    }
    // A Pitman arm's points are the axle's own (side `single`, or none given).
    const bool pitman = std::ranges::find(kPitmanPointNames, c[*name]) != kPitmanPointNames.end();
    std::string where = pitman ? "single" : "left";
    if (side) {
      const std::string v = lower(c[*side]);
      if (v == "right" || v == "r") where = "right";
      else if (v == "single" || v == "s") where = "single";
      else if (v != "left" && v != "l")
        throw InputError(fmt::format("{}:{}: side '{}': expected left, right or single", f, n, c[*side]));
    }
    if (pitman != (where == "single"))
      throw InputError(fmt::format("{}:{}: {}: side '{}': {}", f, n, c[*name], where,
                                   pitman ? "a Pitman arm's point is the axle's own: single"
                                          : fmt::format("single is for an axle's own points ({})", fmt::join(kPitmanPointNames, ", "))));
    if (!pitman && std::ranges::find(known, c[*name]) == known.end()) {
      ex.unknown.push_back(fmt::format("{}:{}: {}", f, n, c[*name]));
      continue;
    }
    auto& points = where == "single" ? ex.axle(a).single : where == "right" ? ex.axle(a).right : ex.axle(a).left;
    if (!points.emplace(c[*name], p).second)
      throw InputError(fmt::format("{}:{}: {} ({} axle, {}) is given twice", f, n, c[*name], axle_name(a), where));
  }
  return ex;
}

void write_point_table(const Exchange& ex, const std::filesystem::path& file) {
  std::vector<std::string> names = exchange_point_names();  // then the axle's own points
  names.insert(names.end(), kPitmanPointNames.begin(), kPitmanPointNames.end());
  write_atomically(file, [&](std::ostream& os) {
    os << "name,axle,side,x,y,z\n";
    for (Axle a : kAxles)
      for (const auto& [points, side] :
           {std::pair{&ex.axle(a).left, "left"}, {&ex.axle(a).right, "right"}, {&ex.axle(a).single, "single"}})
        for (const auto& [name, p] : *points)
          if (side == std::string_view("single") || std::ranges::find(names, name) != names.end())
            os << fmt::format("{},{},{},{},{},{}\n", name, axle_name(a), side, p.x(), p.y(), p.z());
  });
}

}  // namespace hardpoint::io
