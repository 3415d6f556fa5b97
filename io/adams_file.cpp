#include "io/adams_file.hpp"

#include <fmt/format.h>

#include <sstream>

#include "io/atomic_file.hpp"
#include "io/model_file.hpp"
#include "base/input_text.hpp"
#include "base/numbers.hpp"

namespace hardpoint::io {
namespace {

namespace fs = std::filesystem;

// Adams/Car double-wishbone hardpoint names (without the hpl_/hpr_ prefix) and the model's.
// spring_lower is on the lower control arm in Adams' template; in the model it moves with the
// upright (docs/import.md).
constexpr std::pair<std::string_view, std::string_view> kNames[] = {
    {"lca_front", "CHAS_LowFor"},    {"lca_rear", "CHAS_LowAft"},     {"lca_outer", "UPRI_LowPnt"},
    {"uca_front", "CHAS_UppFor"},    {"uca_rear", "CHAS_UppAft"},     {"uca_outer", "UPRI_UppPnt"},
    {"tierod_inner", "CHAS_TiePnt"}, {"tierod_outer", "UPRI_TiePnt"}, {"spring_lower", "NSMA_AttPnt"},
    {"spring_upper", "CHAS_AttPnt"}, {"wheel_center", kWheelCentre},
};

// A model point without a name in Adams/Car's double-wishbone template (a strut, a rocker, a
// rod, a bar) goes by its thesis name in lower case (rock_rodpnt): hardpoint's own, for a
// template of the user's.
std::string own_name(std::string_view point) {
  std::string s(point);
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

using Names = std::pair<std::string_view, std::string_view>;
bool has_template_name(std::string_view point) {
  return std::ranges::find(kNames, point, &Names::second) != std::end(kNames);
}

// The model point an Adams hardpoint name stands for, if any.
std::optional<std::string> model_point(const std::string& adams) {
  if (const auto mapped = std::ranges::find(kNames, adams, &Names::first); mapped != std::end(kNames))
    return std::string(mapped->second);
  for (const std::string& name : exchange_point_names())
    if (own_name(name) == own_name(adams) && !has_template_name(name)) return name;
  return std::nullopt;
}

// Adams' default axes (X rearward, Y right, Z up) to ISO 8855 and back: a half turn about Z.
Vec3 iso(const Vec3& adams) { return {0.0 - adams.x(), 0.0 - adams.y(), adams.z()}; }

// One line of a TeimOrbit file split into words; quoted strings are one word, unquoted.
struct Line {
  int number;
  std::vector<std::string> words;
};

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    if (std::isspace(static_cast<unsigned char>(text[i])) || text[i] == '=') {
      ++i;
    } else if (text[i] == '\'') {
      const std::size_t end = text.find('\'', i + 1);
      if (end == std::string::npos) return {};  // caller reports the unbalanced quote
      std::string w = text.substr(i + 1, end - i - 1);
      while (!w.empty() && w.back() == ' ') w.pop_back();  // Adams pads names inside the quotes
      out.push_back(w);
      i = end + 1;
    } else {
      const std::size_t end = text.find_first_of(" \t='", i);
      out.push_back(text.substr(i, end - i));
      i = end == std::string::npos ? text.size() : end;
    }
  }
  return out;
}

// The blocks of a TeimOrbit file: "[NAME]" starts one; "$" lines are comments; a "{a b c}"
// line names the columns of the table rows that follow.
struct Block {
  std::string name;
  std::vector<std::string> columns;
  std::vector<Line> lines;  // "KEY = value" lines and table rows
};

struct TeimOrbit {
  std::string file;
  std::vector<Block> blocks;
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(fmt::format("{}:{}: {}", file, line, what));
  }
  const Block* block(std::string_view name) const {
    for (const auto& b : blocks)
      if (b.name == name) return &b;
    return nullptr;
  }
  // KEY = value in a block, as text.
  std::optional<std::string> value(const Block* b, std::string_view key) const {
    if (b)
      for (const auto& l : b->lines)
        if (l.words.size() == 2 && to_upper(l.words[0]) == key) return l.words[1];
    return std::nullopt;
  }
  double number(const Line& l, std::size_t i, const std::string& what) const {
    double v = 0;
    const std::string problem = i < l.words.size() ? read_number(l.words[i], v) : "missing";
    if (!problem.empty())
      fail(l.number, fmt::format("{}: {}", what, number_error(i < l.words.size() ? l.words[i] : "", problem)));
    return v;
  }
  static std::string to_upper(std::string s) {
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    return s;
  }
};

