#include "io/load_case_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace hardpoint::io {

namespace {

// `{Fx, Fy, Fz, Mx, My, Mz, wheel_centre: {Fx, Fy, Fz}}`, each 0 when not given.
WheelLoad read_wheel_load(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  ctx.check_keys(n, path, {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "wheel_centre"});
  auto xyz = [&](const YAML::Node& map, const char* kind, const std::string& where) {
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = ctx.number_or(map, fmt::format("{}{}", kind, "xyz"[k]), where, 0);
    return v;
  };
  WheelLoad w;
  w.force = xyz(n, "F", path);
  w.moment = xyz(n, "M", path);
  if (const YAML::Node c = n["wheel_centre"]) {
    const std::string where = path + ".wheel_centre";
    ctx.check_keys(c, where, {"Fx", "Fy", "Fz"});
    w.centre_force = xyz(c, "F", where);
  }
  return w;
}

}  // namespace

std::vector<LoadCase> read_load_cases(const std::filesystem::path& file, const ModelSpec& model) {
  const YamlContext ctx{file.string(), "a load-case file"};
  const YAML::Node root = ctx.load();
  ctx.check_keys(root, "load cases", {"cases"});
  const YAML::Node cases = ctx.child(root, "cases", "load cases");
  if (!cases.IsMap() || cases.size() == 0)
    ctx.fail(cases, "cases: expected a mapping of case names to their corners' loads");
  // A solid axle's wheels are loaded as a pair of corners would be.
  auto loaded = [&](Corner c) { return model.has(axle_of(c)) || model.axle(axle_of(c)).solid_axle; };
  std::vector<std::string_view> corners;
  for (Corner c : kCorners)
    if (loaded(c)) corners.push_back(corner_name(c));
  const std::string list = fmt::format("{}", fmt::join(corners, ", "));
  std::vector<LoadCase> out;
  for (const auto& kv : cases) {
    LoadCase lc;
    lc.name = ctx.key(kv.first, "cases");
    const std::string path = "cases." + lc.name;
    const YAML::Node& n = kv.second;
    if (!n.IsMap()) ctx.fail(n, fmt::format("{}: expected the loads of its corners ({})", path, list));
    for (const LoadCase& before : out)
      if (before.name == lc.name) ctx.fail(kv.first, fmt::format("{} is given twice", path));
    ctx.check_keys(n, path, {"fl", "fr", "rl", "rr"});
    for (const auto& corner : n) {
      const std::string name = ctx.key(corner.first, path);
      const auto it = std::find(corners.begin(), corners.end(), name);
      if (it == corners.end())
        ctx.fail(corner.first, fmt::format("{}.{}: not a corner of the model (it has: {})", path, name, list));
    }
    for (Corner c : kCorners) {
      if (!loaded(c)) continue;
      const std::string key(corner_name(c));
      const YAML::Node w = n[key];
      if (!w)
        ctx.fail(n, fmt::format("{}: no load for corner {}: give every corner of the model ({}); a wheel "
                                "without load: {}: {{}}",
                                path, key, list, key));
      lc.wheel[std::size_t(c)] = read_wheel_load(ctx, w, path + "." + key);
    }
    out.push_back(lc);
  }
  return out;
}

}  // namespace hardpoint::io
