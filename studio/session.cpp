#include "studio/session.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>

#include "kinematics/drawing.hpp"
#include "io/model_file.hpp"
#include "base/numbers.hpp"
#include "io/run_dir.hpp"   // region_json
#include "io/study_file.hpp"
#include "kinematics/registry.hpp"
#include "kinematics/solid_axle.hpp"
#include "report/channels.hpp"
#include "report/view3d.hpp"
#include "study/polish.hpp"   // overall_fitness

namespace hardpoint::studio {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

SweepSpec sweep(Motion m, double from, double to, double step) {
  SweepSpec s;
  s.swept = m;
  s.from = from, s.to = to, s.step = step;
  return s;
}

// One point of a model's hardpoints, as a key "<POINT>_<corner>" names it.
struct PointRef {
  Axle axle;
  Side side;
  std::string point;  // its name, as the axle's layout has it
};

std::optional<PointRef> find_point(const ModelSpec& spec, std::string_view key) {
  const auto cut = key.rfind('_');
  if (cut == std::string_view::npos) return std::nullopt;
  for (Corner c : kCorners)
    if (key.substr(cut + 1) == corner_name(c) && spec.has(axle_of(c)))
      if (spec.axle(axle_of(c)).layout().find(key.substr(0, cut)))
        return PointRef{axle_of(c), side_of(c), std::string(key.substr(0, cut))};
  return std::nullopt;
}

std::string key_of(const TypePoint& p, Corner c) { return fmt::format("{}_{}", p.name, corner_name(c)); }

double ground_z(const ModelSpec& spec) {
  return spec.axle(spec.has(Axle::Front) ? Axle::Front : Axle::Rear).wheel(Side::Left).vertical_offset;
}

// A coordinate triple from the request, or why not.
Vec3 coordinates(const json& value, const std::string& key) {
  if (!value.is_array() || value.size() != 3)
    throw RequestError(400, fmt::format("{}: expected [x, y, z] in mm", key));
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!value[i].is_number())
      throw RequestError(400, fmt::format("{} {}: expected a number, got {}", key, "xyz"[i], value[i].dump()));
    v[i] = value[i].get<double>();
    if (const std::string problem = number_problem(v[i]); !problem.empty())
      throw RequestError(400, fmt::format("{} {}: {}", key, "xyz"[i], problem));
    if (std::abs(v[i]) > kMaxCoordinate)
      throw RequestError(400, fmt::format("{} {}: {} mm is out of range (at most {} mm from the origin)", key, "xyz"[i],
                                          v[i], kMaxCoordinate));
  }
  return v;
}

std::string failures(const SweepResult& r) {
  std::string text;
  for (const auto& f : r.failures) text += (text.empty() ? "" : "; ") + f.message();
  return text;
}

// Every constraint of the study at a design, as `hardpoint evaluate` prints them: each with its
// value as a phrase and its violation (0: kept), the packaging parts beyond their limits, and
// whether every hard one is kept.
json constraints_json(const study::StudyProblem& p, std::span<const study::StudyProblem::Gene> genome) {
  json list = json::array(), packaging = json::array();
  const std::vector<std::string> names = p.constraint_names();
  if (names.empty()) return {{"list", list}, {"packaging", packaging}, {"feasible", true}};  // no sweeps again
  const std::vector<study::ConstraintValue> values = p.constraint_values(genome);
  bool feasible = true;
  for (std::size_t k = 0; k < names.size(); ++k) {
    feasible = feasible && !(p.hard(k) && values[k].violation > 0);
    list.push_back({{"name", names[k]}, {"hard", p.hard(k)}, {"value", values[k].value},
                    {"violation", values[k].violation}, {"text", p.describe(k, values[k])}});
  }
  for (const auto& [e, v] : p.packaging_violations(genome))
    packaging.push_back({{"evaluation", p.study().evaluations[e].name}, {"corner", corner_name(v.corner)},
                         {"parts", v.parts}, {"by", v.by}, {"text", p.describe(e, v)}});
  return {{"list", list}, {"packaging", packaging}, {"feasible", feasible}};
}

}  // namespace

std::vector<SweepSpec> default_sweeps() {
  return {sweep(Motion::Heave, -50, 50, 5), sweep(Motion::Roll, -1.5, 1.5, 0.25), sweep(Motion::Pitch, -1, 1, 0.25),
          sweep(Motion::Steer, -180, 180, 10)};
}

void SessionOptions::validate() const {
  if (sweeps.empty()) throw std::invalid_argument("sweeps: at least one");
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    sweeps[i].validate();
    for (std::size_t j = 0; j < i; ++j)
      if (sweeps[j].swept == sweeps[i].swept)
        throw std::invalid_argument(fmt::format("sweeps: {} is given twice", motion_name(sweeps[i].swept)));
  }
}