TeimOrbit read_teim_orbit(const fs::path& file) {
  std::istringstream in(read_input(file, kMaxInputBytes, "an Adams/Car subsystem file"));
  TeimOrbit t{file.string(), {}};
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '$' || text[first] == '!') continue;
    if (text[first] == '[') {
      const auto close = text.find(']', first);
      if (close == std::string::npos) t.fail(n, "a block title needs a closing ']'");
      const std::string name = TeimOrbit::to_upper(text.substr(first + 1, close - first - 1));
      if (t.block(name)) t.fail(n, fmt::format("[{}] is given twice", name));
      t.blocks.push_back({name, {}, {}});
      continue;
    }
    if (t.blocks.empty()) t.fail(n, "expected a [BLOCK] title before any data");
    Block& b = t.blocks.back();
    if (text[first] == '(') continue;  // a sub-block title, e.g. (COMMENTS)
    if (text[first] == '{') {
      const auto close = text.find('}', first);
      if (close == std::string::npos) t.fail(n, "a column header needs a closing '}'");
      b.columns = words(text.substr(first + 1, close - first - 1));
      for (auto& c : b.columns) c = TeimOrbit::to_upper(c);
      continue;
    }
    Line l{n, words(text)};
    if (l.words.empty()) t.fail(n, "unbalanced quote");
    if (b.columns.empty() && l.words.size() == 2)  // KEY = value: once per block
      for (const Line& before : b.lines)
        if (before.words.size() == 2 && TeimOrbit::to_upper(before.words[0]) == TeimOrbit::to_upper(l.words[0]))
          t.fail(n, fmt::format("[{}] {} is given twice (first on line {})", b.name, l.words[0], before.number));
    b.lines.push_back(std::move(l));
  }
  return t;
}

// The file's [UNITS]: mm per length unit and degrees per angle unit. Without the block (or a
// key of it) Adams' defaults, mm and degrees, are taken and said in `notes`.
struct Units {
  double mm = 1, deg = 1;
};

Units units(const TeimOrbit& t, std::vector<std::string>& notes) {
  const Block* block = t.block("UNITS");
  if (!block) notes.push_back(fmt::format("{}: no [UNITS] block: lengths taken as mm, angles as degrees", t.file));
  Units u;
  const auto unit = [&](std::string_view key, const char* fallback) {
    const std::optional<std::string> v = t.value(block, key);
    if (block && !v) notes.push_back(fmt::format("{}: [UNITS] gives no {}: {} assumed", t.file, key, fallback));
    return TeimOrbit::to_upper(v.value_or(fallback));
  };
  const std::string length = unit("LENGTH", "mm"), angle = unit("ANGLE", "deg");
  const auto find = [](const std::string& name, std::initializer_list<std::pair<const char*, double>> known) {
    for (auto [n, factor] : known)
      if (name == n) return std::optional(factor);
    return std::optional<double>();
  };
  const auto mm = find(length, {{"MM", 1.0}, {"MILLIMETER", 1.0}, {"CM", 10.0}, {"CENTIMETER", 10.0}, {"METER", 1000.0},
                                {"M", 1000.0}, {"KM", 1e6}, {"INCH", 25.4}, {"FOOT", 304.8}});
  if (!mm) throw InputError(fmt::format("{}: [UNITS] LENGTH = '{}': expected mm, cm, meter, km, inch or foot", t.file, length));
  const auto deg = find(angle, {{"DEG", 1.0}, {"DEGREE", 1.0}, {"DEGREES", 1.0}, {"RAD", 180 / kPi},
                                {"RADIAN", 180 / kPi}, {"RADIANS", 180 / kPi}});
  if (!deg) throw InputError(fmt::format("{}: [UNITS] ANGLE = '{}': expected deg or radian", t.file, angle));
  return {*mm, *deg};
}

