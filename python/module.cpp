// The hardpoint Python module (docs/python.md). Bound at the level of files, sweeps and column
// tables (io/, kinematics/sweep.hpp, the optimize command), not of the solver's internals:
//   m = hardpoint.Model.load("examples/gt3/gt3.yaml"); m.check(); m.simulate("heave", -50, 50, 5)
//   hardpoint.optimize("study.yaml", out="runs/x", progress=print); hardpoint.evaluate("study.yaml")
//   s = hardpoint.Study.load("study.yaml"); s.evaluate_batch(X)   (outside optimizers)
// The GIL is released while C++ runs; C++ errors become Python exceptions with the same message.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "io/model_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"
#include "kinematics/forces.hpp"
#include "kinematics/sweep.hpp"
#include "study/load_cases.hpp"
#include "study/run.hpp"
#include "study/study.hpp"

namespace py = pybind11;

namespace hardpoint::python {
namespace {

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); }

// A study's warnings through Python's warnings (hardpoint.StudyWarning), where the CLI prints them.
PyObject* study_warning = nullptr;
void warn(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    if (PyErr_WarnEx(study_warning, w.c_str(), 2) != 0) throw py::error_already_set();
}

// `value` as a T, or TypeError naming `what` (pybind11's own says only "Unable to cast").
template <class T>
T cast(const py::handle& value, const std::string& what, const std::string& expected) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(what + ": expected " + expected + ", got " + std::string(py::repr(value)));
  }
}

