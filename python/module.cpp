// The hardpoint Python module (docs/python.md). Bound at the level of files, sweeps and column
// tables (io/, kinematics/sweep.hpp, the optimize command), not of the solver's internals:
//   m = hardpoint.Model.load("examples/gt3/gt3.yaml"); m.check(); m.simulate("heave", -50, 50, 5)
//   hardpoint.optimize("study.yaml", out="runs/x", progress=print); hardpoint.evaluate("study.yaml")
// The GIL is released while C++ runs; C++ errors become Python exceptions with the same message.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <string>
#include <vector>

#include "io/model_file.hpp"
#include "io/study_file.hpp"
#include "kinematics/sweep.hpp"
#include "study/run.hpp"
#include "study/study.hpp"

namespace py = pybind11;

namespace hardpoint::python {
namespace {

py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); }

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

  std::string name() const { return model_->spec.name; }

  py::dict check() const {
    SweepResult r;
    {
      py::gil_scoped_release unlocked;
      r = static_position(*model_);
    }
    py::dict d;
    for (std::size_t c = 1; c < r.layout.columns.size(); ++c) d[py::str(r.layout.columns[c])] = r.at(0, c);
    return d;
  }

  Table simulate(const std::string& motion, double from, double to, double step, const py::dict& hold,
                 bool positions, const py::object& roll_axis, const py::object& pitch_axis) const {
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
      spec.held[m] = value.cast<double>();
    }
    SweepOptions options;
    options.positions = positions;
    py::gil_scoped_release unlocked;
    spec.validate();
    const SweepResult r = run_sweep(*model_, spec, options);
    return Table(r, motion);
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
    for (Axle a : {Axle::Front, Axle::Rear}) {
      if (!model_->has(a)) continue;
      const AxleSpec& axle = model_->spec.axle(a);
      for (const TypePoint& t : axle.layout().points) {
        const Point p = t.point;
        const std::string key = std::string(point_name(p)) + "_" + std::string(axle_name(a));
        const auto put = [&](const std::string& k, const Vec3& v) { d[py::str(k)] = py::make_tuple(v.x(), v.y(), v.z()); };
        if (!axle.right) {
          put(key, at(axle.left, p));
        } else {
          put(key + "_left", at(axle.left, p));
          put(key + "_right", at(*axle.right, p));
        }
      }
    }
    return d;
  }

  // Updates the points named in `changes` (keys as points()); the others stay.
  void set_points(const py::dict& changes) {
    ModelSpec spec = model_->spec;
    for (const auto& [key, value] : changes) {
      const std::string k = py::str(key);
      const auto xyz = value.cast<std::vector<double>>();
      if (xyz.size() != 3) throw py::value_error("points['" + k + "']: expected (x, y, z), got " + std::to_string(xyz.size()) + " values");
      at(target(spec, k), point_of(k)) = Vec3(xyz[0], xyz[1], xyz[2]);
    }
    py::gil_scoped_release unlocked;
    model_ = std::make_shared<const Model>(build_model(spec));
  }

  void save(const std::filesystem::path& file) const {
    py::gil_scoped_release unlocked;
    io::write_model_spec(model_->spec, file);
  }

 private:
  explicit PyModel(std::shared_ptr<const Model> m) : model_(std::move(m)) {}

  static Motion motion_of(const std::string& name) {
    const auto m = motion_from_name(name);
    if (!m) throw py::value_error("unknown motion '" + name + "' (expected heave, roll, pitch or steer)");
    return *m;
  }
  // "CHAS_LowFor_front[_left|_right]" -> the Hardpoints it names in spec.
  Hardpoints& target(ModelSpec& spec, const std::string& key) const {
    for (Axle a : {Axle::Front, Axle::Rear}) {
      if (!spec.has(a)) continue;
      AxleSpec& axle = spec.axle(a);
      const std::string tail = "_" + std::string(axle_name(a));
      if (!axle.right && key.ends_with(tail)) return axle.left;
      if (axle.right && key.ends_with(tail + "_left")) return axle.left;
      if (axle.right && key.ends_with(tail + "_right")) return *axle.right;
    }
    throw py::key_error("points: no point '" + key + "'; the keys are those of Model.points");
  }
  static Point point_of(const std::string& key) {
    for (std::size_t i = 0; i < kPointCount; ++i)
      if (key.starts_with(std::string(point_name(Point(i))) + "_")) return Point(i);
    throw py::key_error("points: no point '" + key + "'; the keys are those of Model.points");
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
py::dict optimize(const std::string& study, const std::string& out, const std::string& resume,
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
  callbacks.on_generation = [&](const genetic::GenerationLog& row) {
    py::gil_scoped_acquire locked;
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
  {
    py::gil_scoped_release unlocked;
    study::StudyProblem problem = [&] {
      try {
        return study::StudyProblem(io::read_study(study_file));
      } catch (const study::StudyError& e) {
        throw InputError(study_file.string() + ": " + e.what());
      }
    }();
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
  py::register_exception<study::Infeasible>(m, "Infeasible", PyExc_RuntimeError);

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
           py::arg("pitch_axis") = py::none(),
           "sweep `motion` from start to stop (inclusive) by step, holding the others, e.g. hold={'steer': 90}; "
           "roll_axis / pitch_axis: 'instant' or ((x, y, z), (dx, dy, dz)) as simulate --roll-axis / --pitch-axis")
      .def_property("points", &PyModel::points, &PyModel::set_points,
                    "hardpoints: {'CHAS_LowFor_front': (x, y, z), ...}; assign a dict to change some")
      .def("save", &PyModel::save, py::arg("path"), "write the model file");

  m.def("optimize", &optimize, py::arg("study") = "", py::kw_only(), py::arg("out") = "", py::arg("resume") = "",
        py::arg("progress") = py::none(), py::arg("threads") = py::none(), py::arg("generations") = py::none(),
        py::arg("population") = py::none(), py::arg("evaluations") = py::none(), py::arg("seed") = py::none(),
        py::arg("time_limit") = py::none(), py::arg("no_polish") = false,
        "hardpoint optimize STUDY --out DIR (or resume=DIR); returns the summary");
  m.def("evaluate", &evaluate, py::arg("study"), py::arg("model") = py::none(),
        "the study's objectives on its baseline or on a model file's points");
}
