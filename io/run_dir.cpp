#include "io/run_dir.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <numeric>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/file.h>
#include <unistd.h>

#include "base/input_text.hpp"
#include "io/atomic_file.hpp"
#include "io/json_file.hpp"
#include "io/model_file.hpp"
#include "io/table.hpp"

namespace hardpoint::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Genome = std::vector<genetic::Gene<3>>;

void write_text(const fs::path& file, const std::string& text) {
  write_atomically(file, [&](std::ostream& os) { os << text; });
}

std::string coordinate_header(const study::Study& s) {
  std::vector<std::string> cols;
  for (const auto& v : s.design)
    for (char c : {'x', 'y', 'z'}) cols.push_back(fmt::format("{}_{}", v.key(), c));
  return fmt::format("{}", fmt::join(cols, ","));
}

std::string population_csv(const study::Study& s, const genetic::Population<3>& pop,
                           const std::vector<std::size_t>& which) {
  std::string out = fmt::format("index,rank,feasible,overall_fitness,{}", coordinate_header(s));
  for (const auto& o : s.objectives) out += ",f_" + o.name;
  out += '\n';
  for (std::size_t i : which) {
    out += fmt::format("{},{},{},{}", i, pop.rank[i], int(pop.feasible[i]), pop.fitness[i]);
    for (const auto& g : pop.genome(i)) out += fmt::format(",{},{},{}", g[0], g[1], g[2]);
    for (double f : pop.objectives_of(i)) out += fmt::format(",{}", f);
    out += '\n';
  }
  return out;
}

// Writes the run's CSV tables and counts their data rows; summary.json, written last, carries
// the counts, so that a reader tells a table cut at a line boundary from a whole one.
struct Tables {
  fs::path dir;
  json rows = json::object();
  void write(const std::string& name, const std::string& text) {
    write_text(dir / name, text);
    rows[name] = std::count(text.begin(), text.end(), '\n') - 1;
  }
};

// Every point at every step of each evaluation's sweep, baseline then best, for the report's
// 3-D view: the input column and the position columns, to 0.001 mm.
json sweep_positions(const study::StudyProblem& p, const study::RunResults& results) {
  json out = json::array();
  for (std::size_t k = 0; k < p.study().evaluations.size(); ++k) {
    const auto& e = p.study().evaluations[k];
    json designs = json::array(), columns = json::array();
    for (const SweepResult* sweep : {&results.sweeps[k].baseline, &results.sweeps[k].best}) {
      const SweepResult& r = *sweep;
      const std::size_t first = results.sweeps[k].first_position;
      columns = {r.layout.columns[0]};
      for (std::size_t c = first; c < r.layout.columns.size(); ++c) columns.push_back(r.layout.columns[c]);
      json rows = json::array();
      for (std::size_t i = 0; i < r.rows; ++i) {
        json row = {r.at(i, 0)};
        for (std::size_t c = first; c < r.layout.columns.size(); ++c) row.push_back(std::round(r.at(i, c) * 1000) / 1000);
        rows.push_back(std::move(row));
      }
      designs.push_back(std::move(rows));
    }
    out.push_back({{"name", e.name}, {"columns", columns}, {"designs", designs}});
  }
  return out;
}

}  // namespace