// The study's problem, read and prepared without the GIL; a study that cannot be prepared names its file.
study::StudyProblem read_problem(const std::filesystem::path& file) {
  py::gil_scoped_release unlocked;
  try {
    return study::StudyProblem(io::read_study(file));
  } catch (const study::StudyError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

// The load on every wheel (docs/forces.md, "Loads"): a dict as one case of a load-case file,
// {'fl': {'Fx': .., 'Fz': .., 'Mz': .., 'wheel_centre': {'Fx': ..}}, ...} (N, N m; keys not
// given are 0) for every corner the model has and no other; a load-case file's path and `name`
// one of its cases (needed when it has several), as simulate --case FILE --case-name; or a
// named steady-state case ('cornering', ...) with `conditions` its options (the CLI's
// --lateral-g ... as lateral_g ...).
py::dict as_dict(const py::handle& value, const std::string& what, const std::string& expected) {
  if (!py::isinstance<py::dict>(value)) throw py::type_error(what + ": expected " + expected + ", got " + std::string(py::repr(value)));
  return py::reinterpret_borrow<py::dict>(value);
}

std::array<WheelLoad, 4> wheel_loads(const Model& model, const py::object& load, const py::object& name,
                                     const py::dict& conditions) {
  if (py::isinstance<py::str>(load) || py::isinstance(load, py::module_::import("os").attr("PathLike"))) {
    study::LoadCaseRequest a;
    a.cases = load.cast<std::filesystem::path>().string();
    for (const auto& [key, value] : conditions) {
      const std::string k = py::str(key), what = "conditions['" + k + "']";
      if (k == "inboard_brakes") {
        a.inboard_brakes = cast<bool>(value, what, "True or False");
        continue;
      }
      const double v = cast<double>(value, what, "a number");
      // The CLI's checks of the same options.
      const bool share = k == "downforce_front" || k == "lltd_front", positive = k == "vertical_g";
      const bool non_negative = k == "speed" || k == "cla" || k == "air_density";
      if (!std::isfinite(v) || (share && !(v >= 0 && v <= 1)) || (positive && !(v > 0)) || (non_negative && !(v >= 0)))
        throw py::value_error(what + ": expected " +
                              (share ? "a share, 0..1" : positive ? "a positive number" : non_negative ? "a number >= 0" : "a finite number") +
                              ", got " + std::string(py::repr(value)));
      if (k == "lateral_g") a.lateral_g = v;
      else if (k == "longitudinal_g") a.longitudinal_g = v;
      else if (k == "vertical_g") a.vertical_g = v;
      else if (k == "lltd_front") a.lltd_front = v;
      else if (k == "speed") a.manoeuvre.speed = v;
      else if (k == "cla") a.manoeuvre.cla = v;
      else if (k == "downforce_front") a.manoeuvre.downforce_front = v;
      else if (k == "air_density") a.manoeuvre.air_density = v;
      else
        throw py::key_error("conditions: unknown key '" + k + "' (expected lateral_g, longitudinal_g, vertical_g, speed, "
                            "cla, downforce_front, air_density, lltd_front, inboard_brakes)");
    }
    std::vector<LoadCase> cases;
    {
      py::gil_scoped_release unlocked;
      cases = study::load_cases(model, model.spec.name, a);
    }
    if (conditions.size() && cases.size() != 1) throw py::type_error("conditions: only with a named case");
    const std::string wanted = name.is_none() ? "" : cast<std::string>(name, "case", "a case name (str)");
    std::string names;
    for (const LoadCase& c : cases) {
      if (c.name == wanted || (wanted.empty() && cases.size() == 1)) return c.wheel;
      names += (names.empty() ? "" : ", ") + c.name;
    }
    throw InputError(a.cases + ": " + (wanted.empty() ? "give one of its cases with case=" : "no case '" + wanted + "'") +
                     " (it has: " + names + ")");
  }
  if (!name.is_none()) throw py::type_error("case: only with a load-case file's path as the load");
  if (conditions.size()) throw py::type_error("conditions: only with a named case");
  const auto corners = as_dict(load, "load", "a dict of the corners' loads or a load-case file's path");
  static const std::array<std::string, 3> kForce{"Fx", "Fy", "Fz"}, kMoment{"Mx", "My", "Mz"};
  auto index = [](const std::array<std::string, 3>& names, const std::string& k) {
    return int(std::find(names.begin(), names.end(), k) - names.begin());  // 3: none of them
  };
  auto number = [](const py::handle& v, const std::string& what) {
    const double x = cast<double>(v, what, "a number");
    if (!std::isfinite(x)) throw py::value_error(what + ": expected a finite number, got " + std::string(py::repr(v)));
    return x;
  };
  std::string has;
  for (Corner c : kCorners)
    if (model.has(axle_of(c))) has += (has.empty() ? "" : ", ") + std::string(corner_name(c));
  std::array<WheelLoad, 4> out{};
  std::array<bool, 4> given{};
  for (const auto& [key, value] : corners) {
    const std::string corner = py::str(key), what = "load['" + corner + "']";
    std::optional<Corner> c;
    for (Corner k : kCorners)
      if (corner_name(k) == corner && model.has(axle_of(k))) c = k;
    if (!c) throw py::key_error("load: '" + corner + "' is not a corner of the model (it has: " + has + ")");
    WheelLoad& w = out[std::size_t(*c)];
    given[std::size_t(*c)] = true;
    for (const auto& [k_, v] : as_dict(value, what, "a dict of Fx, Fy, Fz, Mx, My, Mz, wheel_centre")) {
      const std::string k = py::str(k_), at = what + "['" + k + "']";
      if (k == "wheel_centre") {
        for (const auto& [ck_, cv] : as_dict(v, at, "a dict of Fx, Fy, Fz")) {
          const std::string ck = py::str(ck_);
          const int i = index(kForce, ck);
          if (i == 3) throw py::key_error(at + ": unknown key '" + ck + "' (expected Fx, Fy, Fz)");
          w.centre_force[i] = number(cv, at + "['" + ck + "']");
        }
      } else if (const int i = index(kForce, k); i < 3) {
        w.force[i] = number(v, at);
      } else if (const int j = index(kMoment, k); j < 3) {
        w.moment[j] = number(v, at);
      } else {
        throw py::key_error(what + ": unknown key '" + k + "' (expected Fx, Fy, Fz, Mx, My, Mz, wheel_centre)");
      }
    }
  }
  for (Corner c : kCorners)
    if (model.has(axle_of(c)) && !given[std::size_t(c)])
      throw py::key_error("load: no load for corner '" + std::string(corner_name(c)) +
                          "' (give every corner the model has, {} for none: " + has + ")");
  return out;
}

// A sweep as named columns: the CSV's header names, one numpy array (one value per solved
// step) each, and the unit of each.
struct Table {
  std::string motion;
  std::vector<std::string> columns;
  std::vector<std::string> unit_of;  // per column, from the channel registry
  std::size_t rows = 0;
  std::vector<double> values;  // row-major, as SweepResult
  std::vector<std::string> failures;

  explicit Table(const SweepResult& r, std::string motion_name)
      : motion(std::move(motion_name)), columns(r.layout.columns), rows(r.rows), values(r.values) {
    for (const SweepFailure& f : r.failures) failures.push_back(f.message());
    for (const Column& c : r.layout.ids) unit_of.emplace_back(column_unit(c));
  }
  py::array_t<double> column(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw py::key_error("no column '" + name + "' in this " + motion + " sweep");
    const std::size_t c = static_cast<std::size_t>(it - columns.begin()), width = columns.size();
    py::array_t<double> out(static_cast<py::ssize_t>(rows));
    auto view = out.mutable_unchecked<1>();
    for (std::size_t i = 0; i < rows; ++i) view(py::ssize_t(i)) = values[i * width + c];
    return out;
  }
  py::dict units() const {
    py::dict d;
    for (std::size_t i = 0; i < columns.size(); ++i) d[py::str(columns[i])] = unit_of[i];
    return d;
  }
  py::dict arrays() const {
    py::dict d;
    for (const auto& c : columns) d[py::str(c)] = column(c);
    return d;
  }
};

// An immutable model; assigning `points` builds a new one from the edited description.
class PyModel {
 public:
  static PyModel load(const std::filesystem::path& file) {
    py::gil_scoped_release unlocked;
    return PyModel(std::make_shared<const Model>(io::load_model(file)));
  }
  // A model of a spec (a study's design), built without the GIL.
  static PyModel of(const ModelSpec& spec) {
    py::gil_scoped_release unlocked;
    return PyModel(std::make_shared<const Model>(build_model(spec)));
  }

  std::string name() const { return model_->spec.name; }

  // Every method that releases the GIL works on its own reference to the model, taken with the
  // GIL held: an assignment to `points` from another thread meanwhile replaces model_ but
  // cannot free the model in use.
  py::dict check() const {
    const std::shared_ptr<const Model> model = model_;
    SweepResult r;
    {
      py::gil_scoped_release unlocked;
      r = static_position(*model);
    }
    py::dict d;
    for (std::size_t c = 1; c < r.layout.columns.size(); ++c) d[py::str(r.layout.columns[c])] = r.at(0, c);
    return d;
  }

  Table simulate(const std::string& motion, double from, double to, double step, const py::dict& hold,
                 bool positions, const py::object& roll_axis, const py::object& pitch_axis, const py::object& load,
                 const py::object& case_name, const py::dict& conditions) const {
    SweepSpec spec;
    motion_axis(roll_axis, "roll_axis", spec.roll_axis, spec.instant_roll);
    motion_axis(pitch_axis, "pitch_axis", spec.pitch_axis, spec.instant_pitch);
    spec.swept = motion_of(motion);
    spec.from = from;
    spec.to = to;
    spec.step = step;
    for (const auto& [key, value] : hold) {
      const std::string held = py::str(key);
      const Motion m = motion_of(held);
      if (m == spec.swept) throw py::value_error("hold: '" + held + "' is the swept motion");
      spec.held[m] = cast<double>(value, "hold['" + held + "']", "a number");
    }
    SweepOptions options;
    options.positions = positions;
    const std::shared_ptr<const Model> model = model_;
    if (!load.is_none()) options.load = wheel_loads(*model, load, case_name, conditions);
    else if (!case_name.is_none() || conditions.size()) throw py::type_error("case, conditions: only with a load");
    py::gil_scoped_release unlocked;
    spec.validate();
    const SweepResult r = run_sweep(*model, spec, options);
    return Table(r, motion);
  }

  // The member forces at a pose, as `hardpoint forces` (docs/forces.md): by corner, each
  // member's axial force (N, tension positive), each pickup's reaction on the chassis (N,
  // ground frame) and a U-bar's torque on this side's arm (N m).
  py::dict forces(const py::object& load, const py::object& case_name, const py::dict& conditions, const py::dict& pose) const {
    const std::shared_ptr<const Model> model = model_;
    const std::array<WheelLoad, 4> loads = wheel_loads(*model, load, case_name, conditions);
    MotionState state;
    for (const auto& [key, value] : pose) {
      const std::string name = py::str(key);
      state[motion_of(name)] = cast<double>(value, "pose['" + name + "']", "a number");
    }
    SolvedCar car;
    std::array<CornerForces, 4> f;
    {
      py::gil_scoped_release unlocked;
      car = solve_car(*model, state);
      if (!car.failure) f = car_forces(*model, car, loads);
    }
    if (car.failure)
      throw InputError("the pose cannot be solved: corner " + std::string(corner_name(car.failure->corner)) +
                       " could not be assembled: " + std::string(describe(car.failure->status)));
    py::dict out;
    for (Corner c : kCorners) {
      if (!model->has(axle_of(c))) continue;
      const CornerForces& k = f[std::size_t(c)];
      if (!k.problem.empty())
        throw InputError("corner " + std::string(corner_name(c)) + ": the pose cannot carry the load: " + std::string(k.problem));
      py::dict members, pickups, corner;
      for (const MemberForce& m : k.members) members[py::str(std::string(m.name))] = m.force;
      for (const PickupForce& p : k.pickups)
        pickups[py::str(std::string(p.name))] = py::make_tuple(p.force.x(), p.force.y(), p.force.z());
      const WheelLoad& w = loads[std::size_t(c)];
      corner["load"] = py::dict(py::arg("Fx") = w.force.x(), py::arg("Fy") = w.force.y(), py::arg("Fz") = w.force.z(),
                                py::arg("Mx") = w.moment.x(), py::arg("My") = w.moment.y(), py::arg("Mz") = w.moment.z(),
                                py::arg("wheel_centre") = py::dict(py::arg("Fx") = w.centre_force.x(),
                                                                   py::arg("Fy") = w.centre_force.y(),
                                                                   py::arg("Fz") = w.centre_force.z()));
      corner["members"] = members;
      corner["pickups"] = pickups;
      if (model->spec.axle(axle_of(c)).bar.type == BarSpec::Type::UBar) corner["bar_torque"] = k.bar_torque;
      if (model->spec.axle(axle_of(c)).actuation.torsion_bar) corner["torsion_bar_torque"] = k.torsion_bar_torque;
      if (model->spec.axle(axle_of(c)).third_spring.kind() == ThirdSpring::Rockers) corner["third_spring"] = k.third_spring;
      out[py::str(std::string(corner_name(c)))] = corner;
    }
    return out;
  }

  // roll_axis / pitch_axis as simulate --roll-axis / --pitch-axis: None (the default axis),
  // "instant", or a fixed axis ((x, y, z), (dx, dy, dz)).
  static void motion_axis(const py::object& o, const std::string& name, std::optional<Axis>& fixed, bool& instant) {
    const std::string expected = name + ": expected 'instant' or ((x, y, z), (dx, dy, dz))";
    if (o.is_none()) return;
    if (py::isinstance<py::str>(o)) {
      if (o.cast<std::string>() != "instant") throw py::value_error(expected + ", got '" + o.cast<std::string>() + "'");
      instant = true;
      return;
    }
    try {
      const auto [p, d] = o.cast<std::pair<std::array<double, 3>, std::array<double, 3>>>();
      fixed = Axis{Vec3(p[0], p[1], p[2]), Vec3(d[0], d[1], d[2])};
    } catch (const py::cast_error&) {
      throw py::value_error(expected);
    }
  }

  // Keys as the study's design variables: CHAS_LowFor_front for a symmetric axle (the right
  // side mirrors the left); CHAS_LowFor_front_left and _right on an asymmetric one.
  py::dict points() const {
    py::dict d;
    for (const auto& [key, where] : keys(model_->spec)) {
      const Vec3 v = at(hardpoints(model_->spec, where), where.point);
      d[py::str(key)] = py::make_tuple(v.x(), v.y(), v.z());
    }
    return d;
  }

  // Updates the points named in `changes` (keys exactly as points()); the others stay. Every
  // coordinate must be a finite number, as in a model file.
  void set_points(const py::dict& changes) {
    ModelSpec spec = model_->spec;
    const auto known = keys(spec);
    for (const auto& [key, value] : changes) {
      const std::string k = py::str(key);
      const auto it = std::find_if(known.begin(), known.end(), [&](const auto& e) { return e.first == k; });
      if (it == known.end())
        throw py::key_error("points: no point '" + k + "' in this model; its keys are those of Model.points");
      const std::string what = "points['" + k + "']";
      const auto xyz = cast<std::vector<double>>(value, what, "(x, y, z) numbers");
      if (xyz.size() != 3) throw py::value_error(what + ": expected (x, y, z), got " + std::to_string(xyz.size()) + " values");
      for (double c : xyz)
        if (!std::isfinite(c)) throw py::value_error(what + ": expected finite coordinates (mm), got " + std::string(py::str(value)));
      at(hardpoints(spec, it->second), it->second.point) = Vec3(xyz[0], xyz[1], xyz[2]);
    }
    std::shared_ptr<const Model> built;
    {
      py::gil_scoped_release unlocked;
      built = std::make_shared<const Model>(build_model(spec));
    }
    model_ = std::move(built);  // with the GIL held: see check()
  }

  void save(const std::filesystem::path& file) const {
    const std::shared_ptr<const Model> model = model_;
    py::gil_scoped_release unlocked;
    io::write_model_spec(model->spec, file);
  }

  const ModelSpec& spec() const { return model_->spec; }

  // Pickled as its model file's text.
  std::string text() const { return io::model_text(model_->spec); }
  static PyModel from_text(const std::string& text) {
    py::gil_scoped_release unlocked;
    return PyModel(std::make_shared<const Model>(build_model(io::read_model_text(text, "pickled model"))));
  }

 private:
  explicit PyModel(std::shared_ptr<const Model> m) : model_(std::move(m)) {}

  static Motion motion_of(const std::string& name) {
    const auto m = motion_from_name(name);
    if (!m) throw py::value_error("unknown motion '" + name + "' (expected heave, roll, pitch or steer)");
    return *m;
  }
  // Where a key's point is: axle, side (a symmetric axle's left stands for both) and point.
  struct Where {
    Axle axle;
    bool right;
    std::string_view point;  // its name (the layout's)
  };
  // Every key of spec's points, in order: the points of each axle's type, actuation and bar.
  static std::vector<std::pair<std::string, Where>> keys(const ModelSpec& spec) {
    std::vector<std::pair<std::string, Where>> out;
    for (Axle a : {Axle::Front, Axle::Rear}) {
      if (!spec.has(a)) continue;
      const AxleSpec& axle = spec.axle(a);
      for (const TypePoint& t : axle.layout().points) {
        const std::string key = std::string(t.name) + "_" + std::string(axle_name(a));
        if (!axle.right) {
          out.push_back({key, {a, false, t.name}});
        } else {
          out.push_back({key + "_left", {a, false, t.name}});
          out.push_back({key + "_right", {a, true, t.name}});
        }
      }
    }
    return out;
  }
  static const Hardpoints& hardpoints(const ModelSpec& spec, const Where& w) {
    const AxleSpec& axle = spec.axle(w.axle);
    return w.right ? *axle.right : axle.left;
  }
  static Hardpoints& hardpoints(ModelSpec& spec, const Where& w) {
    return const_cast<Hardpoints&>(hardpoints(std::as_const(spec), w));
  }

  std::shared_ptr<const Model> model_;
};

py::dict log_row(const genetic::GenerationLog& r) {
  py::dict d;
  d["generation"] = r.generation;
  d["evaluations"] = r.evaluations;
  d["failed_evaluations"] = r.failed_evaluations;
  d["feasible"] = r.feasible;
  d["rank1_size"] = r.rank1_size;
  d["best_fitness"] = r.best_fitness;
  d["mean_fitness"] = r.mean_fitness;
  d["fitness_std"] = r.fitness_std;
  d["selection_pressure"] = r.selection_pressure;
  d["elapsed_seconds"] = r.elapsed_seconds;
  return d;
}

// hardpoint optimize, without the progress line or signal handlers: progress(row) is called
// after every generation and returning False stops the run (written, resumable), as does
// Ctrl-C, which then raises KeyboardInterrupt.
py::dict optimize(const std::filesystem::path& study, const std::filesystem::path& out, const std::filesystem::path& resume,
                  const py::object& progress, std::optional<std::size_t> threads,
                  std::optional<std::size_t> generations, std::optional<std::size_t> population,
                  std::optional<std::size_t> evaluations, std::optional<std::uint64_t> seed,
                  std::optional<double> time_limit, bool no_polish) {
  study::RunOptions a;
  a.resume = !resume.empty();
  a.study_file = study;
  a.dir = a.resume ? resume : out;
  a.overrides = {threads, population, generations, evaluations, seed, time_limit, std::nullopt};
  if (no_polish) a.overrides.polish = false;
  study::RunCallbacks callbacks;
  std::optional<py::error_already_set> raised;
  callbacks.note = [&](const std::string& text) {  // the study's warnings as Python warnings; the rest is quiet
    if (!text.starts_with("warning: ")) return;
    py::gil_scoped_acquire locked;
    if (PyErr_WarnEx(study_warning, text.c_str() + 9, 1) != 0 && !raised) raised.emplace();
  };
  callbacks.on_generation = [&](const genetic::GenerationLog& row) {
    py::gil_scoped_acquire locked;
    if (raised) return false;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (progress.is_none()) return true;
      const py::object more = progress(log_row(row));
      return more.is_none() || more.cast<bool>();
    } catch (py::error_already_set& e) {
      raised = std::move(e);
      return false;
    }
  };
  study::RunSummary o;
  {
    py::gil_scoped_release unlocked;
    o = study::run(a, callbacks);
  }
  if (raised) throw std::move(*raised);
  py::dict d;
  d["study"] = o.study_name;
  d["dir"] = o.dir.string();
  d["generations"] = o.ga.generations;
  d["evaluations"] = o.ga.evaluations;
  d["failed_evaluations"] = o.ga.failed_evaluations;
  d["wall_seconds"] = o.ga.wall_seconds;
  d["best_fitness"] = o.best_fitness;
  d["convergence_generation"] = o.convergence_generation;
  d["complete"] = o.complete;
  d["feasible"] = o.feasible;
  if (o.polish) {
    py::dict p;
    p["evaluations"] = o.polish->evaluations;
    p["failed_evaluations"] = o.polish->failed;
    p["wall_seconds"] = o.polish->wall_seconds;
    p["before"] = o.polish->before;
    p["after"] = o.polish->after;
    d["polish"] = p;
  }
  return d;
}

// A design (the study's baseline, or the points of `model`) scored by the study's
// objectives: each objective's fitness and curves, and the overall fitness (their mean).
py::dict evaluate(const std::filesystem::path& study_file, const std::optional<std::filesystem::path>& model) {
  std::vector<study::ObjectiveCurve> curves;
  std::vector<std::string> names;
  const study::StudyProblem problem = read_problem(study_file);
  warn(problem.warnings());
  {
    py::gil_scoped_release unlocked;
    const auto genome = model ? problem.genome_of(io::read_model_spec(*model)) : problem.baseline_genome();
    curves = problem.curves(genome);
    for (const auto& o : problem.study().objectives) names.push_back(o.name);
  }
  py::dict objectives, curve_dict;
  double sum = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    objectives[py::str(names[i])] = c.fitness;
    sum += c.fitness;
    py::dict cd;
    cd["input"] = array(c.input);
    cd["output"] = array(c.output);
    cd["target"] = array(c.target);
    cd["weight"] = array(c.weight);
    curve_dict[py::str(names[i])] = cd;
  }
  py::dict d;
  d["objectives"] = objectives;
  d["overall"] = sum / double(std::max<std::size_t>(curves.size(), 1));
  d["curves"] = curve_dict;
  return d;
}