std::size_t column(const TeimOrbit& t, const Block& b, std::string_view name, int line) {
  const auto it = std::ranges::find(b.columns, name);
  if (it == b.columns.end())
    t.fail(line, fmt::format("[{}] needs a column {} (columns: {})", b.name, name, fmt::join(b.columns, " ")));
  return std::size_t(it - b.columns.begin());
}

void read_subsystem(const TeimOrbit& t, ExchangeAxle& axle, std::vector<std::string>& unknown,
                    std::vector<std::string>& notes) {
  const Units u = units(t, notes);
  const double mm = u.mm;
  const Block* hp = t.block("HARDPOINT");
  if (!hp || hp->lines.empty()) throw InputError(fmt::format("{}: no [HARDPOINT] table", t.file));
  const int header = hp->lines.front().number - 1;
  const std::size_t name_col = column(t, *hp, "HARDPOINT_NAME", header);
  const auto sym = std::ranges::find(hp->columns, "SYMMETRY");
  const std::size_t xyz[3] = {column(t, *hp, "X_VALUE", header), column(t, *hp, "Y_VALUE", header),
                              column(t, *hp, "Z_VALUE", header)};
  for (const Line& l : hp->lines) {
    if (l.words.size() != hp->columns.size())
      t.fail(l.number, fmt::format("expected {} values ({}), got {}", hp->columns.size(), fmt::join(hp->columns, " "),
                                   l.words.size()));
    std::string name = l.words[name_col];
    // The side: the symmetry column, else the name's prefix (hpl_ left, hpr_ right, hps_ single).
    std::string side = sym != hp->columns.end() ? l.words[std::size_t(sym - hp->columns.begin())] : "";
    if (sym == hp->columns.end())
      for (auto [prefix, s] : {std::pair{"hpl_", "left/right"}, {"hpr_", "right"}, {"hps_", "single"}})
        if (name.starts_with(prefix)) name = name.substr(4), side = s;
    const Vec3 p = mm * iso({t.number(l, xyz[0], name + " x"), t.number(l, xyz[1], name + " y"),
                             t.number(l, xyz[2], name + " z")});
    // A Pitman arm's points are the axle's own: single.
    if (const auto pitman = std::ranges::find(kPitmanPointNames, own_name(name), own_name);
        side == "single" && pitman != kPitmanPointNames.end()) {
      if (!axle.single.emplace(std::string(*pitman), p).second) t.fail(l.number, fmt::format("{} (single) is given twice", name));
      continue;
    }
    const std::optional<std::string> mapped = model_point(name);
    if (!mapped || side == "single") {
      unknown.push_back(fmt::format("{}:{}: {} ({})", t.file, l.number, name, side.empty() ? "no side" : side));
      continue;
    }
    if (side != "left/right" && side != "left" && side != "right")
      t.fail(l.number, fmt::format("{}: symmetry '{}': expected left/right, left, right or single", name, side));
    auto& points = side == "right" ? axle.right : axle.left;
    if (!points.emplace(*mapped, p).second)
      t.fail(l.number, fmt::format("{} ({}) is given twice", name, side == "right" ? "right" : "left"));
  }
  // Camber and toe from the parameter table (deg; positive toe is toe-in, as in the model).
  if (const Block* par = t.block("PARAMETER"); par && !par->columns.empty()) {
    const int line = par->lines.empty() ? 0 : par->lines.front().number - 1;
    const std::size_t name_col_p = column(t, *par, "PARAMETER_NAME", line), value_col = column(t, *par, "VALUE", line);
    for (const Line& l : par->lines)
      for (auto [key, field] : {std::pair{"camber_angle", &ExchangeAxle::static_camber},
                                {"toe_angle", &ExchangeAxle::static_toe}})
        if (l.words.size() == par->columns.size() && l.words[name_col_p] == key) {
          if (axle.*field) t.fail(l.number, fmt::format("[PARAMETER] {} is given twice", key));
          axle.*field = t.number(l, value_col, key) * u.deg;
        }
  }
}

}  // namespace