std::string encode(const Evaluation& e) {
  const std::string header = e.header.dump();
  const std::uint32_t n = std::uint32_t(header.size());
  const std::size_t start = (4 + header.size() + 7) / 8 * 8;
  std::string body(start + 8 * e.values.size(), ' ');
  static_assert(std::endian::native == std::endian::little, "the page reads little-endian numbers");
  std::memcpy(body.data(), &n, 4);
  std::memcpy(body.data() + 4, header.data(), header.size());
  std::memcpy(body.data() + start, e.values.data(), 8 * e.values.size());
  return body;
}

Session::Session(SessionOptions options) : options_(std::move(options)) {
  options_.validate();
  options_.model = fs::absolute(options_.model);
  if (options_.study) {
    problem_.emplace(io::read_study(*options_.study));
    regions_ = io::region_json(*problem_);
  }
  stamp_ = stamp();
  ModelSpec spec = io::read_model_spec(options_.model);
  try {
    accept(spec, evaluate_design(spec));
  } catch (const RequestError& e) {
    throw InputError(fmt::format("{}: {}", options_.model.string(), e.what()));
  }
}

Session::Stamp Session::stamp() const {
  std::error_code ec;
  Stamp s{fs::last_write_time(options_.model, ec), 0};
  s.size = fs::file_size(options_.model, ec);
  return ec ? Stamp{} : s;
}

Evaluation Session::evaluate_design(const ModelSpec& spec) const {
  Model model;
  try {
    model = build_model(spec);
  } catch (const ModelError& e) {
    throw RequestError(422, fmt::format("the design cannot be built: {}", e.what()));
  }
  Evaluation e;
  json sweeps = json::array();
  const SweepOptions opt;  // as `hardpoint simulate`: its solver, every column
  for (const SweepSpec& s : options_.sweeps) {
    const SweepResult r = run_sweep(model, s, opt);
    if (!r.complete())
      throw RequestError(422, fmt::format("the {} sweep cannot be completed: {}", motion_name(s.swept), failures(r)));
    json units = json::array();
    for (const Column& c : r.layout.ids) units.push_back(column_unit(c));
    sweeps.push_back({{"motion", motion_name(s.swept)}, {"label", report::input_label(s.swept)},
                      {"rows", r.rows}, {"offset", e.values.size()}, {"columns", r.layout.columns}, {"units", units}});
    e.values.insert(e.values.end(), r.values.begin(), r.values.end());
  }
  json points = json::object(), mirrors = json::object();
  for (Axle a : kAxles) {
    if (!spec.has(a)) continue;
    const AxleSpec& ax = spec.axle(a);
    for (const TypePoint& t : ax.layout().points) {
      for (Side side : {Side::Left, Side::Right}) {
        const std::string key = key_of(t, corner_of(a, side));
        if (side == Side::Right && !ax.right) {
          mirrors[key] = key_of(t, corner_of(a, Side::Left));
          continue;
        }
        const Vec3 p = at(ax.hardpoints(side), t.name);   // hardpoints() returns a copy
        points[key] = {p.x(), p.y(), p.z()};
      }
    }
  }
  e.header = {{"name", spec.name},
              {"file", options_.model.string()},
              {"ground_z", ground_z(spec)},
              {"points", points},
              {"mirrors", mirrors},
              {"animation", report::to_json(report::animation(static_geometry(model, "design"), {}))},
              {"sweeps", sweeps},
              {"study", study_json(spec)}};
  return e;
}

json Session::study_json(const ModelSpec& spec) const {
  if (!problem_) return nullptr;
  const study::Study& s = problem_->study();
  const auto genome = problem_->genome_of(spec);
  json regions = regions_;
  for (json& r : regions)
    for (std::size_t i = 0; i < s.design.size(); ++i) {
      const study::DesignVariable& v = s.design[i];
      const Corner c = corner_of(v.axle, v.symmetric ? Side::Left : v.side);
      if (r["point"] == v.name && r["axle"] == axle_name(v.axle) && r["corner"] == corner_name(c)) {
        r["hard"] = problem_->loci()[i].region.hard();
        r["violated"] = !problem_->loci()[i].region.allowed(genome[i]);
      }
    }
  json out = {{"file", fs::absolute(*options_.study).string()}, {"name", s.name}, {"regions", regions}};
  try {
    const std::vector<study::ObjectiveCurve> curves = problem_->curves(genome);
    std::vector<double> f;
    for (const auto& c : curves) f.push_back(c.fitness);
    const double overall = s.ga.overall(f);  // the study's way of combining them (eq. 31 by default)
    double sum = 0;
    for (double x : f) sum += x;
    json objectives = json::array();
    for (std::size_t i = 0; i < curves.size(); ++i) {
      const study::Objective& o = s.objectives[i];
      objectives.push_back({{"name", o.name},
                            {"motion", s.evaluations[o.evaluation].motion()},
                            {"channel", o.channel},
                            {"unit", column_unit(*find_column(o.channel))},
                            {"fitness", f[i]},
                            {"share", sum > 0 ? 100 * f[i] / sum : 0.0}});
    }
    out["objectives"] = objectives;
    out["overall"] = overall;
    out["constraints"] = constraints_json(*problem_, genome);
  } catch (const study::Infeasible& e) {
    out["error"] = fmt::format("the design cannot be evaluated under the study: {}", e.what());
  }
  return out;
}