// A study for optimizers outside hardpoint (scipy, pymoo, nevergrad): its design variables as
// one vector x of 3 coordinates (mm) per point, in the study's order; each design scored by the
// study's objectives (eq. 30), their overall fitness (eq. 31 or the study's `overall`), how far
// it breaks each hard constraint (0: kept; what the GA ranks by) and how far each point lies
// outside its region (mm: 0 inside). Read once; evaluations release the GIL.
class PyStudy {
 public:
  explicit PyStudy(study::StudyProblem problem) : problem_(std::move(problem)) {}

  static std::shared_ptr<PyStudy> load(const std::filesystem::path& file) {
    auto s = std::make_shared<PyStudy>(read_problem(file));
    warn(s->problem_.warnings());
    return s;
  }

  const study::StudyProblem& problem() const { return problem_; }
  std::size_t dimension() const { return 3 * problem_.loci().size(); }

  std::vector<std::string> points() const {
    std::vector<std::string> k;
    for (const auto& l : problem_.loci()) k.push_back(l.key);
    return k;
  }
  std::vector<std::string> variables() const {
    std::vector<std::string> v;
    for (const auto& l : problem_.loci())
      for (const char* c : {"_x", "_y", "_z"}) v.push_back(l.key + c);
    return v;
  }
  std::vector<std::string> objectives() const {
    std::vector<std::string> n;
    for (const auto& o : problem_.study().objectives) n.push_back(o.name);
    return n;
  }
  // The hard constraints' names, in the order of evaluate()'s "constraints": the study's, then
  // the model's packaging.
  std::vector<std::string> constraints() const {
    const auto all = problem_.constraint_names();
    std::vector<std::string> hard;
    for (std::size_t k = 0; k < all.size(); ++k)
      if (problem_.hard(k)) hard.push_back(all[k]);
    return hard;
  }
  // (dimension, 2): each coordinate's lower and upper bound (its region's bounding box).
  py::array_t<double> bounds() const {
    py::array_t<double> b({py::ssize_t(dimension()), py::ssize_t(2)});
    auto v = b.mutable_unchecked<2>();
    for (std::size_t i = 0; i < problem_.loci().size(); ++i)
      for (std::size_t c = 0; c < 3; ++c) {
        v(py::ssize_t(3 * i + c), 0) = problem_.loci()[i].region.lower()[c];
        v(py::ssize_t(3 * i + c), 1) = problem_.loci()[i].region.upper()[c];
      }
    return b;
  }
  py::list regions() const {
    py::list out;
    const auto shape = [](const genetic::Shape<3>& sh) {
      const auto [kind, numbers] = io::shape_numbers(sh);
      py::dict d;
      d["type"] = kind;
      d["numbers"] = array(numbers);
      return d;
    };
    for (const auto& l : problem_.loci()) {
      py::dict d = shape(l.region.shape());
      d["point"] = l.key;
      d["hard"] = l.region.hard();
      py::list ex;
      for (const auto& e : l.region.exclusions()) ex.append(shape(e));
      d["exclusions"] = ex;
      out.append(d);
    }
    return out;
  }
  py::array_t<double> baseline() const { return vector_of(problem_.baseline_genome()); }

