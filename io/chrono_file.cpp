#include "io/chrono_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <span>

#include "io/atomic_file.hpp"
#include "io/json_file.hpp"
#include "io/model_file.hpp"
#include "base/input_text.hpp"
#include "base/numbers.hpp"
#include "io/table.hpp"

namespace hardpoint::io {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double kMm = 1000;  // Chrono's metres to mm

// The DoubleWishbone template's points (block, key) and their thesis names. In Chrono the
// spring's lower end is on the lower control arm; the model's coil-over end moves with the
// upright (docs/import.md).
struct Mapped {
  const char* block;
  const char* key;
  std::string_view point;
};
constexpr Mapped kDoubleWishbone[] = {
    {"Lower Control Arm", "Location Chassis Front", "CHAS_LowFor"},
    {"Lower Control Arm", "Location Chassis Back", "CHAS_LowAft"},
    {"Lower Control Arm", "Location Upright", "UPRI_LowPnt"},
    {"Upper Control Arm", "Location Chassis Front", "CHAS_UppFor"},
    {"Upper Control Arm", "Location Chassis Back", "CHAS_UppAft"},
    {"Upper Control Arm", "Location Upright", "UPRI_UppPnt"},
    {"Tierod", "Location Chassis", "CHAS_TiePnt"},
    {"Tierod", "Location Upright", "UPRI_TiePnt"},
    {"Spring", "Location Chassis", "CHAS_AttPnt"},
    {"Spring", "Location Arm", "NSMA_AttPnt"},
    {"Spindle", "COM", kWheelCentre},
};

// Chrono's MultiLink: an upper A-arm (two links meeting at the upright), a lateral and a
// trailing link, a tie rod, as a five-link. Its lateral and trailing links end in universal
// joints at the chassis and the spring's lower end sits on the trailing link (docs/import.md).
constexpr Mapped kMultiLink[] = {
    {"Upper Arm", "Location Chassis Front", "CHAS_UppFor"},
    {"Upper Arm", "Location Chassis Back", "CHAS_UppAft"},
    {"Upper Arm", "Location Upright", "UPRI_UppFor"},
    {"Upper Arm", "Location Upright", "UPRI_UppAft"},
    {"Trailing Link", "Location Chassis", "CHAS_LowFor"},
    {"Trailing Link", "Location Upright", "UPRI_LowFor"},
    {"Lateral", "Location Chassis", "CHAS_LowAft"},
    {"Lateral", "Location Upright", "UPRI_LowAft"},
    {"Tierod", "Location Chassis", "CHAS_TiePnt"},
    {"Tierod", "Location Upright", "UPRI_TiePnt"},
    {"Spring", "Location Chassis", "CHAS_AttPnt"},
    {"Spring", "Location Link", "NSMA_AttPnt"},
    {"Spindle", "COM", kWheelCentre},
};

struct Doc {
  fs::path file;
  json root;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", file.string(), what)); }
  const json& at(const json& obj, const std::string& key, const std::string& path) const {
    if (!obj.is_object() || !obj.contains(key)) fail(fmt::format("missing key \"{}\"", path.empty() ? key : path + "." + key));
    return obj.at(key);
  }
  double number(const json& obj, const std::string& key, const std::string& path) const {
    const json& v = at(obj, key, path);
    if (!v.is_number()) fail(fmt::format("\"{}\": expected a number, got {}", path.empty() ? key : path + "." + key, v.dump()));
    return checked(v.get<double>(), fmt::format("{}.{}", path, key));
  }
  double checked(double x, const std::string& path) const {
    if (const std::string problem = number_problem(x); !problem.empty()) fail(fmt::format("\"{}\": {}", path, problem));
    return x;
  }
  Vec3 vec3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      fail(fmt::format("\"{}\": expected [x, y, z] in metres, got {}", path, v.dump()));
    return {checked(v[0].get<double>(), path), checked(v[1].get<double>(), path), checked(v[2].get<double>(), path)};
  }
  std::string text(const json& obj, const std::string& key) const {
    const json& v = at(obj, key, "");
    if (!v.is_string()) fail(fmt::format("\"{}\": expected a string, got {}", key, v.dump()));
    return v.get<std::string>();
  }
};

Doc load(const fs::path& file) { return {file, read_json(file, kMaxInputBytes, "a Chrono vehicle JSON file")}; }

// Chrono names files relative to its data folder: the first ancestor of `from` holding `name`.
fs::path resolve(const fs::path& from, const std::string& name, const Doc& doc) {
  for (fs::path dir = fs::absolute(from).parent_path();; dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / name)) return dir / name;
    if (dir == dir.root_path()) break;
  }
  doc.fail(fmt::format("\"{}\" not found in the vehicle file's folder or any folder above it", name));
}

