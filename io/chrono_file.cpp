#include "io/chrono_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ranges>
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
// Two points of the model one key of a template writes must be this close (mm).
constexpr double kSamePoint = 1e-9;

// A template's points (block, key) and their thesis names. In Chrono's DoubleWishbone the
// spring's lower end is on the lower control arm; the model's coil-over end moves with the
// upright (docs/import.md). A MacPhersonStrut's strut slides along its spring's axis, from
// the upright's end to the chassis's.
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
constexpr Mapped kMacPhersonStrut[] = {
    {"Control Arm", "Location Chassis Front", "CHAS_LowFor"},
    {"Control Arm", "Location Chassis Back", "CHAS_LowAft"},
    {"Control Arm", "Location Upright", "UPRI_LowPnt"},
    {"Tierod", "Location Chassis", "CHAS_TiePnt"},
    {"Tierod", "Location Upright", "UPRI_TiePnt"},
    {"Spring", "Location Chassis", "CHAS_StrPnt"},
    {"Spring", "Location Upright", "UPRI_StrPnt"},
    {"Spindle", "COM", kWheelCentre},
};

// Chrono's MultiLink: an upper A-arm (two links meeting at the upright), a lateral and a
// trailing link, a tie rod, as a five-link (kMultiLinkNote says what differs).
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
constexpr std::string_view kMultiLinkNote =
    "MultiLink as a five_link: the upper arm is two links meeting at UPRI_UppFor = UPRI_UppAft, the trailing link "
    "CHAS_LowFor-UPRI_LowFor, the lateral link CHAS_LowAft-UPRI_LowAft, each a two-force link (their universal "
    "joints' axes are not used); the spring's lower end (on Chrono's trailing link) moves with the upright, as would "
    "an anti-roll bar's drop link";

// Chrono's SemiTrailingArm: the arm turns about the line through its two chassis pivots, the
// outer one ahead of the inner one (in Chrono's generic arm and in the usual car); the arm's
// point at the spindle is not a hardpoint (the wheel centre is the spindle's).
constexpr Mapped kSemiTrailingArm[] = {
    {"Trailing Arm", "Location Chassis Outer", "CHAS_ArmFor"},
    {"Trailing Arm", "Location Chassis Inner", "CHAS_ArmAft"},
    {"Spring", "Location Chassis", "CHAS_AttPnt"},
    {"Spring", "Location Arm", "NSMA_AttPnt"},
    {"Spindle", "COM", kWheelCentre},
};