  // x of a model file's (or a Model's) design-variable points.
  py::array_t<double> design_vector(const py::object& model) const {
    if (py::isinstance<PyModel>(model)) return vector_of(problem_.genome_of(model.cast<const PyModel&>().spec()));
    const auto file = cast<std::filesystem::path>(model, "design_vector", "a model file's path or a Model");
    std::vector<genetic::Gene<3>> genome;
    {
      py::gil_scoped_release unlocked;
      genome = problem_.genome_of(io::read_model_spec(file));
    }
    return vector_of(genome);
  }
  // The baseline with x's points: a Model (design()) or a model file (save_design()).
  PyModel design(const py::object& x) const { return PyModel::of(spec_of(x)); }
  void save_design(const py::object& x, const std::filesystem::path& file) const {
    ModelSpec spec = spec_of(x);
    spec.name = problem_.study().baseline.name + " — a design of " + problem_.study().name;
    py::gil_scoped_release unlocked;
    io::write_model_spec(spec, file);
  }

  // One design: {"objectives": array, "overall": float, "constraints": array, "regions": array,
  // "feasible": bool}. A design that cannot be swept has infinite objectives, overall and
  // constraints; one that breaks a hard constraint is scored all the same. Feasible: swept and
  // every hard constraint kept (as hardpoint evaluate says it).
  py::dict evaluate(const py::object& x) {
    const auto genome = genome_of(x);
    std::vector<double> f(problem_.objective_count()), c(problem_.constraint_count()), r(problem_.loci().size());
    bool swept = false;
    {
      py::gil_scoped_release unlocked;
      const std::lock_guard lock(single_);
      if (!workspace_) workspace_.emplace(problem_.make_workspace());
      swept = genetic::evaluate_one(problem_, std::span(genome), *workspace_, std::span(f), std::span(c)) ==
              genetic::failure::none;
      outside(genome, r);
    }
    py::dict d;
    d["objectives"] = array(f);
    d["overall"] = overall(f, swept);
    d["feasible"] = kept(c, swept);
    d["constraints"] = array(c);
    d["regions"] = array(r);
    return d;
  }