void Session::accept(ModelSpec spec, Evaluation e) {
  design_ = std::move(spec);
  current_ = std::move(e);
  current_.header["revision"] = ++revision_;
  current_.header["file_error"] = file_error_;
}

const Evaluation& Session::evaluate(const json& request) {
  if (!request.is_object() || !request.contains("base") || !request["base"].is_number_unsigned() ||
      !request.contains("points") || !request["points"].is_object())
    throw RequestError(400, R"(expected {"base": revision, "points": {"<POINT>_<corner>": [x, y, z], ...}})");
  if (request["base"].get<std::uint64_t>() != revision_)
    throw RequestError(409, "the design was changed meanwhile (another tab, or the model file): the page now shows the current one");
  ModelSpec spec = design_;
  for (const auto& [key, value] : request["points"].items()) {
    const auto ref = find_point(spec, key);
    if (!ref) {
      // A solid axle's points are drawn (kinematics/drawing.hpp) but not edited here yet.
      for (Axle a : kAxles)
        if (const SolidAxleSpec* s = spec.axle(a).solid_axle.get();
            s && (key.ends_with(fmt::format("_{}", axle_name(a))) || key.ends_with(fmt::format("_{}", corner_name(corner_of(a, Side::Left)))) ||
                  key.ends_with(fmt::format("_{}", corner_name(corner_of(a, Side::Right))))))
          throw RequestError(400, fmt::format("{}: the {} axle is a {}: its points are drawn but not edited in the studio yet "
                                              "(edit them in the model file)",
                                              key, axle_name(a), axle_layout_name(s->links, s->lateral)));
      throw RequestError(400, fmt::format("unknown point '{}': not a point of this model", key));
    }
    const Vec3 v = coordinates(value, key);
    AxleSpec& ax = spec.axle(ref->axle);
    if (ref->side == Side::Left) at(ax.left, ref->point) = v;
    else if (ax.right) at(*ax.right, ref->point) = v;
    else at(ax.left, ref->point) = mirror(v);   // a symmetric axle: its left point, mirrored
  }
  accept(spec, evaluate_design(spec));
  return current_;
}

json Session::save(const json& request) {
  if (!request.is_object() || !request.contains("path") || !request["path"].is_string() ||
      request["path"].get<std::string>().empty())
    throw RequestError(400, R"(expected {"path": file, "overwrite": false})");
  const bool overwrite = request.contains("overwrite") && request["overwrite"].is_boolean() && request["overwrite"].get<bool>();
  fs::path target = request["path"].get<std::string>();
  if (target.is_relative()) target = options_.model.parent_path() / target;
  target = fs::weakly_canonical(target);
  const bool opened = target == fs::weakly_canonical(options_.model);
  if (!overwrite && fs::exists(target))
    throw RequestError(409, fmt::format("{} exists{}: tick overwrite to replace it", target.string(),
                                        opened ? " (it is the opened model file)" : ""));
  try {
    io::write_model_spec(design_, target);
  } catch (const IoError& e) {
    throw RequestError(500, e.what());
  }
  // The watcher would read the file just written back as a change: it is the current design.
  if (opened) stamp_ = stamp();
  return {{"saved", target.string()}};
}

bool Session::poll_file() {
  const Stamp now = stamp();
  if (now == stamp_) return false;
  stamp_ = now;
  try {
    ModelSpec spec = io::read_model_spec(options_.model);
    Evaluation e = evaluate_design(spec);
    file_error_.clear();
    accept(std::move(spec), std::move(e));
    return true;
  } catch (const RequestError& e) {
    file_error_ = fmt::format("{}: {}; the page keeps the last good design", options_.model.string(), e.what());
  } catch (const std::exception& e) {   // InputError, IoError: the file as it is on disk
    file_error_ = fmt::format("{}; the page keeps the last good design", e.what());
  }
  current_.header["file_error"] = file_error_;
  return false;
}

json Session::status() const { return {{"revision", revision_}, {"file_error", file_error_}}; }

}  // namespace hardpoint::studio
