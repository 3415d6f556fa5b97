#include "io/study_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>
#include <set>
#include <type_traits>
#include <variant>

#include "io/load_case_file.hpp"
#include "io/run_dir.hpp"
#include "kinematics/registry.hpp"
#include "kinematics/solid_axle.hpp"

#include "tire/tir_file.hpp"

namespace hardpoint::io {
namespace {

using study::Objective;
using study::Target;
using study::Weight;

genetic::Gene<3> gene(const YamlContext& ctx, const YAML::Node& n, std::string_view path) {
  const Vec3 v = ctx.vec3(n, path);
  return {v.x(), v.y(), v.z()};
}

std::vector<std::pair<double, double>> table(const YamlContext& ctx, const YAML::Node& n,
                                             std::string_view path) {
  if (!n.IsSequence() || n.size() == 0)
    ctx.fail(n, fmt::format("{}: expected a list of [input, value] pairs", path));
  std::vector<std::pair<double, double>> t;
  for (const YAML::Node& row : n) {
    if (!row.IsSequence() || row.size() != 2) ctx.fail(row, fmt::format("{}: expected [input, value]", path));
    const double a = ctx.value(row[0], path), b = ctx.value(row[1], path);
    if (!t.empty() && a <= t.back().first)
      ctx.fail(row, fmt::format("{}: inputs must increase from row to row", path));
    t.emplace_back(a, b);
  }
  return t;
}

// The shape under the one key of `n` among `kinds` (box, sphere, cylinder, ellipsoid), mm.
genetic::Shape<3> shape(const YamlContext& ctx, const YAML::Node& n, const std::string& path,
                        std::initializer_list<std::string_view> kinds) {
  std::vector<std::string_view> given;
  for (std::string_view k : kinds)
    if (n[std::string(k)]) given.push_back(k);
  if (given.size() != 1) ctx.fail(n, fmt::format("{}: give exactly one of {}", path, fmt::join(kinds, ", ")));
  const std::string kind(given[0]), at = path + "." + kind;
  const YAML::Node s = n[kind];
  const auto pair_of_points = [&](const YAML::Node& p, const std::string& where, const char* what) {
    if (!p.IsSequence() || p.size() != 2) ctx.fail(p, fmt::format("{}: expected {} [[x, y, z], [x, y, z]]", where, what));
    return std::pair{gene(ctx, p[0], where), gene(ctx, p[1], where)};
  };
  const auto positive = [&](const YAML::Node& map, const char* key) {
    const double r = ctx.number(map, key, at);
    if (!(r > 0)) ctx.fail(map[key], fmt::format("{}.{} must be positive, got {}", at, key, r));
    return r;
  };
  // The checks here leave the genetic library nothing to refuse but an axis whose length
  // underflows.
  try {
    if (kind == "box") {
      const auto [a, b] = pair_of_points(s, at, "two diagonal corners");
      return genetic::Shape<3>::box(a, b);
    }
    if (kind == "sphere") {
      ctx.check_keys(s, at, {"centre", "radius"});
      const double r = positive(s, "radius");
      return genetic::Shape<3>::sphere(gene(ctx, ctx.child(s, "centre", at), at + ".centre"), r);
    }
    if (kind == "cylinder") {
      ctx.check_keys(s, at, {"axis", "radius"});
      const YAML::Node axis = ctx.child(s, "axis", at);
      const auto [a, b] = pair_of_points(axis, at + ".axis", "the axis's two end points");
      if (a == b) ctx.fail(axis, fmt::format("{}.axis: the two end points coincide (a zero-length axis)", at));
      return genetic::Shape<3>::cylinder(a, b, positive(s, "radius"));
    }
    ctx.check_keys(s, at, {"centre", "semi_axes"});
    const YAML::Node semi = ctx.child(s, "semi_axes", at);
    const genetic::Gene<3> e = gene(ctx, semi, at + ".semi_axes");
    if (!std::ranges::all_of(e, [](double x) { return x > 0; }))
      ctx.fail(semi, fmt::format("{}.semi_axes: every semi-axis must be positive, got [{}]", at, fmt::join(e, ", ")));
    return genetic::Shape<3>::ellipsoid(gene(ctx, ctx.child(s, "centre", at), at + ".centre"), e);
  } catch (const std::invalid_argument& e) {
    ctx.fail(s, fmt::format("{}: {}", at, e.what()));
  }
}

study::DesignVariable design_variable(const YamlContext& ctx, const YAML::Node& n, std::size_t i, const ModelSpec& baseline) {
  const std::string path = fmt::format("design[{}]", i);
  ctx.check_keys(n, path, {"point", "axle", "side", "box", "sphere", "cylinder", "ellipsoid", "exclude", "boundary"});
  study::DesignVariable v;
  const YAML::Node pn = ctx.child(n, "point", path);
  if (!pn.IsScalar()) ctx.fail(pn, fmt::format("{}.point: expected a point's name", path));
  v.name = pn.Scalar();
  const std::string axle = ctx.text(n, "axle", path);
  if (axle != "front" && axle != "rear") ctx.fail(n["axle"], fmt::format("{}.axle: expected front or rear, got '{}'", path, axle));
  v.axle = axle == "front" ? Axle::Front : Axle::Rear;
  // The axle's layout names its points (an axle the model lacks is the study's error).
  if (const SolidAxleSpec* s = baseline.axle(v.axle).solid_axle.get())
    ctx.fail(pn, fmt::format("{}.point: the {} axle is a {}: its points are not design variables yet (vary the other "
                             "axle's; its channels can be objectives and constraints)",
                             path, axle, axle_layout_name(s->links, s->lateral)));
  if (baseline.has(v.axle))
    if (const AxleLayout layout = baseline.axle(v.axle).layout(); !layout.find(v.name))
      ctx.fail(pn, fmt::format("{}.point: unknown point '{}' (the {} axle's {} has: {})", path, v.name, axle,
                               layout.what(), layout.point_names()));
  const std::string side = n["side"] ? ctx.text(n, "side", path) : "symmetric";
  if (side != "symmetric" && side != "left" && side != "right")
    ctx.fail(n["side"], fmt::format("{}.side: expected symmetric, left or right, got '{}'", path, side));
  v.symmetric = side == "symmetric";
  v.side = side == "right" ? Side::Right : Side::Left;
  const std::string boundary = n["boundary"] ? ctx.text(n, "boundary", path) : "hard";
  if (boundary != "hard" && boundary != "soft")
    ctx.fail(n["boundary"], fmt::format("{}.boundary: expected hard or soft, got '{}'", path, boundary));
  const auto b = boundary == "hard" ? genetic::Boundary::hard : genetic::Boundary::soft;
  v.region = genetic::Region<3>(shape(ctx, n, path, {"box", "sphere", "cylinder", "ellipsoid"}), b);
  if (const YAML::Node ex = n["exclude"]) {
    if (!ex.IsSequence() || ex.size() == 0)
      ctx.fail(ex, fmt::format("{}.exclude: expected a list of {{box: ...}}, {{sphere: ...}} or {{cylinder: ...}}", path));
    std::vector<genetic::Shape<3>> keep_out;
    for (std::size_t k = 0; k < ex.size(); ++k) {
      const std::string at = fmt::format("{}.exclude[{}]", path, k);
      ctx.check_keys(ex[k], at, {"box", "sphere", "cylinder"});
      keep_out.push_back(shape(ctx, ex[k], at, {"box", "sphere", "cylinder"}));
    }
    try {
      v.region = v.region.excluding(std::move(keep_out));
    } catch (const std::invalid_argument& e) {
      ctx.fail(ex, fmt::format("{}.exclude: {}", path, e.what()));
    }
  }
  return v;
}

// roll_axis / pitch_axis: {point: [x, y, z], direction: [dx, dy, dz]} (a fixed axis) or
// `instant` (the instantaneous axis, recomputed every step: docs/conventions.md; both axles).
void motion_axis(const YamlContext& ctx, const YAML::Node& n, const std::string& path, const ModelSpec& model,
                 std::optional<Axis>& fixed, bool& instant) {
  if (n.IsScalar()) {
    if (n.Scalar() != "instant")
      ctx.fail(n, fmt::format("{}: expected instant or {{point: [x, y, z], direction: [dx, dy, dz]}}, got '{}'", path,
                              n.Scalar()));
    if (!model.has(Axle::Front) || !model.has(Axle::Rear))
      ctx.fail(n, fmt::format("{}: instant needs both axles (the axis runs through front and rear centres); the "
                              "model has one: give a fixed axis",
                              path));
    instant = true;
    return;
  }
  ctx.check_keys(n, path, {"point", "direction"});
  fixed = Axis{ctx.vec3(ctx.child(n, "point", path), path + ".point"),
               ctx.vec3(ctx.child(n, "direction", path), path + ".direction")};
}

// {kc: {bump: 5, roll: 0.5, lateral: 1000, longitudinal: 1000, aligning: 50, steer: 15}}: the
// K&C rig's summary, each event's step (the central difference's) given or the kc command's.
study::Evaluation kc_evaluation(const YamlContext& ctx, const std::string& name, const YAML::Node& n) {
  const std::string path = "evaluations." + name;
  ctx.check_keys(n, path, {"kc"});
  const YAML::Node kc = n["kc"];
  const std::string where = path + ".kc";
  if (!kc.IsNull() && !kc.IsMap())
    ctx.fail(kc, fmt::format("{}: expected a mapping of the events' steps (or {{}}), got {}", where, YamlContext::found(kc)));
  KcOptions o;
  if (kc.IsMap()) {
    ctx.check_keys(kc, where, {"bump", "roll", "lateral", "longitudinal", "aligning", "steer"});
    for (auto [key, step] : {std::pair{"bump", &o.bump_step}, {"roll", &o.roll_step}, {"lateral", &o.lateral_step},
                             {"longitudinal", &o.longitudinal_step}, {"aligning", &o.aligning_step}, {"steer", &o.steer_step}}) {
      *step = ctx.number_or(kc, key, where, *step);
      if (!(*step > 0) || (step == &o.roll_step && !(*step < 45)))
        ctx.fail(kc[key], fmt::format("{}.{}: expected a positive step{}, got {:g}", where, key,
                                      step == &o.roll_step ? " below 45 deg" : "", *step));
    }
  }
  study::Evaluation e;
  e.name = name;
  e.kc = o;
  return e;
}

study::Evaluation evaluation(const YamlContext& ctx, const std::string& name, const YAML::Node& n,
                             const ModelSpec& model) {
  const std::string path = "evaluations." + name;
  study::Evaluation e;
  e.name = name;
  if (n.IsMap() && n["kc"]) return kc_evaluation(ctx, name, n);
  ctx.check_keys(n, path, {"motion", "range", "hold", "roll_axis", "pitch_axis", "load"});
  const std::string motion = ctx.text(n, "motion", path);
  const auto m = motion_from_name(motion);
  if (!m) ctx.fail(n["motion"], fmt::format("{}.motion: expected heave, roll, pitch or steer, got '{}'", path, motion));
  e.sweep.swept = *m;
  const YAML::Node range = ctx.child(n, "range", path);
  const Vec3 r = ctx.vec3(range, path + ".range [from, to, step]");
  e.sweep.from = r[0];
  e.sweep.to = r[1];
  e.sweep.step = r[2];
  if (n["hold"]) {
    const YAML::Node hold = n["hold"];
    ctx.check_keys(hold, path + ".hold", {"heave", "roll", "pitch", "steer"});
    for (const auto& kv : hold) {
      const Motion held = *motion_from_name(kv.first.as<std::string>());
      if (held == *m) ctx.fail(kv.first, fmt::format("{}.hold: {} is the swept motion", path, motion));
      e.sweep.held[held] = ctx.number(hold, kv.first.as<std::string>(), path + ".hold");
    }
  }
  if (n["roll_axis"]) motion_axis(ctx, n["roll_axis"], path + ".roll_axis", model, e.sweep.roll_axis, e.sweep.instant_roll);
  if (n["pitch_axis"])
    motion_axis(ctx, n["pitch_axis"], path + ".pitch_axis", model, e.sweep.pitch_axis, e.sweep.instant_pitch);
  if (const YAML::Node load = n["load"]) {
    // {file: F, case: NAME}: one case of a load-case file (docs/forces.md), F relative to the study file.
    const std::string where = path + ".load";
    ctx.check_keys(load, where, {"file", "case"});
    const std::filesystem::path file = std::filesystem::path(ctx.file).parent_path() / ctx.text(load, "file", where);
    const std::string name = ctx.text(load, "case", where);
    std::vector<std::string> names;
    for (const LoadCase& c : read_load_cases(file, model)) {
      if (c.name == name) e.load = c.wheel;
      names.push_back(c.name);
    }
    if (!e.load)
      ctx.fail(load["case"], fmt::format("{}.case: {} has no case '{}' (it has: {})", where, file.string(), name,
                                         fmt::join(names, ", ")));
  }
  try {
    e.sweep.validate();
  } catch (const std::invalid_argument& err) {
    ctx.fail(range, fmt::format("{}: {}", path, err.what()));
  }
  return e;
}

// A target from a tire file (study::TireTarget; its value is computed when the study is
// prepared): {file: F.tir, camber: {load: N}} or {file: F.tir, ackerman: {inside_load: N,
// outside_load: N}}; F relative to the study file.
study::TireTarget tire_target(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  ctx.check_keys(n, path, {"file", "camber", "ackerman"});
  if (bool(n["camber"]) == bool(n["ackerman"])) ctx.fail(n, path + ": give exactly one of camber or ackerman");
  study::TireTarget t;
  t.where = fmt::format("{}: {}", ctx.where(n), path);
  const auto load = [&](const YAML::Node& map, const char* key, const std::string& in) {
    const double v = ctx.number(map, key, in);
    if (!(v > 0)) ctx.fail(map[key], fmt::format("{}.{}: expected a positive tire load in N, got {}", in, key, v));
    return v;
  };
  if (const YAML::Node c = n["camber"]) {
    ctx.check_keys(c, path + ".camber", {"load"});
    t.load = load(c, "load", path + ".camber");
  } else {
    const YAML::Node a = n["ackerman"];
    ctx.check_keys(a, path + ".ackerman", {"inside_load", "outside_load"});
    t.of = study::TireTarget::Of::Ackerman;
    t.inside_load = load(a, "inside_load", path + ".ackerman");
    t.outside_load = load(a, "outside_load", path + ".ackerman");
  }
  const std::filesystem::path file = std::filesystem::path(ctx.file).parent_path() / ctx.text(n, "file", path);
  try {
    t.tire = tire::read_tire(file);
  } catch (const IoError& e) {  // still an I/O failure (exit 3), said with the study's line
    throw IoError(fmt::format("{}: {}.file: {}", ctx.where(n["file"]), path, e.what()));
  }
  return t;
}

// A channel column as a study names it, checked against the channel registry where it is read
// (file:line); whether the model has that corner or axle is checked when the study is prepared.
// With `of`, the evaluation it is read from: a K&C rig channel (kc_...) only of a K&C evaluation.
std::string channel(const YamlContext& ctx, const YAML::Node& map, const std::string& path,
                    const study::Evaluation* of = nullptr) {
  const std::string name = ctx.text(map, "channel", path);
  const std::optional<Column> c = find_column(name);
  if (!c || c->kind != Column::Kind::Channel)
    ctx.fail(map["channel"], fmt::format("{}.channel: '{}' is not a channel (the channels: {})", path, name,
                                         channel_column_patterns()));
  if (of && c->info().kc != of->kc.has_value())
    ctx.fail(map["channel"],
             c->info().kc ? fmt::format("{}.channel: '{}' is a K&C rig channel, but evaluation {} is a sweep (a K&C "
                                        "channel is read from an evaluation {{kc: {{...}}}})", path, name, of->name)
                          : fmt::format("{}.channel: '{}' is a sweep's channel, but evaluation {} is the K&C rig (its "
                                        "channels are the kc_ ones)", path, name, of->name));
  return name;
}

// target: 0 | {table: [[x, y], ...]} | {baseline: offset} | {baseline_static: offset}
//         | {static: offset} | {channel: NAME, offset: d} | {tire: {...}}
Target target(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  Target t;
  if (n.IsScalar()) {
    t.value = ctx.value(n, path);
    return t;
  }
  ctx.check_keys(n, path, {"table", "baseline", "baseline_static", "static", "channel", "offset", "tire"});
  if (n.size() != 1 + (n["offset"] ? 1 : 0) || (n["offset"] && !n["channel"]))
    ctx.fail(n, fmt::format("{}: expected a number, {{table: ...}}, {{baseline: offset}}, "
                            "{{baseline_static: offset}}, {{static: offset}}, {{channel: NAME, offset: d}} or {{tire: ...}}", path));
  if (n["tire"]) {
    t.kind = Target::Kind::Tire;
    t.tire = tire_target(ctx, n["tire"], path + ".tire");
  } else if (n["table"]) {
    t.kind = Target::Kind::Table;
    t.table = table(ctx, n["table"], path + ".table");
  } else if (n["baseline"]) {
    t.kind = Target::Kind::Baseline;
    t.value = ctx.value(n["baseline"], path + ".baseline");
  } else if (n["baseline_static"]) {
    t.kind = Target::Kind::BaselineStatic;
    t.value = ctx.value(n["baseline_static"], path + ".baseline_static");
  } else if (n["static"]) {
    t.kind = Target::Kind::Static;
    t.value = ctx.value(n["static"], path + ".static");
  } else {
    t.kind = Target::Kind::Channel;
    t.channel = channel(ctx, n, path);
    t.value = ctx.number_or(n, "offset", path, 0);
  }
  return t;
}

// weight: 1 | {table: [[x, w], ...]} | {falloff: width}
Weight weight(const YamlContext& ctx, const YAML::Node& n, const std::string& path) {
  Weight w;
  if (n.IsScalar()) {
    w.value = ctx.value(n, path);
    return w;
  }
  ctx.check_keys(n, path, {"table", "falloff"});
  if (n.size() != 1) ctx.fail(n, fmt::format("{}: expected a number, {{table: ...}} or {{falloff: width}}", path));
  if (n["table"]) {
    w.kind = Weight::Kind::Table;
    w.table = table(ctx, n["table"], path + ".table");
  } else {
    w.kind = Weight::Kind::Falloff;
    w.value = ctx.value(n["falloff"], path + ".falloff");
  }
  return w;
}

Objective objective(const YamlContext& ctx, const YAML::Node& n, std::size_t i,
                    const std::vector<study::Evaluation>& evaluations) {
  const std::string path = fmt::format("objectives[{}]", i);
  ctx.check_keys(n, path, {"name", "evaluation", "channel", "target", "weight", "scaling", "penalty"});
  Objective o;
  o.name = ctx.text(n, "name", path);
  const std::string ev = ctx.text(n, "evaluation", path);
  const auto it = std::find_if(evaluations.begin(), evaluations.end(), [&](const auto& e) { return e.name == ev; });
  if (it == evaluations.end()) ctx.fail(n["evaluation"], fmt::format("{}.evaluation: no evaluation named '{}'", path, ev));
  o.evaluation = std::size_t(it - evaluations.begin());
  o.channel = channel(ctx, n, path, &*it);
  o.target = target(ctx, ctx.child(n, "target", path), path + ".target");
  if (n["weight"]) o.weight = weight(ctx, n["weight"], path + ".weight");
  o.scaling = ctx.number_or(n, "scaling", path, 1);
  if (!(o.scaling >= 0)) ctx.fail(n["scaling"], fmt::format("{}.scaling must be >= 0", path));
  if (n["penalty"]) {
    const std::string p = ctx.text(n, "penalty", path);
    if (p == "both") o.penalty = Objective::Penalty::Both;
    else if (p == "above") o.penalty = Objective::Penalty::Above;
    else if (p == "below") o.penalty = Objective::Penalty::Below;
    else ctx.fail(n["penalty"], fmt::format("{}.penalty: expected both, above or below, got '{}'", path, p));
  }
  return o;
}

// constraints: a list of {name, evaluation, channel, statistic, at, min, max, type, penalty,
// scale}, or {objective: NAME, min, max, type, penalty, scale}: that objective leaves the
// objectives and its fitness is bounded instead (docs/study.md "Constraints").
void read_constraints(const YamlContext& ctx, const YAML::Node& list, study::Study& s) {
  using study::Constraint;
  if (!list.IsSequence()) ctx.fail(list, "constraints: expected a list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string path = fmt::format("constraints[{}]", i);
    ctx.check_keys(n, path, {"name", "evaluation", "channel", "statistic", "at", "min", "max", "type", "penalty",
                             "scale", "objective"});
    Constraint c;
    if (n["objective"]) {
      for (const char* key : {"evaluation", "channel", "statistic", "at"})
        if (n[key])
          ctx.fail(n[key], fmt::format("{}.{}: not a key of a constraint on an objective (it bounds the objective's "
                                       "fitness; its keys: objective, name, min, max, type, penalty, scale)",
                                       path, key));
      const std::string objective = ctx.text(n, "objective", path);
      const auto it = std::find_if(s.objectives.begin(), s.objectives.end(),
                                   [&](const study::Objective& o) { return o.name == objective; });
      if (it == s.objectives.end())
        ctx.fail(n["objective"], fmt::format("{}.objective: no objective named '{}'{}", path, objective,
                                             std::any_of(s.bounded.begin(), s.bounded.end(),
                                                         [&](const auto& o) { return o.name == objective; })
                                                 ? " left (it is a constraint already)"
                                                 : ""));
      c.objective = s.bounded.size();
      s.bounded.push_back(*it);
      s.objectives.erase(it);
      c.name = n["name"] ? ctx.text(n, "name", path) : objective;
    } else {
      c.name = ctx.text(n, "name", path);
      const std::string ev = ctx.text(n, "evaluation", path);
      const auto it = std::find_if(s.evaluations.begin(), s.evaluations.end(), [&](const auto& e) { return e.name == ev; });
      if (it == s.evaluations.end()) ctx.fail(n["evaluation"], fmt::format("{}.evaluation: no evaluation named '{}'", path, ev));
      c.evaluation = std::size_t(it - s.evaluations.begin());
      c.channel = channel(ctx, n, path, &*it);
      if (n["statistic"]) {
        try {
          c.statistic = genetic::parse<Constraint::Statistic>(ctx.text(n, "statistic", path), path + ".statistic");
        } catch (const std::invalid_argument& e) {
          ctx.fail(n["statistic"], e.what());
        }
      }
      if (const YAML::Node at = n["at"]) {
        if (c.statistic == Constraint::Statistic::max_abs || c.statistic == Constraint::Statistic::range)
          ctx.fail(at, fmt::format("{}.at: a {} covers every step; at applies to value and slope", path,
                                   genetic::name(c.statistic)));
        if (at.IsScalar() && at.Scalar() == "static") {
          c.at = Constraint::At::static_position;
        } else {
          c.at = Constraint::At::input;
          c.input = ctx.value(at, path + ".at (static or an input value of the evaluation)");
        }
      } else if (c.statistic == Constraint::Statistic::slope) {
        c.at = Constraint::At::static_position;
      }
    }
    if (!names.insert(c.name).second) ctx.fail(n, fmt::format("{}: the name '{}' is used twice", path, c.name));
    if (n["min"]) c.min = ctx.number(n, "min", path);
    if (n["max"]) c.max = ctx.number(n, "max", path);
    if (!c.min && !c.max) ctx.fail(n, fmt::format("{}: give min, max or both", path));
    if (c.min && c.max && *c.min > *c.max)
      ctx.fail(n["min"], fmt::format("{}: min {:g} is above max {:g}; no design can keep it", path, *c.min, *c.max));
    const std::string type = n["type"] ? ctx.text(n, "type", path) : "hard";
    if (type != "hard" && type != "soft")
      ctx.fail(n["type"], fmt::format("{}.type: expected hard or soft, got '{}'", path, type));
    c.hard = type == "hard";
    if (c.hard && n["penalty"])
      ctx.fail(n["penalty"], fmt::format("{}.penalty: a hard constraint has no penalty (type: soft has)", path));
    if (!c.hard) {
      c.penalty = ctx.number(n, "penalty", path);
      if (!(c.penalty > 0)) ctx.fail(n["penalty"], fmt::format("{}.penalty must be positive, got {:g}", path, c.penalty));
    }
    c.scale = ctx.number_or(n, "scale", path, 1);
    if (!(c.scale > 0)) ctx.fail(n["scale"], fmt::format("{}.scale must be positive, got {:g}", path, c.scale));
    s.constraints.push_back(std::move(c));
  }
}

// overall: mean | max | chebyshev | {type: chebyshev, weights: {OBJECTIVE: w, ...}, rho: r}
genetic::Overall overall(const YamlContext& ctx, const YAML::Node& n, const std::vector<study::Objective>& objectives) {
  genetic::Overall o;
  const YAML::Node type = n.IsMap() ? ctx.child(n, "type", "overall") : n;
  try {
    o.kind = genetic::parse<genetic::Overall::Kind>(type.IsScalar() ? type.Scalar() : "", "overall");
  } catch (const std::invalid_argument& e) {
    ctx.fail(type, e.what());
  }
  if (!n.IsMap()) return o;
  ctx.check_keys(n, "overall", {"type", "weights", "rho"});
  if (o.kind != genetic::Overall::Kind::chebyshev && n.size() > 1)
    ctx.fail(n, fmt::format("overall: {} takes no weights or rho (chebyshev does)", genetic::name(o.kind)));
  o.rho = ctx.number_or(n, "rho", "overall", o.rho);
  if (!(o.rho >= 0)) ctx.fail(n["rho"], fmt::format("overall.rho must be >= 0, got {:g}", o.rho));
  if (const YAML::Node w = n["weights"]) {
    if (!w.IsMap()) ctx.fail(w, "overall.weights: expected a mapping of objective names to weights");
    o.weights.assign(objectives.size(), 1.0);
    for (const auto& kv : w) {
      const std::string name = ctx.key(kv.first, "overall.weights");
      const auto it = std::find_if(objectives.begin(), objectives.end(), [&](const auto& x) { return x.name == name; });
      if (it == objectives.end()) ctx.fail(kv.first, fmt::format("overall.weights: no objective named '{}'", name));
      double& weight = o.weights[std::size_t(it - objectives.begin())];
      weight = ctx.value(kv.second, "overall.weights." + name);
      if (!(weight >= 0)) ctx.fail(kv.second, fmt::format("overall.weights.{} must be >= 0, got {:g}", name, weight));
    }
  }
  try {
    o.validate(objectives.size());
  } catch (const std::invalid_argument& e) {
    ctx.fail(n, e.what());
  }
  return o;
}

std::size_t count(const YamlContext& ctx, const YAML::Node& map, std::string_view key, std::string_view path) {
  const double v = ctx.number(map, key, path);
  if (!(v >= 0 && v == std::floor(v) && v < 1e12))
    ctx.fail(map[std::string(key)], fmt::format("{}.{}: expected a whole number >= 0", path, key));
  return std::size_t(v);
}

// The seed as --seed takes it: any 64-bit whole number, in plain digits (a double would round
// it past 2^53).
std::uint64_t seed_of(const YamlContext& ctx, const YAML::Node& n, std::string_view path) {
  const YAML::Node s = n["seed"];
  const std::string text = s.IsScalar() ? s.Scalar() : "";
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size())
    ctx.fail(s, fmt::format("{}.seed: expected a whole number from 0 to {}, got {}", path,
                            std::numeric_limits<std::uint64_t>::max(), ctx.found(s)));
  return v;
}

// An operator value: {type: NAME, <its parameters>...}, plus `rate` for crossover and mutation.
// Keys of another operator are refused, naming the type's own.
template <class Family>
Family op(const YamlContext& ctx, const YAML::Node& map, const std::string& path, double* rate = nullptr) {
  if (!map.IsMap()) ctx.fail(map, fmt::format("{}: expected {{type: NAME, ...}}", path));
  const YAML::Node type = ctx.child(map, "type", path);
  Family family;
  try {
    family = genetic::parse<Family>(type.IsScalar() ? type.Scalar() : "", path + ".type");
  } catch (const std::invalid_argument& e) {
    ctx.fail(type, e.what());
  }
  std::vector<std::string> keys{"type"};
  if (rate) {
    keys.push_back("rate");
    *rate = ctx.number_or(map, "rate", path, *rate);
  }
  std::visit([&](auto& o) {
    genetic::for_each_parameter(o, [&](std::string_view key, auto& value) {
      keys.emplace_back(key);
      if (!map[std::string(key)]) return;
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>)
        value = ctx.number(map, key, path);
      else
        value = count(ctx, map, key, path);
    });
  }, family);
  for (const auto& kv : map) {
    const std::string key = ctx.key(kv.first, path);
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      ctx.fail(kv.first, fmt::format("{}.{}: not a key of {} {} (its keys: {})", path, key, path.substr(3),
                                     genetic::name(family), fmt::join(keys, ", ")));
  }
  return family;
}