  // N designs (rows of X) on `threads` threads (default: every core): the same keys, as arrays
  // of N rows.
  py::dict evaluate_batch(const py::array_t<double, py::array::c_style | py::array::forcecast>& X,
                          std::optional<std::size_t> threads) {
    if (X.ndim() != 2 || std::size_t(X.shape(1)) != dimension())
      throw py::value_error("evaluate_batch: expected an array of shape (N, " + std::to_string(dimension()) + "), got " +
                            shape_text(X));
    const std::size_t n = std::size_t(X.shape(0)), m = problem_.objective_count(), p = problem_.loci().size(),
                      k = problem_.constraint_count();
    std::vector<genetic::Gene<3>> genes(n * p);
    std::memcpy(genes.data(), X.data(), n * dimension() * sizeof(double));
    for (double v : std::span<const double>(X.data(), n * dimension()))
      if (!std::isfinite(v)) throw py::value_error("evaluate_batch: X has a coordinate that is not finite");
    const std::size_t t = threads.value_or(std::max(1u, std::thread::hardware_concurrency()));
    if (t < 1 || t > 1024) throw py::value_error("evaluate_batch: threads must be 1 to 1024, got " + std::to_string(t));
    py::array_t<double> objectives({py::ssize_t(n), py::ssize_t(m)});
    py::array_t<double> overalls{py::ssize_t(n)};
    py::array_t<double> constraint({py::ssize_t(n), py::ssize_t(k)});
    py::array_t<double> region({py::ssize_t(n), py::ssize_t(p)});
    py::array_t<bool> feasible{py::ssize_t(n)};
    double *f = objectives.mutable_data(), *o = overalls.mutable_data(), *c = constraint.mutable_data(),
           *r = region.mutable_data();
    bool* ok_out = feasible.mutable_data();
    std::vector<std::uint8_t> swept(n);
    {
      py::gil_scoped_release unlocked;
      const std::lock_guard lock(batch_);
      if (!threads_ || threads_count_ != t) threads_.emplace(problem_, t), threads_count_ = t;
      threads_->evaluate({p, m, genes, std::span<double>(f, n * m), swept, {}, k, std::span<double>(c, n * k)});
      for (std::size_t i = 0; i < n; ++i) {
        o[i] = overall(std::span<const double>(f + i * m, m), swept[i]);
        ok_out[i] = kept(std::span<double>(c + i * k, k), swept[i]);
        outside(std::span<const genetic::Gene<3>>(genes).subspan(i * p, p), std::span<double>(r + i * p, p));
      }
    }
    py::dict d;
    d["objectives"] = objectives;
    d["overall"] = overalls;
    d["feasible"] = feasible;
    d["constraints"] = constraint;
    d["regions"] = region;
    return d;
  }