void read_suspension(const Doc& d, const Vec3& location, ExchangeAxle& axle, std::vector<std::string>& unknown,
                     std::vector<std::string>& notes) {
  const std::string tmpl = d.text(d.root, "Template");
  if (tmpl == "MacPhersonStrut")
    d.fail("Template \"MacPhersonStrut\": only \"DoubleWishbone\" and \"MultiLink\" are imported (a MacPherson axle "
           "is written as a model file: docs/model.md)");
  if (tmpl != "DoubleWishbone" && tmpl != "MultiLink")
    d.fail(fmt::format("Template \"{}\": only \"DoubleWishbone\" and \"MultiLink\" are imported", tmpl));
  const bool multilink = tmpl == "MultiLink";
  const std::span<const Mapped> mapped = multilink ? std::span<const Mapped>(kMultiLink) : kDoubleWishbone;
  if (multilink) {
    axle.type = SuspensionType::FiveLink;
    const std::string note = fmt::format(
        "{}: MultiLink as a five_link: the upper arm is two links meeting at UPRI_UppFor = UPRI_UppAft, the trailing "
        "link CHAS_LowFor-UPRI_LowFor, the lateral link CHAS_LowAft-UPRI_LowAft, each a two-force link (their "
        "universal joints' axes are not used); the spring's lower end (on Chrono's trailing link) moves with the upright",
        d.file.string());
    if (std::ranges::find(notes, note) == notes.end()) notes.push_back(note);
  }
  for (const Mapped& m : mapped)
    axle.left[std::string(m.point)] =
        kMm * (d.vec3(d.at(d.at(d.root, m.block, ""), m.key, m.block), fmt::format("{}.{}", m.block, m.key)) + location);
  // Every other location in the file has no counterpart: listed, not dropped silently.
  // Plain loops, not structured bindings: clang before 16 cannot capture those in a lambda.
  for (const auto& entry : d.root.items()) {
    const std::string& block = entry.key();
    if (!entry.value().is_object()) continue;
    for (const auto& item : entry.value().items()) {
      const std::string& key = item.key();
      const bool known = std::ranges::any_of(mapped, [&](const Mapped& m) { return block == m.block && key == m.key; });
      const std::string u = fmt::format("{}: {}.{}", d.file.string(), block, key);
      if (!known && key.starts_with("Location") && std::ranges::find(unknown, u) == unknown.end()) unknown.push_back(u);
    }
  }
  for (auto [key, field] : {std::pair{"Camber Angle (deg)", &ExchangeAxle::static_camber},
                            {"Toe Angle (deg)", &ExchangeAxle::static_toe}})
    if (d.root.contains(key)) axle.*field = d.number(d.root, key, "");
}

}  // namespace

Exchange read_chrono(const fs::path& file, std::optional<double> wheelbase) {
  const Doc d = load(file);
  Exchange ex;
  ex.name = d.root.contains("Name") ? d.text(d.root, "Name") : file.stem().string();
  const std::string type = d.text(d.root, "Type");
  if (type == "Suspension") {
    if (!wheelbase) d.fail("a suspension template describes one axle: give --wheelbase MM to use it for both, or import the vehicle file");
    read_suspension(d, Vec3::Zero(), ex.axle(Axle::Front), ex.unknown, ex.notes);
    read_suspension(d, Vec3(-*wheelbase / kMm, 0, 0), ex.axle(Axle::Rear), ex.unknown, ex.notes);
    return ex;
  }
  if (type != "Vehicle") d.fail(fmt::format("\"Type\": expected \"Vehicle\" or \"Suspension\", got \"{}\"", type));
  const json& axles = d.at(d.root, "Axles", "");
  if (!axles.is_array() || axles.size() != 2)
    d.fail("\"Axles\": hardpoint models two axles, front then rear");
  for (Axle a : kAxles) {
    const json& entry = axles[int(a)];
    const std::string path = fmt::format("Axles[{}]", int(a));
    const Doc s = load(resolve(file, d.text(entry, "Suspension Input File"), d));
    ExchangeAxle& axle = ex.axle(a);
    read_suspension(s, d.vec3(d.at(entry, "Suspension Location", path), path + ".Suspension Location"), axle, ex.unknown,
                    ex.notes);
    axle.rack = entry.contains("Steering Index");
    if (!*axle.rack) continue;
    // Rack travel per pinion revolution: the circumference of the pinion.
    const json& steering = d.at(d.root, "Steering Subsystems", "");
    const json& given = entry.at("Steering Index");
    if (!given.is_number_unsigned() || !steering.is_array() || given.get<std::size_t>() >= steering.size())
      d.fail(fmt::format("\"{}.Steering Index\": expected the index of one of the {} \"Steering Subsystems\", got {}", path,
                         steering.is_array() ? steering.size() : 0, given.dump()));
    const auto index = given.get<std::size_t>();
    const Doc st = load(resolve(file, d.text(steering[index], "Input File"), d));
    if (d.text(st.root, "Template") == "RackPinion")
      axle.c_factor = 2 * std::numbers::pi * kMm * st.number(st.at(st.root, "Pinion", ""), "Radius", "Pinion");
  }
  return ex;
}