Exchange read_adams(const std::vector<fs::path>& files) {
  if (files.empty() || files.size() > 2)
    throw InputError("Adams import: give one subsystem file per axle (front, then rear)");
  Exchange ex;
  std::array<bool, 2> seen{};
  for (std::size_t i = 0; i < files.size(); ++i) {
    const TeimOrbit t = read_teim_orbit(files[i]);
    const std::string role = TeimOrbit::to_upper(t.value(t.block("SUBSYSTEM_HEADER"), "MINOR_ROLE").value_or(""));
    const Axle a = role == "FRONT" ? Axle::Front : role == "REAR" ? Axle::Rear : Axle(i);
    if (seen[int(a)]) throw InputError(fmt::format("{}: a second {} suspension", t.file, axle_name(a)));
    seen[int(a)] = true;
    read_subsystem(t, ex.axle(a), ex.unknown, ex.notes);
    if (ex.name.empty()) ex.name = files[i].stem().string();
  }
  return ex;
}

std::vector<fs::path> write_adams(const Exchange& ex, const fs::path& file, std::vector<std::string>& notes) {
  std::vector<std::pair<fs::path, std::string>> files;  // written together: both or none
  for (Axle a : kAxles) {
    const ExchangeAxle& x = ex.axle(a);
    const bool macpherson = x.layout && x.layout->type == SuspensionType::MacPherson;
    // Every point by the template's name, in its order, then the others by their own (said).
    std::vector<std::pair<std::string, std::string>> names;  // model point, Adams name
    for (auto [adams, point] : kNames)
      if (x.left.count(std::string(point))) names.emplace_back(point, adams);
    std::vector<std::string> own;
    for (const auto* points : {&x.left, &x.single})
      for (const auto& kv : *points)
        if (!has_template_name(kv.first)) {
          names.emplace_back(kv.first, own_name(kv.first));
          own.push_back(own_name(kv.first));
        }
    if (!own.empty())
      notes.push_back(fmt::format("{} axle: {} have no hardpoint in Adams/Car's {} template: written by hardpoint's own "
                                  "names, for a template of your own",
                                  axle_name(a), fmt::join(own, ", "), macpherson ? "MacPherson" : "double-wishbone"));
    const fs::path out = file.parent_path() / fmt::format("{}_{}.sub", file.stem().string(), axle_name(a));
    std::ostringstream os;
    {
      auto title = [&](std::string_view name) {
        os << fmt::format("${:->79}\n[{}]\n", name, name);
      };
      title("MDI_HEADER");
      os << " FILE_TYPE  =  'sub'\n FILE_VERSION  =  4.0\n FILE_FORMAT  =  'ASCII'\n(COMMENTS)\n{comment_string}\n"
         << fmt::format("'{} {} suspension, written by hardpoint'\n", ex.name, axle_name(a));
      title("SUBSYSTEM_HEADER");
      os << fmt::format(" TEMPLATE_NAME  =  '<shared>/templates.tbl/{}.tpl'\n MAJOR_ROLE  =  'suspension'\n",
                        macpherson ? "_macpherson" : "_double_wishbone")
         << fmt::format(" MINOR_ROLE  =  '{}'\n", axle_name(a));
      title("UNITS");
      os << " LENGTH  =  'mm'\n ANGLE  =  'deg'\n FORCE  =  'newton'\n MASS  =  'kg'\n TIME  =  'sec'\n";
      title("HARDPOINT");
      os << "{hardpoint_name  symmetry  x_value  y_value  z_value}\n";
      for (const auto& [sides, side] :
           {std::pair{&x.left, x.right.empty() ? "left/right" : "left"}, {&x.right, "right"}, {&x.single, "single"}})
        for (const auto& [point, adams] : names)
          if (const auto it = sides->find(point); it != sides->end()) {
            const Vec3 p = iso(it->second);  // its own inverse
            os << fmt::format("'{}'  '{}'  {}  {}  {}\n", adams, side, p.x(), p.y(), p.z());
          }
      title("PARAMETER");
      os << "{parameter_name  symmetry  type  value}\n"
         << fmt::format("'camber_angle'  'left/right'  'real'  {}\n", x.static_camber.value_or(0))
         << fmt::format("'toe_angle'  'left/right'  'real'  {}\n", x.static_toe.value_or(0));
    }
    files.emplace_back(out, os.str());
  }
  write_files(files);
  return {files[0].first, files[1].first};
}

}  // namespace hardpoint::io
