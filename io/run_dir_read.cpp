#include "io/run_dir.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <charconv>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/input_text.hpp"
#include "io/json_file.hpp"

namespace hardpoint::io {
namespace {

using nlohmann::json;

// A population of a million individuals writes tables of a few hundred MiB.
constexpr std::size_t kMaxRunFileBytes = std::size_t(1) << 30;

InputError error(std::string_view where, std::string_view what) {
  return InputError(fmt::format("{}: {}", where, what));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// A comma-separated file with a header row; fields are not quoted.
class CsvTable {
 public:
  static CsvTable read(const std::filesystem::path& file);

  size_t rows() const { return cells_.size(); }
  bool has(std::string_view column) const { return std::ranges::find(columns_, column) != columns_.end(); }
  size_t column(std::string_view name) const;
  const std::string& text(size_t row, size_t column) const { return cells_[row][column]; }
  double number(size_t row, size_t column) const;
  std::vector<double> numbers(std::string_view column) const;
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::string file_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> cells_;
};

CsvTable CsvTable::read(const std::filesystem::path& file) {
  std::istringstream in(read_input(file, kMaxRunFileBytes, "a run directory's table"));
  CsvTable t;
  t.file_ = file.string();
  std::string line;
  if (!std::getline(in, line)) throw error(t.file_, "empty, expected a header row");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.columns_ = split(line);
  for (size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = split(line);
    if (cells.size() != t.columns_.size())
      throw error(t.file_, fmt::format("line {} has {} fields, the header has {}", number, cells.size(), t.columns_.size()));
    t.cells_.push_back(std::move(cells));
  }
  return t;
}

size_t CsvTable::column(std::string_view name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) throw error(file_, fmt::format("no column \"{}\" in the header", name));
  return static_cast<size_t>(it - columns_.begin());
}

double CsvTable::number(size_t row, size_t column) const {
  const std::string& s = cells_[row][column];
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    throw error(file_, fmt::format("data row {}, column \"{}\": expected a number, got \"{}\"", row + 1,
                                   columns_[column], s));
  return v;
}

std::vector<double> CsvTable::numbers(std::string_view name) const {
  const size_t c = column(name);
  std::vector<double> out;
  for (size_t r = 0; r < rows(); ++r) out.push_back(number(r, c));
  return out;
}

// A key of a JSON object (converted to T by get); where names the object for the message.
const json& member(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw error(where, fmt::format("missing \"{}\"", key));
  return j[key];
}

// What was found, for a message: the value as JSON, cut short.
std::string brief(const json& v) {
  const std::string text = v.dump();
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}

// `expected` says what a compound T should be; a scalar's is known.
template <class T>
T get(const json& j, const char* key, const std::string& where, const char* expected = nullptr) {
  const json& value = member(j, key, where);
  if (const std::optional<T> v = json_as<T>(value)) return *v;
  if (!expected)
    expected = std::is_same_v<T, bool>          ? "true or false"
               : std::is_unsigned_v<T>          ? "a whole number >= 0"
               : std::is_integral_v<T>          ? "a whole number"
               : std::is_floating_point_v<T>    ? "a number"
               : std::is_same_v<T, std::string> ? "a string"
                                                : "another type";
  throw error(where, fmt::format("\"{}\": expected {}, got {}", key, expected, brief(value)));
}

json read_json(const std::filesystem::path& file) {
  return io::read_json(file, kMaxRunFileBytes, "a run directory's JSON file");
}

Summary read_summary(const std::filesystem::path& file) {
  const json j = read_json(file);
  const std::string w = file.string();
  Summary s;
  s.study = get<std::string>(j, "study", w);
  s.seed = get<std::uint64_t>(j, "seed", w);
  s.threads = get<std::size_t>(j, "threads", w);
  if (j.contains("ranks")) s.ranks = static_cast<long long>(get<std::size_t>(j, "ranks", w));
  s.population = get<std::size_t>(j, "population", w);
  s.generations = get<std::size_t>(j, "generations", w);
  s.evaluations = get<std::size_t>(j, "evaluations", w);
  s.failed_evaluations = get<std::size_t>(j, "failed_evaluations", w);
  s.evaluations_per_second = get<double>(j, "evaluations_per_second", w);
  s.wall_seconds = get<double>(j, "wall_seconds", w);
  s.convergence_generation = get<std::size_t>(j, "convergence_generation", w);
  s.best_overall_fitness = get<double>(j, "best_overall_fitness", w);
  s.baseline_overall_fitness = get<double>(j, "baseline_overall_fitness", w);
  s.complete = get<bool>(j, "complete", w);
  s.stop_reason = get<std::string>(j, "stop_reason", w);
  s.hardpoint_version = get<std::string>(j, "hardpoint_version", w);
  if (j.contains("normalization") && !j["normalization"].is_null()) {  // absent before normalization existed
    const json& n = j["normalization"];
    s.normalize = get<std::string>(n, "mode", w + " normalization");
    const json& factors = member(n, "factors", w + " normalization");
    if (!factors.is_object()) throw error(w + " normalization", "\"factors\" must be an object");
    for (const auto& [name, factor] : factors.items())
      s.normalization.emplace_back(name, get<double>(factors, name.c_str(), w + " normalization.factors"));
  }
  if (j.contains("rows")) s.rows = get<std::map<std::string, long long>>(j, "rows", w, "an object of row counts");
  if (j.contains("overall")) s.overall = get<std::string>(member(j, "overall", w), "kind", w + " overall");
  if (j.contains("best_generation") && !j["best_generation"].is_null())
    s.best_generation = static_cast<long long>(get<std::size_t>(j, "best_generation", w));
  return s;
}

Convergence read_convergence(const std::filesystem::path& file) {
  const CsvTable t = CsvTable::read(file);
  return {t.numbers("generation"), t.numbers("failed_evaluations"), t.numbers("best"), t.numbers("mean"),
          t.numbers("selection_pressure"), t.numbers(t.has("best_ever") ? "best_ever" : "best")};
}

Islands read_islands(const std::filesystem::path& dir) {
  Islands out;
  if (!std::filesystem::exists(dir / "islands.csv")) return out;
  const std::filesystem::path summary = dir / "summary.json";
  const json j = read_json(summary);
  const std::string w = summary.string() + " islands";
  const json& i = member(j, "islands", summary.string());
  out.present = true;
  out.count = get<long long>(i, "count", w);
  out.migration_interval = get<long long>(i, "migration_interval", w);
  out.migrants = get<long long>(i, "migrants", w);
  out.topology = get<std::string>(i, "topology", w);
  if (out.count < 2 || out.count > 100000) throw error(w, fmt::format("\"count\": expected 2 to 100000, got {}", out.count));
  out.generation.resize(std::size_t(out.count));
  out.best.resize(std::size_t(out.count));
  const CsvTable t = CsvTable::read(dir / "islands.csv");
  const auto island = t.numbers("island"), generation = t.numbers("generation"), best = t.numbers("best");
  for (std::size_t r = 0; r < island.size(); ++r) {
    if (!(island[r] >= 0 && island[r] < double(out.count) && island[r] == std::floor(island[r])))
      throw error((dir / "islands.csv").string(),
                  fmt::format("data row {}: island {} is not one of the {} islands", r + 1, island[r], out.count));
    out.generation[std::size_t(island[r])].push_back(generation[r]);
    out.best[std::size_t(island[r])].push_back(best[r]);
  }
  const CsvTable m = CsvTable::read(dir / "migrations.csv");
  const auto g = m.numbers("generation"), from = m.numbers("from"), to = m.numbers("to"), sent = m.numbers("sent"),
             accepted = m.numbers("accepted"), best_sent = m.numbers("best_sent");
  for (std::size_t r = 0; r < g.size(); ++r) out.migrations.push_back({g[r], from[r], to[r], sent[r], accepted[r], best_sent[r]});
  return out;
}

Polish read_polish(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "summary.json";
  const json j = read_json(file);
  Polish p;
  if (!j.contains("polish") || j["polish"].is_null()) return p;
  const std::string w = file.string() + " polish";
  const json& s = j["polish"];
  p.present = true;
  p.evaluations = get<std::size_t>(s, "evaluations", w);
  p.failed_evaluations = get<std::size_t>(s, "failed_evaluations", w);
  p.ga_best_overall_fitness = get<double>(s, "ga_best_overall_fitness", w);
  p.best_overall_fitness = get<double>(s, "best_overall_fitness", w);
  p.wall_seconds = get<double>(s, "wall_seconds", w);
  p.starts = static_cast<long long>(member(s, "starts", w).size());
  const CsvTable t = CsvTable::read(dir / "polish.csv");
  p.best = t.numbers("best");
  for (std::size_t i = 0; i < p.best.size(); ++i) p.evaluation.push_back(double(i + 1));
  return p;
}

Infeasible read_infeasible(const std::filesystem::path& file) {
  const json j = read_json(file);
  Infeasible out;
  if (!j.contains("infeasible")) return out;
  const std::string w = file.string() + " infeasible";
  const json& f = j["infeasible"];
  out.present = true;
  out.total = get<std::size_t>(f, "total", w);
  for (const json& r : member(f, "reasons", w))
    out.reasons.push_back({get<std::string>(r, "kind", w), get<std::string>(r, "evaluation", w),
                           r.contains("step") ? get<std::string>(r, "step", w) : "",  // absent before steps were logged
                           get<std::string>(r, "corner", w), get<std::string>(r, "status", w),
                           static_cast<long long>(get<std::size_t>(r, "count", w))});
  return out;
}

Sensitivity read_sensitivity(const std::filesystem::path& file, const std::vector<Objective>& objectives) {
  Sensitivity s;
  if (!std::filesystem::exists(file)) return s;
  const CsvTable t = CsvTable::read(file);
  s.present = true;
  const size_t coordinate = t.column("coordinate"), difference = t.column("difference");
  std::vector<std::vector<double>> columns;
  for (const auto& o : objectives) {
    s.objectives.push_back(o.name);
    columns.push_back(t.numbers("f_" + o.name));
  }
  s.overall = t.numbers("overall");
  const std::vector<double> step = t.numbers("step_mm");
  s.step = step.empty() ? 0 : step.front();
  for (size_t r = 0; r < t.rows(); ++r) {
    s.coordinates.push_back(t.text(r, coordinate));
    s.difference.push_back(t.text(r, difference));
    std::vector<double> row;
    for (const auto& c : columns) row.push_back(c[r]);
    s.values.push_back(std::move(row));
  }
  return s;
}

Curve read_curve(const std::filesystem::path& file, const std::string& input) {
  const CsvTable t = CsvTable::read(file);
  return {input, t.numbers(input), t.numbers("baseline"), t.numbers("best"), t.numbers("target"), t.numbers("weight")};
}

std::vector<Objective> read_objectives(const std::filesystem::path& dir) {
  const CsvTable t = CsvTable::read(dir / "objectives.csv");
  std::vector<Objective> out;
  for (size_t r = 0; r < t.rows(); ++r) {
    auto text = [&](const char* c) { return t.text(r, t.column(c)); };
    auto number = [&](const char* c) { return t.number(r, t.column(c)); };
    Objective o{text("objective"), text("motion"), text("channel"), text("input"), text("unit"),
                number("scaling"), number("baseline_fitness"), number("baseline_share"), number("best_fitness"),
                number("best_share"), {}, {}, {}};
    for (auto [name, column, kind] : {std::tuple{&o.channel, &o.channel_column, Column::Kind::Channel},
                                      {&o.input, &o.input_column, Column::Kind::Input}}) {
      const std::optional<Column> c = find_column(*name);
      if (!c || c->kind != kind)
        throw error((dir / "objectives.csv").string(), fmt::format("line {}: '{}' is not {}", r + 2, *name,
                                                       kind == Column::Kind::Input ? "a sweep's input" : "a channel"));
      *column = *c;
    }
    o.curve = read_curve(dir / "curves" / curve_file_name(o.name), o.input);
    out.push_back(std::move(o));
  }
  return out;
}

std::vector<PickupPoint> read_points(const std::filesystem::path& file) {
  const CsvTable t = CsvTable::read(file);
  auto vec = [&](size_t r, const std::string& prefix) {
    return Point3{t.number(r, t.column(prefix + "_x")), t.number(r, t.column(prefix + "_y")),
                t.number(r, t.column(prefix + "_z"))};
  };
  std::vector<PickupPoint> out;
  for (size_t r = 0; r < t.rows(); ++r)
    out.push_back({t.text(r, t.column("point")), t.text(r, t.column("axle")), vec(r, "baseline"), vec(r, "best"),
                   vec(r, "delta"), t.number(r, t.column("distance"))});
  return out;
}

Individuals read_individuals(const std::filesystem::path& file, const std::vector<Objective>& objectives) {
  const CsvTable t = CsvTable::read(file);
  Individuals out;
  for (double r : t.numbers("rank")) out.rank.push_back(static_cast<long long>(r));
  for (double f : t.numbers("feasible")) out.feasible.push_back(f != 0);
  for (const auto& o : objectives) out.fitness[o.name] = t.numbers("f_" + o.name);
  out.overall = t.numbers("overall_fitness");
  // The coordinates lie between overall_fitness and the first f_ column.
  const auto& columns = t.columns();
  for (std::size_t c = t.column("overall_fitness") + 1; c < columns.size() && !columns[c].starts_with("f_"); ++c)
    out.coordinate_names.push_back(columns[c]);
  out.coordinates.resize(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r)
    for (const auto& name : out.coordinate_names) out.coordinates[r].push_back(t.number(r, t.column(name)));
  return out;
}

Point3 vec3(const json& j, const char* key, const std::string& where) {
  const json& v = member(j, key, where);
  if (v.is_array() && v.size() == 3 && std::ranges::all_of(v, [](const json& x) { return x.is_number(); }))
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  throw error(where, fmt::format("\"{}\": expected [x, y, z], got {}", key, brief(v)));
}

void read_geometry(const std::filesystem::path& file, RunDir& run) {
  const json j = read_json(file);
  const std::string w = file.string();
  const auto links = get<std::vector<std::pair<std::string, std::string>>>(j, "links", w, "a list of [from, to] point keys");
  // Each point key's corner; older run directories have none, and their keys end in it.
  std::map<std::string, std::string> corners;
  if (j.contains("corners"))
    corners = get<std::map<std::string, std::string>>(j, "corners", w, "an object of point key: corner");
  std::vector<Element> elements;  // optional: older run directories draw them as links
  if (j.contains("elements")) {
    const json& list = j.at("elements");
    if (!list.is_array()) throw error(w, "\"elements\" must be an array");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = fmt::format("{} elements[{}]", w, i);
      const auto kind = std::ranges::find(kElementKinds, get<std::string>(list[i], "kind", where));
      if (kind == kElementKinds.end())
        throw error(where, fmt::format("\"kind\" must be one of {}", fmt::join(kElementKinds, ", ")));
      elements.push_back({Element::Kind(kind - kElementKinds.begin()), get<std::string>(list[i], "from", where),
                          get<std::string>(list[i], "to", where)});
    }
  }
  const json& designs = member(j, "designs", w);
  if (!designs.is_array()) throw error(w, "\"designs\" must be an array");
  for (size_t d = 0; d < designs.size(); ++d) {
    const std::string where = fmt::format("{} designs[{}]", w, d);
    Geometry g;
    g.label = get<std::string>(designs[d], "label", where);
    const json& points = member(designs[d], "points", where);
    if (!points.is_object()) throw error(where, fmt::format("\"points\": expected an object of [x, y, z], got {}", brief(points)));
    for (const auto& [key, p] : points.items()) g.points[key] = vec3(points, key.c_str(), where + " points");
    g.corners = corners;
    if (!j.contains("corners"))
      for (const auto& [key, p] : g.points)
        for (Corner c : kCorners)
          if (key.ends_with(fmt::format("_{}", corner_name(c)))) g.corners[key] = corner_name(c);
    g.links = links;
    g.elements = elements;
    for (const auto& [corner, wheel] : member(designs[d], "wheels", where).items()) {
      const std::string at = where + " wheels." + corner;
      Wheel& w = g.wheels[corner] = Wheel{vec3(wheel, "centre", at), vec3(wheel, "axis", at),
                                          get<double>(wheel, "diameter", at), get<double>(wheel, "width", at)};
      // Older run directories name no carrier: its points are the upright's, UPRI_*.
      if (wheel.contains("carrier"))
        w.carrier = get<std::vector<std::string>>(wheel, "carrier", at, "a list of point keys");
      else
        for (const auto& [key, p] : g.points)
          if (key.starts_with("UPRI_") && g.corners[key] == corner) w.carrier.push_back(key);
    }
    run.designs.push_back(std::move(g));
  }
  if (j.contains("sweeps")) {
    const json& sweeps = j.at("sweeps");
    if (!sweeps.is_array()) throw error(w, "\"sweeps\" must be an array");
    for (size_t i = 0; i < sweeps.size(); ++i) {
      const std::string where = fmt::format("{} sweeps[{}]", w, i);
      SweepPositions s{get<std::string>(sweeps[i], "name", where), {},
                       get<std::vector<std::vector<std::vector<double>>>>(sweeps[i], "designs", where,
                                                                           "per design, a list of rows of numbers")};
      for (const std::string& name : get<std::vector<std::string>>(sweeps[i], "columns", where, "a list of column names")) {
        const std::optional<Column> c = find_column(name);
        if (!c || (s.columns.empty() ? c->kind != Column::Kind::Input : c->kind != Column::Kind::Position))
          throw error(where, fmt::format("column \"{}\" is not {}", name,
                                         s.columns.empty() ? "a sweep's input (heave_mm, roll_deg, pitch_deg, steer_deg)"
                                                           : "a position (<POINT>_<corner>_x|y|z)"));
        s.columns.push_back(*c);
      }
      if (s.columns.empty()) throw error(where, "\"columns\" is empty: the input column comes first");
      for (size_t d = 0; d < s.designs.size(); ++d)
        for (const auto& row : s.designs[d])
          if (row.size() != s.columns.size())
            throw error(where, fmt::format("designs[{}]: a row has {} values for {} columns", d, row.size(), s.columns.size()));
      run.sweeps.push_back(std::move(s));
    }
  }
  const json& regions = member(j, "regions", w);
  if (!regions.is_array()) throw error(w, "\"regions\" must be an array");
  for (size_t i = 0; i < regions.size(); ++i) {
    const json& r = regions[i];
    const std::string where = fmt::format("{} regions[{}]", w, i);
    Region region{get<std::string>(r, "point", where), get<std::string>(r, "axle", where),
                  get<std::string>(r, "corner", where), Region::Shape::box};
    const auto type = get<std::string>(r, "type", where);
    if (type == "box") {
      region.min = vec3(r, "min", where);
      region.max = vec3(r, "max", where);
    } else if (type == "sphere") {
      region.shape = Region::Shape::sphere;
      region.centre = vec3(r, "centre", where);
      region.radius = get<double>(r, "radius", where);
    } else if (type == "cylinder") {
      region.shape = Region::Shape::cylinder;
      const auto ends = get<std::vector<std::vector<double>>>(r, "ends", where, "two points [[x, y, z], [x, y, z]]");
      if (ends.size() != 2 || ends[0].size() != 3 || ends[1].size() != 3)
        throw error(where, "\"ends\" must be two points [[x, y, z], [x, y, z]]");
      for (std::size_t e = 0; e < 2; ++e) region.ends[e] = {ends[e][0], ends[e][1], ends[e][2]};
      region.radius = get<double>(r, "radius", where);
    } else if (type == "ellipsoid") {
      region.shape = Region::Shape::ellipsoid;
      region.centre = vec3(r, "centre", where);
      region.semi_axes = vec3(r, "semi_axes", where);
    } else {
      throw error(where, fmt::format("\"type\" is \"{}\", expected \"box\", \"sphere\", \"cylinder\" or \"ellipsoid\"", type));
    }
    region.exclusion = r.contains("exclude") && get<bool>(r, "exclude", where);
    run.regions.push_back(region);
  }
}

// A table cut at a line boundary reads as a whole one: its row count, kept in summary.json,
// tells them apart (and a table written by another run).
void check_rows(const std::filesystem::path& dir, const RunDir& run) {
  if (run.summary.rows.empty()) return;
  std::map<std::string, std::size_t> read{{"convergence.csv", run.convergence.generation.size()},
                                          {"population.csv", run.population.rank.size()},
                                          {"pareto.csv", run.pareto.rank.size()},
                                          {"objectives.csv", run.objectives.size()},
                                          {"points.csv", run.points.size()}};
  if (run.polish.present) read["polish.csv"] = run.polish.best.size();
  if (run.islands.present) {
    std::size_t rows = 0;
    for (const auto& g : run.islands.generation) rows += g.size();
    read["islands.csv"] = rows;
    read["migrations.csv"] = run.islands.migrations.size();
  }
  for (const Objective& o : run.objectives) read["curves/" + curve_file_name(o.name)] = o.curve.x.size();
  // Counted only by the runs that write them (older run directories have no count).
  std::map<std::string, std::size_t> later;
  if (run.sensitivity.present) later["sensitivity.csv"] = run.sensitivity.coordinates.size();
  if (std::filesystem::exists(dir / "archive.csv")) later["archive.csv"] = run.archive.rank.size();
  if (std::filesystem::exists(dir / "infeasible.csv"))
    later["infeasible.csv"] = CsvTable::read(dir / "infeasible.csv").rows();
  for (const auto& [name, rows] : later)
    if (run.summary.rows.contains(name)) read[name] = rows;
  for (const auto& [name, rows] : read) {
    const auto it = run.summary.rows.find(name);
    if (it == run.summary.rows.end())
      throw error((dir / "summary.json").string(), fmt::format("\"rows\" has no count for {}", name));
    if (std::size_t(it->second) != rows)
      throw error((dir / name).string(), fmt::format("{} data rows, but summary.json says {}: the file is incomplete "
                                                      "or from another run",
                                                      rows, it->second));
  }
}

}  // namespace