json region_json(const study::StudyProblem& p) {
  // Regions are in hardpoint coordinates; the drawings, like every output, put the ground at z = 0.
  const double ground = p.study().baseline.axle(Axle::Front).wheel(Side::Left).vertical_offset;
  auto lowered = [&](genetic::Gene<3> g) {
    g[2] -= ground;
    return g;
  };
  json regions = json::array();
  for (const auto& v : p.study().design) {
    const Corner corner = corner_of(v.axle, v.symmetric ? Side::Left : v.side);
    const json where = {{"point", v.name}, {"axle", axle_name(v.axle)}, {"corner", corner_name(corner)}};
    // The region's shape, then each exclusion as its own entry marked "exclude".
    const auto add = [&](const genetic::Shape<3>& s, bool exclusion) {
      json r = where;
      r["type"] = shape_numbers(s).first;
      switch (s.kind()) {
        case genetic::Shape<3>::Kind::box:
          r["min"] = lowered(s.lower()), r["max"] = lowered(s.upper());
          break;
        case genetic::Shape<3>::Kind::sphere:
          r["centre"] = lowered(s.centre()), r["radius"] = s.radius();
          break;
        case genetic::Shape<3>::Kind::cylinder:
          r["ends"] = json::array({lowered(s.ends()[0]), lowered(s.ends()[1])}), r["radius"] = s.radius();
          break;
        case genetic::Shape<3>::Kind::ellipsoid:
          r["centre"] = lowered(s.centre()), r["semi_axes"] = s.semi_axes();
          break;
      }
      if (exclusion) r["exclude"] = true;
      regions.push_back(r);
    };
    add(v.region.shape(), false);
    for (const auto& e : v.region.exclusions()) add(e, true);
  }
  return regions;
}