genetic::Options ga_options(const YamlContext& ctx, const YAML::Node& n) {
  genetic::Options o;
  ctx.check_keys(n, "ga", {"population", "generations", "evaluations", "time_limit", "stall_generations",
                           "seed", "threads", "ordering", "selection", "replacement", "crossover", "mutation",
                           "archive", "islands", "restarts"});
  o.archive_size = n["archive"] ? count(ctx, n, "archive", "ga") : 100;
  if (n["population"]) o.population_size = count(ctx, n, "population", "ga");
  o.max_generations = n["generations"] ? count(ctx, n, "generations", "ga") : 0;
  if (n["evaluations"]) o.max_evaluations = count(ctx, n, "evaluations", "ga");
  o.max_seconds = ctx.number_or(n, "time_limit", "ga", 0);
  if (n["stall_generations"]) o.stall_generations = count(ctx, n, "stall_generations", "ga");
  if (n["seed"]) o.seed = seed_of(ctx, n, "ga");
  if (n["threads"]) o.threads = count(ctx, n, "threads", "ga");
  if (n["ordering"]) {
    try {
      o.ordering = genetic::parse<genetic::Ordering>(n["ordering"].Scalar(), "ga.ordering");
    } catch (const std::invalid_argument& e) {
      ctx.fail(n["ordering"], e.what());
    }
  }
  if (n["selection"]) o.selection = op<genetic::Selection>(ctx, n["selection"], "ga.selection");
  if (n["replacement"]) o.replacement = op<genetic::Replacement>(ctx, n["replacement"], "ga.replacement");
  if (n["crossover"]) o.crossover = op<genetic::Crossover>(ctx, n["crossover"], "ga.crossover", &o.crossover_rate);
  if (n["mutation"]) o.mutation = op<genetic::Mutation>(ctx, n["mutation"], "ga.mutation", &o.mutation_rate);
  if (const YAML::Node i = n["islands"]) {
    ctx.check_keys(i, "ga.islands", {"count", "migration_interval", "migrants", "topology"});
    if (i["count"]) o.islands.count = count(ctx, i, "count", "ga.islands");
    if (i["migration_interval"]) o.islands.migration_interval = count(ctx, i, "migration_interval", "ga.islands");
    if (i["migrants"]) o.islands.migrants = count(ctx, i, "migrants", "ga.islands");
    if (i["topology"]) {
      try {
        o.islands.topology = genetic::parse<genetic::Topology>(ctx.text(i, "topology", "ga.islands"), "ga.islands.topology");
      } catch (const std::invalid_argument& e) {
        ctx.fail(i["topology"], e.what());
      }
    }
  }
  if (const YAML::Node r = n["restarts"]) {
    ctx.check_keys(r, "ga.restarts", {"count", "evaluations"});
    if (r["count"]) o.restarts.count = count(ctx, r, "count", "ga.restarts");
    if (r["evaluations"]) o.restarts.evaluations = count(ctx, r, "evaluations", "ga.restarts");
  }
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    ctx.fail(n, e.what());
  }
  return o;
}