std::vector<study::FailureCounts> read_failures(const std::filesystem::path& dir, const study::Study& study,
                                                std::size_t generations) {
  using study::FailureReason;
  const std::filesystem::path file = dir / "infeasible.csv";
  const CsvTable t = CsvTable::read(file);
  std::vector<study::FailureCounts> out(generations);
  // A field that must be one of `names`: its index.
  const auto one_of = [&](size_t row, const char* column, const auto& names) -> std::size_t {
    const std::string& v = t.text(row, t.column(column));
    for (std::size_t i = 0; i < std::size(names); ++i)
      if (names[i] == v) return i;
    throw error(file.string(), fmt::format("data row {}, column \"{}\": \"{}\" is not one of {}", row + 1, column, v,
                                           fmt::join(names, ", ")));
  };
  std::vector<std::string> evaluations;
  for (const auto& e : study.evaluations) evaluations.push_back(e.name);
  const std::array<std::string_view, 4> kinds{"model", "sweep", "non_finite", "instant_axis"};
  const std::array<std::string_view, 4> corners{"fl", "fr", "rl", "rr"};
  const std::array<std::string_view, 5> statuses{"converged", "not_converged", "singular", "branch_jump", "unreachable"};
  for (size_t r = 0; r < t.rows(); ++r) {
    const double g = t.number(r, t.column("generation")), n = t.number(r, t.column("count"));
    if (g < 0 || n < 0 || g != std::floor(g) || n != std::floor(n))
      throw error(file.string(), fmt::format("data row {}: generation and count must be whole numbers >= 0", r + 1));
    if (g >= double(generations)) continue;  // after the checkpoint: those generations run again
    FailureReason reason{FailureReason::Kind(one_of(r, "kind", kinds))};
    if (reason.kind == FailureReason::Kind::InstantAxis || reason.kind == FailureReason::Kind::Sweep) {
      reason.evaluation = one_of(r, "evaluation", evaluations);
      // No step column (written before steps were logged), or an empty field: the step is unknown.
      const std::string step = t.has("step") ? t.text(r, t.column("step")) : "";
      if (!step.empty()) {
        const SweepSpec& sweep = study.evaluations[reason.evaluation].sweep;
        reason.step = study::step_index(sweep, step);
        if (!reason.step)
          throw error(file.string(),
                      fmt::format("data row {}, column \"step\": \"{}\" is not a step of evaluation {} ({} to {})", r + 1,
                                  step, evaluations[reason.evaluation], motion_step_name(sweep.swept, sweep.from),
                                  motion_step_name(sweep.swept, sweep.value(sweep.count() - 1))));
      }
    }
    if (reason.kind == FailureReason::Kind::Sweep) {
      reason.corner = Corner(one_of(r, "corner", corners));
      reason.status = SolveStatus(one_of(r, "status", statuses));
    }
    out[static_cast<std::size_t>(g)][reason] += static_cast<std::size_t>(n);
  }
  return out;
}