namespace {

json design_json(const Geometry& g) {
  json points = json::object(), wheels = json::object();
  for (const auto& [k, p] : g.points) points[k] = p;
  for (const auto& [k, w] : g.wheels)
    wheels[k] = {{"centre", w.centre}, {"axis", w.axis}, {"diameter", w.diameter}, {"width", w.width}, {"carrier", w.carrier}};
  return {{"label", g.label}, {"points", points}, {"wheels", wheels}};
}

json geometry(const study::StudyProblem& p, const study::RunResults& results) {
  const Geometry& base = results.baseline_geometry;
  const json regions = region_json(p);
  json elements = json::array();
  for (const auto& e : base.elements)
    elements.push_back({{"kind", kElementKinds[std::size_t(e.kind)]}, {"from", e.from}, {"to", e.to}});
  std::map<std::string, std::string> corners = base.corners;
  corners.insert(results.best_geometry.corners.begin(), results.best_geometry.corners.end());
  return {{"links", base.links}, {"corners", corners}, {"elements", elements}, {"designs", {design_json(base), design_json(results.best_geometry)}}, {"regions", regions},
          {"sweeps", sweep_positions(p, results)}};
}

// The fields of a reason in infeasible.csv and summary.json: kind, evaluation, step, corner, status.
std::array<std::string, 5> reason_fields(const study::Study& s, const study::FailureReason& r) {
  const std::string kind(study::kind_name(r.kind));
  if (r.kind == study::FailureReason::Kind::InstantAxis)
    return {kind, s.evaluations[r.evaluation].name, study::step_name(s, r), "", ""};
  if (r.kind != study::FailureReason::Kind::Sweep) return {kind, "", "", "", ""};
  return {"sweep", s.evaluations[r.evaluation].name, study::step_name(s, r), std::string(corner_name(r.corner)),
          std::string(study::status_name(r.status))};
}

// convergence.csv's infeasible columns: per generation, all of them, then by reason kind,
// evaluation, corner and status, and last the instantaneous axes' (the study fixes the set, so
// every run of it has the same).
struct FailureColumns {
  std::vector<std::string> names;
  std::vector<std::size_t> of(const study::Study& s, const study::FailureReason& r) const {
    using K = study::FailureReason::Kind;
    if (r.kind == K::InstantAxis) return {0, 3 + r.evaluation, names.size() - 1};
    if (r.kind != K::Sweep) return {0, r.kind == K::Model ? 1u : 2u};
    const std::size_t corners = 3 + s.evaluations.size(), statuses = corners + 4;
    return {0, 3 + r.evaluation, corners + std::size_t(r.corner), statuses + std::size_t(r.status) - 1};
  }
  explicit FailureColumns(const study::Study& s) : names{"infeasible", "infeasible_model", "infeasible_non_finite"} {
    for (const auto& e : s.evaluations) names.push_back("infeasible_" + e.name);
    for (Corner c : kCorners) names.push_back(fmt::format("infeasible_{}", corner_name(c)));
    for (SolveStatus t : {SolveStatus::NotConverged, SolveStatus::Singular, SolveStatus::BranchJump,
                          SolveStatus::Unreachable})
      names.push_back(fmt::format("infeasible_{}", study::status_name(t)));
    names.push_back("infeasible_instant_axis");
  }
};

json failures_json(const study::Study& s, const std::vector<study::FailureCounts>& log) {
  study::FailureCounts all;
  std::size_t total = 0;
  for (const auto& counts : log)
    for (const auto& [reason, n] : counts) all[reason] += n, total += n;
  std::vector<std::pair<study::FailureReason, std::size_t>> sorted(all.begin(), all.end());
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  json reasons = json::array();
  for (const auto& [reason, n] : sorted) {
    const auto f = reason_fields(s, reason);
    reasons.push_back(
        {{"kind", f[0]}, {"evaluation", f[1]}, {"step", f[2]}, {"corner", f[3]}, {"status", f[4]}, {"count", n}});
  }
  return {{"total", total}, {"reasons", reasons}};
}

std::string failures_csv(const study::Study& s, const std::vector<study::FailureCounts>& log) {
  std::string out = "generation,kind,evaluation,step,corner,status,count\n";
  for (std::size_t g = 0; g < log.size(); ++g)
    for (const auto& [reason, n] : log[g]) out += fmt::format("{},{},{}\n", g, fmt::join(reason_fields(s, reason), ","), n);
  return out;
}

// How the objectives combine: {"kind": "mean" | "max" | "chebyshev", with chebyshev its weights
// by objective and rho}.
json overall_json(const study::Study& s) {
  const genetic::Overall& o = s.ga.overall;
  json j = {{"kind", genetic::name(o.kind)}};
  if (o.kind != genetic::Overall::Kind::chebyshev) return j;
  j["rho"] = o.rho;
  j["weights"] = json::object();
  for (std::size_t i = 0; i < s.objectives.size(); ++i) j["weights"][s.objectives[i].name] = o.weights.empty() ? 1.0 : o.weights[i];
  return j;
}

// Every constraint at the best design: name, hard, value, violation and the phrase.
json constraints_json(const study::StudyProblem& p, const std::vector<study::ConstraintValue>& values) {
  json out = json::array();
  const auto names = p.constraint_names();
  for (std::size_t k = 0; k < values.size(); ++k)
    out.push_back({{"name", names[k]}, {"hard", p.hard(k)}, {"value", values[k].value},
                   {"violation", values[k].violation}, {"text", p.describe(k, values[k])}});
  return out;
}

std::string sensitivity_csv(const study::Study& s, const study::Sensitivity& sens) {
  std::string out = "coordinate,value_mm,step_mm,difference,overall";
  for (const auto& o : s.objectives) out += ",f_" + o.name;
  out += '\n';
  for (const auto& r : sens.rows)
    out += fmt::format("{},{},{},{},{:.10g},{:.10g}\n", r.coordinate, r.value, sens.step,
                       study::difference_name(r.difference), r.overall, fmt::join(r.objectives, ","));
  return out;
}

}  // namespace

std::pair<const char*, std::vector<double>> shape_numbers(const genetic::Shape<3>& s) {
  using Kind = genetic::Shape<3>::Kind;
  std::vector<double> n;
  const auto put = [&](const genetic::Gene<3>& g) { n.insert(n.end(), g.begin(), g.end()); };
  switch (s.kind()) {
    case Kind::box:
      put(s.lower()), put(s.upper());
      return {"box", n};
    case Kind::sphere:
      put(s.centre()), n.push_back(s.radius());
      return {"sphere", n};
    case Kind::cylinder:
      put(s.ends()[0]), put(s.ends()[1]), n.push_back(s.radius());
      return {"cylinder", n};
    case Kind::ellipsoid:
      put(s.centre()), put(s.semi_axes());
      return {"ellipsoid", n};
  }
  return {"", n};
}

void write_failures(const fs::path& dir, const study::Study& s, const std::vector<study::FailureCounts>& log) {
  write_text(dir / "infeasible.csv", failures_csv(s, log));
}