// polish: true | false | {evaluations: N, from: best | rank1, initial_step: mm, tolerance: mm}
study::PolishOptions polish_options(const YamlContext& ctx, const YAML::Node& n) {
  study::PolishOptions o;
  if (n.IsScalar()) {
    if (!YAML::convert<bool>::decode(n, o.enabled)) ctx.fail(n, "polish: expected true, false or {evaluations: N, ...}");
    return o;
  }
  ctx.check_keys(n, "polish", {"evaluations", "from", "initial_step", "tolerance"});
  o.enabled = true;
  if (n["evaluations"]) o.evaluations = count(ctx, n, "evaluations", "polish");
  if (n["from"]) {
    const std::string from = ctx.text(n, "from", "polish");
    if (from != "best" && from != "rank1") ctx.fail(n["from"], fmt::format("polish.from: expected best or rank1, got '{}'", from));
    o.from = from == "best" ? study::PolishOptions::From::best : study::PolishOptions::From::rank1;
  }
  o.initial_step = ctx.number_or(n, "initial_step", "polish", o.initial_step);
  o.tolerance = ctx.number_or(n, "tolerance", "polish", o.tolerance);
  try {
    o.validate();
  } catch (const std::invalid_argument& e) {
    ctx.fail(n, e.what());
  }
  return o;
}

}  // namespace