RunDir read_run_dir(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir)) throw IoError(dir.string() + ": no such directory");
  if (!std::filesystem::is_directory(dir)) throw error(dir.string(), "not a directory; expected a run directory");
  if (!std::filesystem::exists(dir / "summary.json"))
    throw IoError(fmt::format("{}: no such file; is {} a run directory (hardpoint optimize --out DIR writes one)?",
                              (dir / "summary.json").string(), dir.string()));
  RunDir run;
  run.summary = read_summary(dir / "summary.json");
  run.convergence = read_convergence(dir / "convergence.csv");
  run.islands = read_islands(dir);
  run.polish = read_polish(dir);
  run.infeasible = read_infeasible(dir / "summary.json");
  run.objectives = read_objectives(dir);
  run.sensitivity = read_sensitivity(dir / "sensitivity.csv", run.objectives);
  run.points = read_points(dir / "points.csv");
  run.population = read_individuals(dir / "population.csv", run.objectives);
  run.pareto = read_individuals(dir / "pareto.csv", run.objectives);
  if (std::filesystem::exists(dir / "archive.csv")) run.archive = read_individuals(dir / "archive.csv", run.objectives);
  read_geometry(dir / "geometry.json", run);
  check_rows(dir, run);
  return run;
}

}  // namespace hardpoint::io