void write_sensitivity(const fs::path& file, const study::Study& s, const study::Sensitivity& sens) {
  write_text(file, sensitivity_csv(s, sens));
}

std::string curve_file_name(const std::string& objective) {
  std::string n = objective;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  return n + ".csv";
}

RunLock::RunLock(const fs::path& dir) : fd_(::open((dir / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
  if (fd_ < 0)
    throw IoError(fmt::format("{}: cannot create the lock file: {}", (dir / ".lock").string(), std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw InputError(fmt::format("{}: another hardpoint optimize is writing this run directory; wait for it to "
                                 "end or give another --out", dir.string()));
  }
}

RunLock::~RunLock() { ::close(fd_); }

void clear_run(const fs::path& dir) {
  for (const char* f : {"run.json", "summary.json", "convergence.csv", "infeasible.csv", "polish.csv", "sensitivity.csv", "population.csv", "pareto.csv", "best.yaml",
                        "objectives.csv", "points.csv", "geometry.json", "checkpoint.ga", "islands.csv", "migrations.csv"})
    fs::remove(dir / f);
  if (fs::is_directory(dir / "curves"))
    for (const auto& e : fs::directory_iterator(dir / "curves"))
      if (e.path().extension() == ".csv") fs::remove(e.path());
}

std::uint64_t study_fingerprint(const fs::path& study_file, const study::Study& study) {
  std::ifstream in(study_file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  for (const auto& v : study.design) {
    const auto numbers = [&](const genetic::Shape<3>& s) {
      const auto [kind, n] = shape_numbers(s);
      text << ' ' << kind;
      for (double x : n) text << ' ' << fmt::format("{:a}", x);
    };
    text << '\n' << v.key();
    numbers(v.region.shape());
    for (const auto& e : v.region.exclusions()) {
      text << " exclude";
      numbers(e);
    }
  }
  return genetic::detail::checksum(text.str());
}

std::uint64_t run_fingerprint(std::uint64_t study_fingerprint, const study::Study& study, const genetic::Options& o) {
  return genetic::detail::checksum(fmt::format(
      "{:x}\n{}\nseed {} population {} generations {} evaluations {} seconds {:a} stall {} islands {} {} {} {}",
      study_fingerprint, model_text(study.baseline), o.seed, o.population_size, o.max_generations, o.max_evaluations,
      o.max_seconds, o.stall_generations, o.islands.count, o.islands.migration_interval, o.islands.migrants,
      genetic::name(o.islands.topology)));
}

// run.json's "overrides": the settings given beside the study, by their command-line names.
json overrides_json(const study::Overrides& o) {
  json j = json::object();
  const auto put = [&](const char* key, const auto& value) {
    if (value) j[key] = *value;
  };
  put("threads", o.threads), put("seed", o.seed), put("population", o.population), put("generations", o.generations);
  put("evaluations", o.evaluations), put("time_limit", o.time_limit), put("polish", o.polish);
  return j;
}

// A run.json field, or an InputError naming the file, the key, what was expected and found.
template <class T>
T field(const json& j, const fs::path& file, const char* key, const char* expected) {
  if (!j.contains(key)) throw InputError(fmt::format("{}: \"{}\" is missing; expected {}", file.string(), key, expected));
  if (const std::optional<T> v = json_as<T>(j.at(key))) return *v;
  throw InputError(fmt::format("{}: \"{}\": expected {}, got {}", file.string(), key, expected, j.at(key).dump()));
}

study::Overrides overrides_of(const json& j, const fs::path& file) {
  study::Overrides o;
  const auto get = [&](const char* key, auto& value) {
    using T = typename std::remove_reference_t<decltype(value)>::value_type;
    if (j.contains(key))
      value = field<T>(j, file, key, std::is_same_v<T, bool> ? "true or false" : std::is_integral_v<T> ? "a whole number" : "a number");
  };
  get("threads", o.threads), get("seed", o.seed), get("population", o.population), get("generations", o.generations);
  get("evaluations", o.evaluations), get("time_limit", o.time_limit), get("polish", o.polish);
  return o;
}

static json islands_json(const genetic::Islands& i) {
  return {{"count", i.count}, {"migration_interval", i.migration_interval}, {"migrants", i.migrants},
          {"topology", genetic::name(i.topology)}};
}

void write_record(const fs::path& dir, const RunRecord& r) {
  const genetic::Options& o = r.ga;
  const json j = {{"study_file", r.study_file},
                  {"hardpoint_version", r.hardpoint_version},
                  {"complete", r.complete},
                  {"seed", o.seed},
                  {"threads", o.threads},
                  {"population", o.population_size},
                  {"generations", o.max_generations},
                  {"evaluations", o.max_evaluations},
                  {"time_limit", o.max_seconds},
                  {"ranks", r.ranks},
                  {"islands", islands_json(o.islands)},
                  {"overrides", overrides_json(r.overrides)}};
  write_json(j, dir / "run.json");
}

RunRecord read_record(const fs::path& dir) {
  const fs::path file = dir / "run.json";
  if (!fs::exists(file)) throw IoError(fmt::format("{}: no such file; is {} a run directory?", file.string(), dir.string()));
  const json j = read_json(file, kMaxInputBytes, "a run record");
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a JSON object, got {}", file.string(), j.type_name()));
  RunRecord r;
  r.study_file = field<std::string>(j, file, "study_file", "the study file's path");
  r.hardpoint_version = field<std::string>(j, file, "hardpoint_version", "a version");
  r.complete = field<bool>(j, file, "complete", "true or false");
  r.ga.seed = field<std::uint64_t>(j, file, "seed", "a whole number");
  r.ga.threads = field<std::size_t>(j, file, "threads", "a whole number");
  r.ga.population_size = field<std::size_t>(j, file, "population", "a whole number");
  r.ga.max_generations = field<std::size_t>(j, file, "generations", "a whole number");
  r.ga.max_evaluations = field<std::size_t>(j, file, "evaluations", "a whole number");
  r.ga.max_seconds = field<double>(j, file, "time_limit", "a number of seconds");
  if (j.contains("ranks")) r.ranks = field<std::size_t>(j, file, "ranks", "a whole number");  // none before it was kept
  if (j.contains("overrides")) {  // none in a run written before they were kept
    const json& o = j.at("overrides");
    if (!o.is_object()) throw InputError(fmt::format("{}: \"overrides\": expected an object, got {}", file.string(), o.dump()));
    r.overrides = overrides_of(o, file);
  }
  return r;
}

void write_run(const fs::path& dir, const study::StudyProblem& p, const genetic::Result<3>& result,
               const RunRecord& record, const std::vector<study::FailureCounts>& failures,
               const study::PolishResult<3>* polish, const study::RunResults& results,
               const genetic::IslandsResult<3>* islands) {
  const study::Study& s = p.study();
  const auto& pop = result.population;
  if (failures.size() != result.log.size())
    throw std::logic_error(fmt::format("write_run: {} generations of failure counts for {} of log", failures.size(),
                                       result.log.size()));
  fs::create_directories(dir / "curves");
  Tables tables{dir};

  const FailureColumns columns(s);
  std::string conv = fmt::format(
      "generation,evaluations,failed_evaluations,best,best_ever,mean,std,selection_pressure,ranks,rank1_size,elapsed_s,{}\n",
      fmt::join(columns.names, ","));
  std::vector<std::size_t> counts(columns.names.size());
  for (std::size_t g = 0; g < result.log.size(); ++g) {
    const auto& r = result.log[g];
    std::fill(counts.begin(), counts.end(), 0);
    for (const auto& [reason, n] : failures[g])
      for (std::size_t c : columns.of(s, reason)) counts[c] += n;
    conv += fmt::format("{},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{},{:.4f},{}\n", r.generation,
                        r.evaluations, r.failed_evaluations, r.best_fitness, r.best_ever_fitness, r.mean_fitness,
                        r.fitness_std, r.selection_pressure, r.ranks, r.rank1_size, r.elapsed_seconds,
                        fmt::join(counts, ","));
  }
  tables.write("convergence.csv", conv);
  tables.write("infeasible.csv", failures_csv(s, failures));
  if (islands) {
    std::string rows = "island,generation,evaluations,failed_evaluations,feasible,best,mean,std,rank1_size,elapsed_s\n";
    for (std::size_t k = 0; k < islands->islands.size(); ++k)
      for (const auto& r : islands->islands[k])
        rows += fmt::format("{},{},{},{},{},{:.10g},{:.10g},{:.10g},{},{:.4f}\n", k, r.generation, r.evaluations,
                            r.failed_evaluations, r.feasible, r.best_fitness, r.mean_fitness, r.fitness_std,
                            r.rank1_size, r.elapsed_seconds);
    tables.write("islands.csv", rows);
    std::string moves = "generation,from,to,sent,accepted,best_sent\n";
    for (const auto& m : islands->migrations)
      moves += fmt::format("{},{},{},{},{},{:.10g}\n", m.generation, m.from, m.to, m.sent, m.accepted, m.best_fitness);
    tables.write("migrations.csv", moves);
  }

  std::vector<std::size_t> all(pop.size());
  std::iota(all.begin(), all.end(), 0);
  tables.write("population.csv", population_csv(s, pop, all));
  tables.write("pareto.csv", population_csv(s, pop, result.pareto_set));
  // The archive: every member is non-dominated by the others (rank 1 among them).
  genetic::Population<3> archive = result.archive;
  std::fill(archive.rank.begin(), archive.rank.end(), 1);
  std::vector<std::size_t> members(archive.size());
  std::iota(members.begin(), members.end(), 0);
  tables.write("archive.csv", population_csv(s, archive, members));

  const study::BestDesign& best = results.best;
  const bool feasible = best.feasible;
  const double ga_best = best.ga_fitness;
  const Genome& base_genome = results.baseline;
  const Genome& best_genome = best.genome;
  json polish_json = nullptr;
  if (polish) {
    std::string rows = "start,evaluation,fitness,best,feasible,elapsed_s\n";
    for (const auto& r : polish->rows)
      rows += fmt::format("{},{},{:.10g},{:.10g},{},{:.4f}\n", r.start, r.evaluation, r.fitness, r.best, int(r.feasible),
                          r.elapsed_seconds);
    tables.write("polish.csv", rows);
    json starts = json::array();
    for (const auto& st : polish->starts)
      starts.push_back({{"before", st.before}, {"after", st.after}, {"evaluations", st.evaluations},
                        {"failed_evaluations", st.failed}, {"stop_reason", st.stop_reason}});
    polish_json = {{"algorithm", p.constraint_count() > 0 ? "COBYLA (NLopt)" : "BOBYQA (NLopt)"},
                   {"ga_best_overall_fitness", ga_best},
                   {"best_overall_fitness", best.polished ? best.fitness : ga_best},
                   {"evaluations", polish->evaluations},
                   {"failed_evaluations", polish->failed},
                   {"wall_seconds", polish->wall_seconds},
                   {"stopped", polish->stopped},
                   {"starts", starts}};
  }
  // The sensitivities of the best design (no feasible design: none).
  if (results.sensitivity) tables.write("sensitivity.csv", sensitivity_csv(s, *results.sensitivity));
  else fs::remove(dir / "sensitivity.csv");
  if (feasible) write_model_spec(results.best_model, dir / "best.yaml");
  else fs::remove(dir / "best.yaml");

  const auto& base_curves = results.baseline_curves;
  const auto& best_curves = results.best_curves;
  double base_sum = 0, best_sum = 0;
  std::vector<double> base_fitness;
  for (std::size_t i = 0; i < s.objectives.size(); ++i) {
    base_sum += base_curves[i].fitness;
    best_sum += best_curves[i].fitness;
    base_fitness.push_back(base_curves[i].fitness);
  }
  auto share = [](double f, double sum) { return sum > 0 ? 100 * f / sum : 0.0; };
  std::string objectives = "objective,motion,channel,input,unit,scaling,baseline_fitness,baseline_share,best_fitness,best_share\n";
  for (std::size_t i = 0; i < s.objectives.size(); ++i) {
    const study::Objective& o = s.objectives[i];
    const SweepSpec& sweep = s.evaluations[o.evaluation].sweep;
    objectives += fmt::format("{},{},{},{},{},{},{},{:.6g},{},{:.6g}\n", o.name,
                              s.evaluations[o.evaluation].motion(), o.channel, motion_column(sweep.swept), column_unit(*find_column(o.channel)),
                              o.scaling, base_curves[i].fitness, share(base_curves[i].fitness, base_sum),
                              best_curves[i].fitness, share(best_curves[i].fitness, best_sum));
    std::string curve = fmt::format("{},baseline,best,target,weight\n", motion_column(sweep.swept));
    const auto& b = base_curves[i];
    const auto& c = best_curves[i];
    for (std::size_t k = 0; k < c.input.size(); ++k)
      curve += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", c.input[k], b.output[k], c.output[k],
                           c.target[k], c.weight[k]);
    tables.write("curves/" + curve_file_name(o.name), curve);
  }
  tables.write("objectives.csv", objectives);

  std::string points = "point,axle,baseline_x,baseline_y,baseline_z,best_x,best_y,best_z,delta_x,delta_y,delta_z,distance\n";
  for (std::size_t i = 0; i < s.design.size(); ++i) {
    const auto& a = base_genome[i];
    const auto& b = best_genome[i];
    const Vec3 d(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const auto& v = s.design[i];
    points += fmt::format("{},{}{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}\n",
                          v.name, axle_name(v.axle), v.symmetric ? "" : v.side == Side::Left ? " left" : " right",
                          a[0], a[1], a[2], b[0], b[1], b[2], d.x(), d.y(), d.z(), d.norm());
  }
  tables.write("points.csv", points);
  write_json(geometry(p, results), dir / "geometry.json");

  const genetic::Summary& sum = result.summary;
  json normalization = nullptr;  // the automatic factors, already inside objectives.csv's scaling
  if (s.normalize != study::Normalize::none) {
    normalization = {{"mode", genetic::name(s.normalize)}, {"factors", json::object()}};
    for (std::size_t i = 0; i < s.objectives.size(); ++i)
      normalization["factors"][s.objectives[i].name] = p.normalization()[i];
  }
  const json summary = {
      {"study", s.name},
      {"seed", record.ga.seed},
      {"threads", record.ga.threads},
      {"ranks", record.ranks},
      {"islands", islands_json(record.ga.islands)},
      {"population", record.ga.population_size},
      {"generations", sum.generations},
      {"evaluations", sum.evaluations},
      {"failed_evaluations", sum.failed_evaluations},
      {"evaluations_per_second", sum.wall_seconds > 0 ? double(sum.evaluations) / sum.wall_seconds : 0.0},
      {"wall_seconds", sum.wall_seconds},
      {"convergence_generation", result.convergence_generation},
      {"convergence_seconds", result.convergence_seconds},
      {"best_overall_fitness", best.fitness},
      {"best_generation", feasible ? json(result.best_generation) : json(nullptr)},
      {"overall", overall_json(s)},
      {"constraints", constraints_json(p, results.constraints)},
      {"archive", archive.size()},
      {"feasible", feasible},
      {"polish", polish_json},
      {"normalization", normalization},
      {"infeasible", failures_json(s, failures)},
      {"baseline_overall_fitness", s.ga.overall(base_fitness)},
      {"complete", record.complete},
      {"stop_reason", genetic::name(sum.stop_reason)},
      {"hardpoint_version", record.hardpoint_version},
      {"rows", tables.rows}};
  write_json(summary, dir / "summary.json");
  write_record(dir, record);
}

}  // namespace hardpoint::io