 private:
  static std::string shape_text(const py::array& a) {
    std::string t = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) t += (i ? ", " : "") + std::to_string(a.shape(i));
    return t + (a.ndim() == 1 ? ",)" : ")");
  }
  static py::array_t<double> vector_of(const std::vector<genetic::Gene<3>>& genome) {
    return py::array_t<double>(py::ssize_t(3 * genome.size()), genome.data()->data());
  }
  std::vector<genetic::Gene<3>> genome_of(const py::object& x) const {
    const auto a = cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(x, "x", "a design vector of numbers");
    if (a.ndim() != 1 || std::size_t(a.shape(0)) != dimension())
      throw py::value_error("x: expected a vector of " + std::to_string(dimension()) + " coordinates (3 per point of " +
                            "Study.points), got shape " + shape_text(a));
    std::vector<genetic::Gene<3>> g(problem_.loci().size());
    for (std::size_t i = 0; i < dimension(); ++i) {
      if (!std::isfinite(a.data()[i])) throw py::value_error("x[" + std::to_string(i) + "] (" + variables()[i] + ") is not finite");
      g[i / 3][i % 3] = a.data()[i];
    }
    return g;
  }
  ModelSpec spec_of(const py::object& x) const { return problem_.design(genome_of(x)); }
  double overall(std::span<const double> f, bool swept) const {
    return swept ? problem_.study().ga.overall(f) : genetic::infinity;
  }
  // Every hard constraint kept. The violations are made >= 0 on the way (a packaging check
  // gives the GA its margin, negative when kept).
  static bool kept(std::span<double> violations, bool swept) {
    bool all = swept;
    for (double& v : violations) v = std::max(v, 0.0), all = all && v == 0;
    return all;
  }
  // How far each point lies outside its region (or inside an exclusion), mm.
  void outside(std::span<const genetic::Gene<3>> genome, std::span<double> c) const {
    for (std::size_t i = 0; i < genome.size(); ++i) {
      const auto& region = problem_.loci()[i].region;
      const auto q = region.nearest(genome[i]);
      c[i] = std::hypot(q[0] - genome[i][0], q[1] - genome[i][1], q[2] - genome[i][2]);
    }
  }

  study::StudyProblem problem_;
  std::mutex single_, batch_;  // one evaluate() and one evaluate_batch() at a time
  std::optional<study::StudyProblem::Workspace> workspace_;
  std::optional<genetic::ThreadEvaluator<study::StudyProblem>> threads_;
  std::size_t threads_count_ = 0;
};

}  // namespace
}  // namespace hardpoint::python