TireSize read_chrono_tire(const fs::path& file) {
  const Doc d = load(file);
  const std::string tmpl = d.text(d.root, "Template");
  TireSize t;
  if (tmpl == "RigidTire") {
    t.diameter = 2 * kMm * d.number(d.root, "Radius", "");
    t.width = kMm * d.number(d.root, "Width", "");
  } else if (tmpl == "FialaTire") {
    const json& p = d.at(d.root, "Fiala Parameters", "");
    t.diameter = 2 * kMm * d.number(p, "Unloaded Radius", "Fiala Parameters");
    t.width = kMm * d.number(p, "Width", "Fiala Parameters");
  } else if (tmpl == "TMeasyTire") {
    const json& p = d.at(d.root, "Design", "");
    t.diameter = 2 * kMm * d.number(p, "Unloaded Radius [m]", "Design");
    t.width = kMm * d.number(p, "Width [m]", "Design");
    t.rim_diameter = 2 * kMm * d.number(p, "Rim Radius [m]", "Design");
  } else {
    d.fail(fmt::format("Template \"{}\": expected RigidTire, FialaTire or TMeasyTire (or give --tire-diameter)", tmpl));
  }
  if (!(t.diameter > 0 && t.width > 0)) d.fail("tyre radius and width must be positive");
  return t;
}

std::vector<fs::path> write_chrono(const Exchange& ex, const fs::path& vehicle) {
  auto sibling = [&](const std::string& suffix) {
    return vehicle.parent_path() / (vehicle.stem().string() + suffix + ".json");
  };
  std::vector<std::pair<fs::path, std::string>> files;  // written together: all or none
  const auto add = [&](const json& j, const fs::path& file) { files.emplace_back(file, j.dump(1) + "\n"); };
  json axles = json::array(), steering = json::array();
  for (Axle a : kAxles) {
    const ExchangeAxle& x = ex.axle(a);
    if (!x.right.empty())
      throw InputError(fmt::format("{} axle: Chrono's templates mirror the left side; this model gives the right side "
                                   "explicitly", axle_name(a)));
    const std::string name(axle_name(a));
    // The suspension frame sits at the wheel centres' x, as in Chrono's own vehicles.
    const Vec3 location(x.left.at(std::string(kWheelCentre)).x() / kMm, 0, 0);
    json s = {{"Name", fmt::format("{} {} (hardpoint export: geometry only)", ex.name, name)},
              {"Type", "Suspension"},
              {"Template", "DoubleWishbone"},
              {"Camber Angle (deg)", x.static_camber.value_or(0)},
              {"Toe Angle (deg)", x.static_toe.value_or(0)}};
    for (const Mapped& m : kDoubleWishbone) {
      const Vec3 p = x.left.at(std::string(m.point)) / kMm - location;
      s[m.block][m.key] = {p.x(), p.y(), p.z()};
    }
    const fs::path file = sibling("_" + name);
    add(s, file);
    json tire = {{"Name", fmt::format("{} {} tyre", ex.name, name)},
                 {"Type", "Tire"},
                 {"Template", "TMeasyTire"},
                 {"Design",
                  {{"Unloaded Radius [m]", x.tire_diameter.value_or(0) / 2 / kMm},
                   {"Width [m]", x.tire_width.value_or(0) / kMm},
                   {"Rim Radius [m]", x.rim_diameter.value_or(0) / 2 / kMm}}}};
    add(tire, sibling("_" + name + "_tire"));
    json entry = {{"Suspension Input File", file.filename().string()},
                  {"Suspension Location", {location.x(), location.y(), location.z()}}};
    if (x.rack.value_or(false)) {
      entry["Steering Index"] = steering.size();
      json rack = {{"Name", fmt::format("{} {} rack", ex.name, name)},
                   {"Type", "Steering"},
                   {"Template", "RackPinion"},
                   {"Pinion", {{"Radius", x.c_factor.value_or(0) / (2 * std::numbers::pi) / kMm}}}};
      const fs::path rack_file = sibling("_" + name + "_steering");
      add(rack, rack_file);
      steering.push_back({{"Input File", rack_file.filename().string()}});
    }
    axles.push_back(entry);
  }
  json v = {{"Name", ex.name}, {"Type", "Vehicle"}, {"Template", "Vehicle"}, {"Axles", axles}};
  if (!steering.empty()) v["Steering Subsystems"] = steering;
  add(v, vehicle);
  std::rotate(files.begin(), files.end() - 1, files.end());  // the vehicle file first
  write_files(files);
  std::vector<fs::path> written;
  for (const auto& f : files) written.push_back(f.first);
  return written;
}

}  // namespace hardpoint::io