study::Study read_study(const std::filesystem::path& file) {
  const YamlContext ctx{file.string()};
  const YAML::Node root = ctx.load();
  ctx.check_keys(root, "study", {"name", "model", "include_baseline", "design", "evaluations", "objectives", "ga", "polish",
                                   "normalize", "solver_tolerance", "constraints", "overall", "packaging"});
  study::Study s;
  s.name = root["name"] ? ctx.text(root, "name", "study") : file.stem().string();
  const std::filesystem::path model = file.parent_path() / ctx.text(root, "model", "study");
  s.baseline = read_model_spec(model);
  if (const YAML::Node b = root["include_baseline"]; b && !YAML::convert<bool>::decode(b, s.include_baseline))
    ctx.fail(b, "include_baseline: expected true or false");
  const YAML::Node design = ctx.child(root, "design", "study");
  if (!design.IsSequence()) ctx.fail(design, "design: expected a list of design variables");
  for (std::size_t i = 0; i < design.size(); ++i) s.design.push_back(design_variable(ctx, design[i], i, s.baseline));
  const YAML::Node evals = ctx.child(root, "evaluations", "study");
  if (!evals.IsMap()) ctx.fail(evals, "evaluations: expected a mapping of names to motions");
  std::set<std::string> names;
  for (const auto& kv : evals) {
    const std::string name = ctx.key(kv.first, "evaluations");
    if (!names.insert(name).second) ctx.fail(kv.first, fmt::format("evaluations.{} is given twice", name));
    s.evaluations.push_back(evaluation(ctx, name, kv.second, s.baseline));
  }
  const YAML::Node objs = ctx.child(root, "objectives", "study");
  if (!objs.IsSequence()) ctx.fail(objs, "objectives: expected a list");
  names.clear();
  std::map<std::string, std::size_t> curve_files;  // each objective's curves/ file, by name
  for (std::size_t i = 0; i < objs.size(); ++i) {
    s.objectives.push_back(objective(ctx, objs[i], i, s.evaluations));
    const std::string& name = s.objectives.back().name;
    if (!names.insert(name).second)
      ctx.fail(objs[i], fmt::format("objectives[{}]: the name '{}' is used twice", i, name));
    const auto [it, added] = curve_files.emplace(curve_file_name(name), i);
    if (!added)
      ctx.fail(objs[i], fmt::format("objectives[{}]: the name '{}' and objectives[{}]'s '{}' both write curves/{}", i,
                                    name, it->second, s.objectives[it->second].name, it->first));
  }
  if (root["constraints"]) read_constraints(ctx, root["constraints"], s);
  s.ga = ga_options(ctx, ctx.child(root, "ga", "study"));
  if (root["overall"]) s.ga.overall = overall(ctx, root["overall"], s.objectives);
  if (const YAML::Node p = root["packaging"]; p && !YAML::convert<bool>::decode(p, s.packaging))
    ctx.fail(p, "packaging: expected true (the model's packaging limits are hard constraints, the default) or false");
  if (root["polish"]) s.polish = polish_options(ctx, root["polish"]);
  s.evaluation.solver_tolerance = ctx.number_or(root, "solver_tolerance", "study", s.evaluation.solver_tolerance);
  try {
    s.evaluation.validate();
  } catch (const std::invalid_argument& e) {
    ctx.fail(root["solver_tolerance"], e.what());
  }
  if (root["normalize"]) {
    try {
      s.normalize = genetic::parse<study::Normalize>(ctx.text(root, "normalize", "study"), "normalize");
    } catch (const std::invalid_argument& e) {
      ctx.fail(root["normalize"], e.what());
    }
  }
  return s;
}

}  // namespace hardpoint::io