PYBIND11_MODULE(hardpoint, m) {
  using namespace hardpoint;
  using namespace hardpoint::python;
  m.doc() = "hardpoint: suspension kinematics and optimization (docs/python.md)";
  m.attr("__version__") = HARDPOINT_VERSION;
  // The CLI's error kinds (base/errors.hpp: exit status 1, 2, 3, 4) as exception classes, told
  // apart by the same error_kind(); pybind11's own (KeyError, ...) and Python's pass through.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<Incomplete> incomplete(m, "Incomplete", PyExc_RuntimeError);
  static py::exception<IoError> io_error(m, "IoError", PyExc_OSError);
  static py::exception<std::logic_error> internal_error(m, "InternalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const py::error_already_set&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const std::exception& e) {
      switch (error_kind(e)) {
        case ErrorKind::bad_input: input_error(e.what()); return;
        case ErrorKind::incomplete: incomplete(e.what()); return;
        case ErrorKind::io_failure: io_error(e.what()); return;
        case ErrorKind::internal: internal_error(error_message(e).c_str()); return;
      }
    }
  });
  // Registered after it, so tried first: kinds of those above.
  py::register_exception<ModelError>(m, "ModelError", input_error.ptr());
  // A design that cannot be swept: bad input, as `hardpoint evaluate` says it (exit 1).
  py::register_exception<study::Infeasible>(m, "Infeasible", input_error.ptr());
  study_warning = PyErr_NewExceptionWithDoc("hardpoint.StudyWarning", "A study's warning (e.g. a region that misses its baseline point)",
                                            PyExc_UserWarning, nullptr);
  m.attr("StudyWarning") = py::handle(study_warning);

  py::class_<Table>(m, "SweepResult", "A sweep: one numpy array per column (the CSV's names), units in `units`")
      .def_readonly("motion", &Table::motion)
      .def_readonly("columns", &Table::columns)
      .def_readonly("failures", &Table::failures, "why the sweep stopped early, if it did")
      .def_property_readonly("complete", [](const Table& t) { return t.failures.empty(); })
      .def_property_readonly("units", &Table::units, "column -> unit (mm, deg, %, -)")
      .def("__getitem__", &Table::column)
      .def("__contains__", [](const Table& t, const std::string& c) {
        return std::find(t.columns.begin(), t.columns.end(), c) != t.columns.end();
      })
      .def("__len__", [](const Table& t) { return t.rows; })
      .def("keys", [](const Table& t) { return t.columns; })
      .def("to_dict", &Table::arrays, "column -> numpy array")
      .def("to_pandas", [](const Table& t) {
        return py::module_::import("pandas").attr("DataFrame")(t.arrays(), py::arg("columns") = t.columns);
      }, "a pandas DataFrame (needs pandas)");

  py::class_<PyModel>(m, "Model", "A vehicle model read from a model file (docs/model.md)")
      .def_static("load", &PyModel::load, py::arg("path"))
      .def_property_readonly("name", &PyModel::name)
      .def("check", &PyModel::check, "the static position's channels: column -> value")
      .def("simulate", &PyModel::simulate, py::arg("motion"), py::arg("start"), py::arg("stop"), py::arg("step"),
           py::arg("hold") = py::dict(), py::arg("positions") = false, py::arg("roll_axis") = py::none(),
           py::arg("pitch_axis") = py::none(), py::arg("load") = py::none(), py::arg("case") = py::none(),
           py::arg("conditions") = py::dict(),
           "sweep `motion` from start to stop (inclusive) by step, holding the others, e.g. hold={'steer': 90}; "
           "roll_axis / pitch_axis: 'instant' or ((x, y, z), (dx, dy, dz)) as simulate --roll-axis / --pitch-axis; "
           "load: the wheels' loads at every step, adding the member-force columns (as simulate --case): "
           "{'fl': {'Fx': .., 'Fz': .., 'Mz': .., 'wheel_centre': {'Fx': ..}}, ...} (N, N m), a load-case file "
           "(case: its case's name) or a named case ('cornering', 'braking', 'combined', 'bump'; conditions: "
           "{'lateral_g': .., 'lltd_front': .., ...} as its CLI options)")
      .def("forces", &PyModel::forces, py::arg("load"), py::arg("case") = py::none(), py::arg("conditions") = py::dict(),
           py::arg("pose") = py::dict(),
           "member forces at a pose for a load (as simulate's load), as hardpoint forces: "
           "{'fl': {'load': {...}, 'members': {name: N}, 'pickups': {point: (x, y, z) N}, 'bar_torque': N m, "
           "'torsion_bar_torque': N m}, ...}; "
           "pose: {'heave': mm, 'roll': deg, 'pitch': deg, 'steer': deg}, default static")
      .def_property("points", &PyModel::points, &PyModel::set_points,
                    "hardpoints: {'CHAS_LowFor_front': (x, y, z), ...}; assign a dict to change some")
      .def("save", &PyModel::save, py::arg("path"), "write the model file")
      .def(py::pickle([](const PyModel& m) { return m.text(); },
                      [](const std::string& text) { return PyModel::from_text(text); }));

  py::class_<PyStudy, std::shared_ptr<PyStudy>>(m, "Study",
      "A study file's design variables and objectives, for optimizers outside hardpoint (docs/python.md)")
      .def_static("load", &PyStudy::load, py::arg("path"))
      .def_property_readonly("name", [](const PyStudy& s) { return s.problem().study().name; })
      .def_property_readonly("dimension", &PyStudy::dimension, "length of a design vector: 3 per point")
      .def_property_readonly("points", &PyStudy::points, "the design variables' keys, e.g. CHAS_TiePnt_front")
      .def_property_readonly("variables", &PyStudy::variables, "each coordinate's name, e.g. CHAS_TiePnt_front_x")
      .def_property_readonly("objectives", &PyStudy::objectives, "the objectives' names")
      .def_property_readonly("constraints", &PyStudy::constraints,
                             "the hard constraints' names (the study's, then the model's packaging)")
      .def_property_readonly("bounds", &PyStudy::bounds, "(dimension, 2) array: each coordinate's region's bounding box, mm")
      .def_property_readonly("regions", &PyStudy::regions, "each point's region: type, numbers, hard, exclusions")
      .def_property_readonly("baseline", &PyStudy::baseline, "the baseline design's vector")
      .def("design_vector", &PyStudy::design_vector, py::arg("model"), "the vector of a model file's (or Model's) points")
      .def("design", &PyStudy::design, py::arg("x"), "the baseline with x's points, as a Model")
      .def("save_design", &PyStudy::save_design, py::arg("x"), py::arg("path"), "write the design x as a model file")
      .def("evaluate", &PyStudy::evaluate, py::arg("x"),
           "one design: objectives (array), overall (eq. 31), constraints (each hard constraint's violation, 0: kept), "
           "regions (mm outside each point's region), feasible (swept, every hard constraint kept)")
      .def("evaluate_batch", &PyStudy::evaluate_batch, py::arg("X"), py::arg("threads") = py::none(),
           "the rows of X on threads (default: every core): the keys of evaluate(), as arrays of N rows");

  m.def("optimize", &optimize, py::arg("study") = "", py::kw_only(), py::arg("out") = "", py::arg("resume") = "",
        py::arg("progress") = py::none(), py::arg("threads") = py::none(), py::arg("generations") = py::none(),
        py::arg("population") = py::none(), py::arg("evaluations") = py::none(), py::arg("seed") = py::none(),
        py::arg("time_limit") = py::none(), py::arg("no_polish") = false,
        "hardpoint optimize STUDY --out DIR (or resume=DIR); returns the summary");
  m.def("evaluate", &evaluate, py::arg("study"), py::arg("model") = py::none(),
        "the study's objectives on its baseline or on a model file's points");
}