// The templates imported, their type, the body Chrono hangs an anti-roll bar's drop link on
// (ChSuspension::GetAntirollBody: the lower control arm of the first two; a five-link has the
// upright only, a semi-trailing arm its arm) and what the import changes, said in a note.
struct Template {
  std::string_view name;
  std::span<const Mapped> points;
  SuspensionType type;
  Mount antiroll_body;
  std::string_view note = {};
};
constexpr Template kTemplates[] = {
    {"DoubleWishbone", kDoubleWishbone, SuspensionType::DoubleWishbone, Mount::LowerArm},
    {"MacPhersonStrut", kMacPhersonStrut, SuspensionType::MacPherson, Mount::LowerArm},
    {"MultiLink", kMultiLink, SuspensionType::FiveLink, Mount::Upright, kMultiLinkNote},
    {"SemiTrailingArm", kSemiTrailingArm, SuspensionType::SemiTrailingArm, Mount::Upright},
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

const Template& read_suspension(const Doc& d, const Vec3& location, ExchangeAxle& axle, std::vector<std::string>& unknown,
                                std::vector<std::string>& notes) {
  const std::string name = d.text(d.root, "Template");
  const auto tmpl = std::ranges::find(kTemplates, name, &Template::name);
  if (tmpl == std::end(kTemplates))
    d.fail(fmt::format("Template \"{}\": the templates imported are DoubleWishbone, MacPhersonStrut, MultiLink and SemiTrailingArm", name));
  axle.layout = ExchangeLayout{tmpl->type, {}, {}};
  if (const std::string note = fmt::format("{}: {}", d.file.string(), tmpl->note);
      !tmpl->note.empty() && std::ranges::find(notes, note) == notes.end())
    notes.push_back(note);
  for (const Mapped& m : tmpl->points)
    axle.left[std::string(m.point)] =
        kMm * (d.vec3(d.at(d.at(d.root, m.block, ""), m.key, m.block), fmt::format("{}.{}", m.block, m.key)) + location);
  // Every other location in the file has no counterpart: listed, not dropped silently.
  // Plain loops, not structured bindings: clang before 16 cannot capture those in a lambda.
  for (const auto& entry : d.root.items()) {
    const std::string& block = entry.key();
    if (!entry.value().is_object()) continue;
    for (const auto& item : entry.value().items()) {
      const std::string& key = item.key();
      const bool mapped = std::ranges::any_of(tmpl->points, [&](const Mapped& m) { return block == m.block && key == m.key; });
      const std::string u = fmt::format("{}: {}.{}", d.file.string(), block, key);
      if (!mapped && key.starts_with("Location") && std::ranges::find(unknown, u) == unknown.end()) unknown.push_back(u);
    }
  }
  for (auto [key, field] : {std::pair{"Camber Angle (deg)", &ExchangeAxle::static_camber},
                            {"Toe Angle (deg)", &ExchangeAxle::static_toe}})
    if (d.root.contains(key)) axle.*field = d.number(d.root, key, "");
  return *tmpl;
}

// An AntirollBarRSD (Chrono's ChAntirollBarRSD) is a U-bar: in its frame at `location` the
// tube turns about the Y axis, each arm runs from (0, ±L, 0) to (W, ±L, 0) and its drop link
// goes down (or up) H to the suspension's anti-roll body (Arm Length L, Arm Width W, Droplink
// Height H); the RSD's spring is the twist's, N m/rad. Another template is named in `unknown`.
void read_antiroll_bar(const Doc& d, const Vec3& location, const Template& suspension, ExchangeAxle& axle,
                       std::vector<std::string>& unknown) {
  const std::string name = d.text(d.root, "Template");
  if (name != "AntirollBarRSD") {
    unknown.push_back(fmt::format("{}: Template \"{}\" (the anti-roll bar imported is AntirollBarRSD)", d.file.string(), name));
    return;
  }
  const json& arm = d.at(d.root, "Arm", "");
  const double length = d.number(arm, "Length", "Arm"), width = d.number(arm, "Width", "Arm"),
               height = d.number(d.at(d.root, "Droplink", ""), "Height", "Droplink");
  const double stiffness = d.number(d.at(d.root, "RSD", ""), "Spring Coefficient", "RSD");
  BarSpec bar{BarSpec::Type::UBar, suspension.antiroll_body, stiffness * kPi / 180};
  axle.layout->bar = bar;
  axle.left["CHAS_BarPnt"] = kMm * (location + Vec3(0, length, 0));
  axle.left["BARA_LnkPnt"] = kMm * (location + Vec3(width, length, 0));
  axle.left[std::string(mount_point(bar.on, false).name)] = kMm * (location + Vec3(width, length, height));
}

// The U-bar as an AntirollBarRSD (read_antiroll_bar's shape) and its location in `entry`:
// refused when its arm does not run along X from the bearing or its drop link is not vertical.
json antiroll_bar_json(const std::string& title, const ExchangeAxle& x, const BarSpec& bar, const std::string& axle,
                       json& entry) {
  const Vec3 bearing = x.left.at("CHAS_BarPnt") / kMm, end = x.left.at("BARA_LnkPnt") / kMm,
             drop = x.left.at(std::string(mount_point(bar.on, false).name)) / kMm;
  const Vec3 arm = end - bearing, link = drop - end;
  constexpr double kTolerance = 1e-9;  // m: the shape is exact or it is not Chrono's
  if (std::abs(arm.y()) > kTolerance || std::abs(arm.z()) > kTolerance || std::abs(link.x()) > kTolerance ||
      std::abs(link.y()) > kTolerance)
    throw InputError(fmt::format("{} axle: the U-bar is not an AntirollBarRSD: Chrono's arm runs along X from the "
                                 "bearing (BARA_LnkPnt - CHAS_BarPnt = [{:.6g}, {:.6g}, {:.6g}] mm) and its drop link "
                                 "is vertical ({} - BARA_LnkPnt = [{:.6g}, {:.6g}, {:.6g}] mm); export it with --format csv or adams",
                                 axle, kMm * arm.x(), kMm * arm.y(), kMm * arm.z(), mount_point(bar.on, false).name,
                                 kMm * link.x(), kMm * link.y(), kMm * link.z()));
  entry["Antirollbar Location"] = {bearing.x(), 0.0, bearing.z()};
  return {{"Name", title + " anti-roll bar"},
          {"Type", "Antirollbar"},
          {"Template", "AntirollBarRSD"},
          {"Arm", {{"Length", bearing.y()}, {"Width", arm.x()}}},
          {"Droplink", {{"Height", link.z()}}},
          {"RSD", {{"Spring Coefficient", bar.stiffness * 180 / kPi}}}};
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
    const Template& tmpl =
        read_suspension(s, d.vec3(d.at(entry, "Suspension Location", path), path + ".Suspension Location"), axle, ex.unknown,
                        ex.notes);
    if (entry.contains("Antirollbar Input File"))
      read_antiroll_bar(load(resolve(file, d.text(entry, "Antirollbar Input File"), d)),
                        d.vec3(d.at(entry, "Antirollbar Location", path), path + ".Antirollbar Location"), tmpl, axle,
                        ex.unknown);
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
    const std::string steering_template = d.text(st.root, "Template");
    if (steering_template == "RackPinion")
      axle.c_factor = 2 * std::numbers::pi * kMm * st.number(st.at(st.root, "Pinion", ""), "Radius", "Pinion");
    else  // a PitmanArm, RotaryArm, ...: its linkage is not imported, the axle steers by a rack
      ex.notes.push_back(fmt::format("{}: steering template \"{}\" has no counterpart: the {} axle steers with a rack "
                                     "moving CHAS_TiePnt sideways (the c-factor: --c-factor or --template)",
                                     st.file.string(), steering_template, axle_name(a)));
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
    if (!x.single.empty())
      throw InputError(fmt::format("{} axle: a Pitman-arm steering: the Chrono export writes a RackPinion steering only; "
                                   "export it with --format csv or adams", name));
    const ExchangeLayout layout = x.layout.value_or(ExchangeLayout{});
    const auto tmpl = std::ranges::find(kTemplates, layout.type, &Template::type);
    if (tmpl == std::end(kTemplates) || layout.actuation.rocker() || layout.actuation.spring_on ||
        (layout.bar.type != BarSpec::Type::None && (layout.bar.type != BarSpec::Type::UBar || layout.bar.on != tmpl->antiroll_body)))
      throw InputError(fmt::format("{} axle: a {}: Chrono's templates written are {} (no rocker, no spring apart from "
                                   "its damper), and its AntirollBarRSD is a U-bar on the template's anti-roll body (the "
                                   "lower arm; a MultiLink's or SemiTrailingArm's upright or arm); export it with "
                                   "--format csv or adams",
                                   name, axle_layout(layout.type, layout.actuation, layout.bar).what(),
                                   fmt::join(kTemplates | std::views::transform(&Template::name), ", ")));
    // One key of the template for two points (MultiLink's upper arm on the upright): they must
    // be one point.
    for (const Mapped& m : tmpl->points)
      for (const Mapped& n : tmpl->points)
        if (&m < &n && std::string_view(m.block) == n.block && std::string_view(m.key) == n.key) {
          const Vec3 d = x.left.at(std::string(n.point)) - x.left.at(std::string(m.point));
          if (d.norm() > kSamePoint)
            throw InputError(fmt::format(
                "{} axle: a {} whose {} and {} differ by [{:.6g}, {:.6g}, {:.6g}] mm cannot be Chrono's {}: its "
                "\"{}.{}\" is one point for both; export it with --format csv or adams",
                name, axle_layout(layout.type, layout.actuation, layout.bar).what(), m.point, n.point, d.x(), d.y(), d.z(),
                tmpl->name, m.block, m.key));
        }
    // The suspension frame sits at the wheel centres' x, as in Chrono's own vehicles.
    const Vec3 location(x.left.at(std::string(kWheelCentre)).x() / kMm, 0, 0);
    json s = {{"Name", fmt::format("{} {} (hardpoint export: geometry only)", ex.name, name)},
              {"Type", "Suspension"},
              {"Template", tmpl->name},
              {"Camber Angle (deg)", x.static_camber.value_or(0)},
              {"Toe Angle (deg)", x.static_toe.value_or(0)}};
    for (const Mapped& m : tmpl->points) {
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
    if (layout.bar.type != BarSpec::Type::None) {
      const fs::path bar_file = sibling("_" + name + "_antirollbar");
      add(antiroll_bar_json(ex.name + " " + name, x, layout.bar, name, entry), bar_file);
      entry["Antirollbar Input File"] = bar_file.filename().string();
    }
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
