// `hardpoint optimize` end to end on the thesis's parametric run 1 (bump steer), as a user
// runs it: the optimized toe curve is flatter and best.yaml reproduces objectives.csv
// (resuming is tested in tests/io/run_dir_test.cpp).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/model_file.hpp"
#include "io/study_file.hpp"
#include "io/run_dir.hpp"
#include "tests/files.hpp"

namespace hardpoint {
namespace {

namespace fs = std::filesystem;
using hardpoint::test::slurp;

const std::string kHardpoint = std::string(HARDPOINT_BINARY_DIR) + "/hardpoint";
const std::string kRun01 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/run01.yaml";

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / fmt::format("hp_study_{}_{}", name, ::getpid());
  fs::remove_all(p);
  return p;
}

int run(const std::string& args) {
  const int raw = std::system((kHardpoint + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

class Run01 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("run01");
    ASSERT_EQ(run(fmt::format("optimize {} --out {} --generations 40 --quiet", kRun01, dir_.string())), 0);
  }
  static fs::path dir_;
};
fs::path Run01::dir_;

TEST_F(Run01, OptimizedToeCurveIsFlatterThanTheBaseline) {
  const io::RunDir r = io::read_run_dir(dir_);
  const io::Curve& c = r.objectives.at(0).curve;
  double base = 0, best = 0;
  for (double v : c.baseline) base = std::max(base, std::abs(v));
  for (double v : c.best) best = std::max(best, std::abs(v));
  EXPECT_LT(best, base);
  EXPECT_LT(r.objectives[0].best_fitness, r.objectives[0].baseline_fitness);
}

TEST_F(Run01, ResimulatingBestYamlReproducesTheFitnessInObjectivesCsv) {
  // The study evaluated on the points read back from best.yaml, as a fresh design.
  const study::StudyProblem problem(io::read_study(kRun01));
  const ModelSpec best = io::read_model_spec(dir_ / "best.yaml");
  std::vector<genetic::Gene<3>> genome;
  for (const auto& v : problem.study().design) {
    const Vec3 p = at(best.axle(v.axle).left, v.name);
    genome.push_back({p.x(), p.y(), p.z()});
  }
  auto ws = problem.make_workspace();
  std::vector<double> f(problem.objective_count());
  problem.evaluate(genome, ws, f);
  const io::RunDir r = io::read_run_dir(dir_);
  ASSERT_EQ(r.objectives.size(), f.size());
  double mean = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    EXPECT_DOUBLE_EQ(f[i], r.objectives[i].best_fitness) << r.objectives[i].name;
    mean += f[i] / double(f.size());
  }
  EXPECT_DOUBLE_EQ(mean, r.summary.best_overall_fitness);  // eq. 31
  EXPECT_TRUE(r.summary.complete);
}

// The mean of the fitness column of `hardpoint evaluate`'s CSV (eq. 31).
double evaluated_overall_fitness(const fs::path& design, const fs::path& csv) {
  EXPECT_EQ(run(fmt::format("evaluate {} --design {} --csv {}", kRun01, design.string(), csv.string())), 0);
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "objective,motion,channel,unit,scaling,fitness,share");
  double sum = 0;
  int n = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(c);
    sum += std::stod(cells.at(5));
    ++n;
  }
  return sum / n;
}

TEST_F(Run01, EvaluateReproducesTheBaselineAndBestFitnessOfTheRun) {
  const io::RunDir r = io::read_run_dir(dir_);
  const fs::path model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml";
  EXPECT_DOUBLE_EQ(evaluated_overall_fitness(model, dir_ / "evaluate_baseline.csv"), r.summary.baseline_overall_fitness);
  EXPECT_DOUBLE_EQ(evaluated_overall_fitness(dir_ / "best.yaml", dir_ / "evaluate_best.csv"), r.summary.best_overall_fitness);
  EXPECT_EQ(run(fmt::format("evaluate {} --design {}", kRun01, (dir_ / "missing.yaml").string())), 3);  // a missing input: I/O
}

// `hardpoint sensitivity` on the run's best.yaml gives the run's own sensitivity.csv (the same
// design, read back from the model file).
TEST_F(Run01, SensitivityOfBestYamlMatchesTheRunsSensitivityCsv) {
  const fs::path csv = dir_ / "sensitivity_best.csv";
  ASSERT_EQ(run(fmt::format("sensitivity {} --design {} --csv {}", kRun01, (dir_ / "best.yaml").string(), csv.string())), 0);
  const auto rows = [](const fs::path& file) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(slurp(file));
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields;
      std::istringstream f(line);
      for (std::string x; std::getline(f, x, ',');) fields.push_back(x);
      out.push_back(fields);
    }
    return out;
  };
  const auto mine = rows(csv), theirs = rows(dir_ / "sensitivity.csv");
  ASSERT_EQ(mine.size(), 1u + 6);  // header, two design variables x 3 coordinates
  ASSERT_EQ(theirs.size(), mine.size());
  EXPECT_EQ(mine[0], theirs[0]);
  EXPECT_EQ(mine[0][4], "overall");
  for (std::size_t r = 1; r < mine.size(); ++r) {
    EXPECT_EQ(mine[r][0], theirs[r][0]);
    EXPECT_EQ(mine[r][3], "central");
    EXPECT_NEAR(std::stod(mine[r][4]), std::stod(theirs[r][4]), 1e-4 * (1 + std::abs(std::stod(theirs[r][4])))) << mine[r][0];
  }
  EXPECT_EQ(run(fmt::format("sensitivity {} --design {} --step 0", kRun01, (dir_ / "best.yaml").string())), 1);
  // The report draws it, and says that no design was infeasible (run 1 has none).
  ASSERT_EQ(run(fmt::format("report {} -o {}", dir_.string(), (dir_ / "report.html").string())), 0);
  const std::string page = slurp(dir_ / "report.html");
  for (const char* text : {"<h2>Sensitivities of the best design</h2>", "<td>UPRI_TiePnt_front_z</td>",
                           "<h2>Infeasible designs</h2>", "Every design the GA evaluated could be built and swept."})
    EXPECT_NE(page.find(text), std::string::npos) << text;
}

// Run 1 with a polish stage: the polished design is the run's best, is no worse than the GA's,
// lies inside every hard region, and best.yaml reproduces its fitness.
TEST(Polish, PolishedDesignIsTheBestAndStaysInItsRegions) {
  const fs::path dir = scratch("polish");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir / "model.yaml");
  std::ofstream(dir / "study.yaml") << slurp(kRun01) << "polish: {evaluations: 150}\n";
  ASSERT_EQ(run(fmt::format("optimize {} --out {} --generations 10 --quiet", (dir / "study.yaml").string(),
                            (dir / "run").string())), 0);
  const io::RunDir r = io::read_run_dir(dir / "run");
  ASSERT_TRUE(r.polish.present);
  EXPECT_LE(r.polish.evaluations, 150);
  EXPECT_EQ(r.polish.best.size(), std::size_t(r.polish.evaluations));
  EXPECT_LE(r.polish.best_overall_fitness, r.polish.ga_best_overall_fitness);
  EXPECT_EQ(r.summary.best_overall_fitness, r.polish.best_overall_fitness);

  const study::StudyProblem problem(io::read_study(dir / "study.yaml"));
  const ModelSpec best = io::read_model_spec(dir / "run" / "best.yaml");
  std::vector<genetic::Gene<3>> genome;
  for (std::size_t i = 0; i < problem.study().design.size(); ++i) {
    const auto& v = problem.study().design[i];
    const Vec3 p = at(best.axle(v.axle).left, v.name);
    genome.push_back({p.x(), p.y(), p.z()});
    const auto& region = problem.loci()[i].region;
    ASSERT_TRUE(region.hard());
    const auto inside = region.nearest(genome.back());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(inside[k], genome.back()[k], 1e-9) << v.key();
  }
  auto ws = problem.make_workspace();
  std::vector<double> f(problem.objective_count());
  problem.evaluate(genome, ws, f);
  double mean = 0;
  for (double x : f) mean += x / double(f.size());
  EXPECT_NEAR(mean, r.summary.best_overall_fitness, 1e-9 * mean);
}

// polish.from: rank1 starts BOBYQA from every feasible rank-1 member of the final population,
// best first: run 1 with a second objective (camber, against toe) so the Pareto set has
// several members; the starts' before-fitness are pareto.csv's overall fitness, sorted.
TEST(Polish, FromRank1StartsFromEveryParetoMemberBestFirst) {
  const fs::path dir = scratch("polish_rank1");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir / "model.yaml");
  std::string text = slurp(kRun01);
  const std::string toe = "  - {name: bump_steer, evaluation: heave, channel: toe_fl, target: 0}\n";
  ASSERT_NE(text.find(toe), std::string::npos);
  text.replace(text.find(toe), toe.size(), toe + "  - {name: camber, evaluation: heave, channel: camber_fl, target: 0}\n");
  std::ofstream(dir / "study.yaml") << text << "polish: {evaluations: 20, from: rank1}\n";
  ASSERT_EQ(run(fmt::format("optimize {} --out {} --generations 5 --quiet", (dir / "study.yaml").string(),
                            (dir / "run").string())), 0);
  const io::RunDir r = io::read_run_dir(dir / "run");
  std::vector<double> pareto;
  for (const std::string& line : [&] {
         std::vector<std::string> lines;
         std::istringstream in(slurp(dir / "run" / "pareto.csv"));
         for (std::string l; std::getline(in, l);) lines.push_back(l);
         return lines;
       }()) {
    if (line.starts_with("index")) continue;
    std::istringstream fields(line);
    std::string index, rank, feasible, overall;
    std::getline(fields, index, ',');
    std::getline(fields, rank, ',');
    std::getline(fields, feasible, ',');
    std::getline(fields, overall, ',');
    pareto.push_back(std::stod(overall));
  }
  std::sort(pareto.begin(), pareto.end());
  ASSERT_GE(pareto.size(), 2u) << "the test needs a Pareto set of several members";
  const auto summary = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
  const auto& starts = summary.at("polish").at("starts");
  ASSERT_EQ(starts.size(), pareto.size());
  double best = starts[0].at("after").get<double>();
  for (std::size_t i = 0; i < pareto.size(); ++i) {
    EXPECT_NEAR(starts[i].at("before").get<double>(), pareto[i], 1e-12 * pareto[i]) << "start " << i;  // summed in another order
    EXPECT_LE(starts[i].at("after").get<double>(), starts[i].at("before").get<double>());
    EXPECT_LE(starts[i].at("evaluations").get<long long>(), 20);
    best = std::min(best, starts[i].at("after").get<double>());
  }
  EXPECT_EQ(r.polish.starts, static_cast<long long>(pareto.size()));
  EXPECT_DOUBLE_EQ(r.summary.best_overall_fitness, best);
}

// A solid axle's points are not design variables yet: the variable is refused at its line,
// naming the axle (the truck as the model, a variable moved to its rear).
TEST(StudyFileErrors, ASolidAxlesPointIsRefusedNamingTheAxle) {
  const fs::path dir = scratch("solid_axle");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml", dir / "model.yaml",
                fs::copy_options::overwrite_existing);
  std::string text = slurp(kRun01);
  const std::string from = "{point: CHAS_TiePnt, axle: front,";
  text.replace(text.find(from), from.size(), "{point: CHAS_LowLnk, axle: rear,");
  std::ofstream(dir / "study.yaml") << text;
  try {
    io::read_study(dir / "study.yaml");
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("study.yaml:8: design[0].point: the rear axle is a four_link solid axle with a "
                                         "Panhard rod: its points are not design variables yet"),
              std::string::npos)
        << e.what();
  }
}

TEST(StudyFileErrors, NameTheFileLineAndKey) {
  const fs::path dir = scratch("errors");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir / "model.yaml");
  std::string text = slurp(kRun01);
  auto write_with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(dir / "study.yaml") << t;
    return (dir / "study.yaml").string();
  };
  auto expect = [&](const std::string& file, const std::string& message) {
    try {
      io::read_study(file);
      FAIL() << "no error for " << message;
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expect(write_with("point: CHAS_TiePnt", "point: CHAS_TiePoint"), "study.yaml:8: design[0].point: unknown point 'CHAS_TiePoint'");
  // A point of another template: its axle's layout has no such point, and the message says whose points these are.
  expect(write_with("point: CHAS_TiePnt", "point: CHAS_StrPnt"),
         "study.yaml:8: design[0].point: unknown point 'CHAS_StrPnt' (the front axle's double_wishbone suspension has: "
         "CHAS_LowFor, CHAS_LowAft, CHAS_UppFor, CHAS_UppAft, UPRI_LowPnt, UPRI_UppPnt, CHAS_TiePnt, UPRI_TiePnt, "
         "NSMA_AttPnt, CHAS_AttPnt)");
  expect(write_with("type: truncation", "type: truncate"), "unknown ga.selection.type 'truncate'; valid: truncation, tournament, ranked");
  // Each operator reads its own parameters: truncation has a size, not a tournament.
  expect(write_with("type: truncation, size: 10", "type: truncation, tournament: 10"),
         "ga.selection.tournament: not a key of selection truncation (its keys: type, size)");
  expect(write_with("type: blx_voluminal, alpha: 2", "type: sbx, alpha: 2"),
         "ga.crossover.alpha: not a key of crossover sbx (its keys: type, rate, eta)");
  expect(write_with("evaluation: heave", "evaluation: bump"), "objectives[0].evaluation: no evaluation named 'bump'");
  expect(write_with("range: [-50, 50, 5]", "range: [-50, 50, 0]"), "evaluations.heave: sweep range: step must be positive");
}

// `hardpoint pick RUN --design N`: the model it writes evaluates to the archive's row N (every
// objective and the overall fitness), and --best OBJECTIVE picks the archive's least of it.
TEST(Archive, PickWritesAModelThatEvaluatesToItsArchiveRow) {
  const fs::path dir = scratch("pick");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir / "model.yaml");
  std::string text = slurp(kRun01);
  const std::string objective = "  - {name: bump_steer, evaluation: heave, channel: toe_fl, target: 0}\n";
  text.replace(text.find(objective), objective.size(),
               objective + "  - {name: camber, evaluation: heave, channel: camber_fl, target: 0}\n");
  std::ofstream(dir / "study.yaml") << text;
  ASSERT_EQ(run(fmt::format("optimize {} --out {} --generations 8 --quiet", (dir / "study.yaml").string(),
                            (dir / "run").string())), 0);
  const io::RunDir r = io::read_run_dir(dir / "run");
  const std::size_t n = r.archive.overall.size();
  ASSERT_GT(n, 2u);
  const study::StudyProblem problem(io::read_study(dir / "study.yaml"));
  const auto evaluated = [&](const fs::path& model) {
    const auto genome = problem.genome_of(io::read_model_spec(model));
    auto ws = problem.make_workspace();
    std::vector<double> f(problem.objective_count());
    problem.evaluate(genome, ws, f);
    return f;
  };
  for (std::size_t k : {std::size_t(0), n / 2, n - 1}) {
    const fs::path model = dir / fmt::format("pick{}.yaml", k);
    ASSERT_EQ(run(fmt::format("pick {} --design {} -o {}", (dir / "run").string(), k, model.string())), 0);
    const auto f = evaluated(model);
    EXPECT_DOUBLE_EQ(f[0], r.archive.fitness.at("bump_steer")[k]) << k;
    EXPECT_DOUBLE_EQ(f[1], r.archive.fitness.at("camber")[k]) << k;
    EXPECT_DOUBLE_EQ((f[0] + f[1]) / 2, r.archive.overall[k]) << k;  // eq. 31
  }
  const fs::path least = dir / "least_camber.yaml";
  ASSERT_EQ(run(fmt::format("pick {} --best camber -o {}", (dir / "run").string(), least.string())), 0);
  const auto& camber = r.archive.fitness.at("camber");
  EXPECT_DOUBLE_EQ(evaluated(least)[1], *std::min_element(camber.begin(), camber.end()));
  EXPECT_EQ(run(fmt::format("pick {} --design {} -o {}", (dir / "run").string(), n, least.string())), 1);
  EXPECT_EQ(run(fmt::format("pick {} --best toe -o {}", (dir / "run").string(), least.string())), 1);
}

// A constraint no design can meet (a range below 0): the run is written, ends with exit status 2
// and "no feasible design", and says what the least infeasible design broke most.
TEST(Constraints, NoFeasibleDesignEndsTheRunSayingWhatWasViolatedMost) {
  const fs::path dir = scratch("infeasible");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir / "model.yaml");
  std::string text = slurp(kRun01);
  text.replace(text.find("ga:"), 3,
               "constraints:\n"
               "  - {name: loose, evaluation: heave, channel: toe_fl, max: 100}\n"
               "  - {name: impossible, evaluation: heave, channel: toe_fl, statistic: range, max: -1}\nga:");
  std::ofstream(dir / "study.yaml") << text;
  const std::string err = (dir / "stderr.txt").string();
  const int raw = std::system((kHardpoint + " optimize " + (dir / "study.yaml").string() + " --out " +
                               (dir / "run").string() + " --generations 3 --quiet >/dev/null 2>" + err).c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2);
  const std::string message = slurp(err);
  EXPECT_NE(message.find("no feasible design"), std::string::npos) << message;
  EXPECT_NE(message.find("the least infeasible breaks impossible: range of toe_fl"), std::string::npos) << message;
  EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "run" / "best.yaml"));
}

// A K&C limit no design can meet (examples/fsae/study-kc.yaml with a lateral stiffness above the
// tyre's own 90 N/mm, which the linkage in series can only lower): "no feasible design", naming it.
TEST(Constraints, AnImpossibleKcLimitEndsWithNoFeasibleDesignNamingIt) {
  const fs::path dir = scratch("kc_infeasible");
  fs::create_directories(dir);
  const std::string fsae = std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/";
  fs::copy_file(fsae + "model.yaml", dir / "model.yaml");
  std::string text = slurp(fsae + "study-kc.yaml");
  text.replace(text.find("ga:"), 3,
               "  - {name: stiff, evaluation: rig, channel: kc_lateral_stiffness_fl, min: 1000}\nga:");
  std::ofstream(dir / "study.yaml") << text;
  const std::string err = (dir / "stderr.txt").string();
  const int raw = std::system((kHardpoint + " optimize " + (dir / "study.yaml").string() + " --out " +
                               (dir / "run").string() + " --generations 2 --quiet >/dev/null 2>" + err).c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 2);
  const std::string message = slurp(err);
  EXPECT_NE(message.find("no feasible design"), std::string::npos) << message;
  EXPECT_NE(message.find("the least infeasible breaks stiff: kc_lateral_stiffness_fl = "), std::string::npos) << message;
  EXPECT_NE(message.find(" N/mm (min 1000)"), std::string::npos) << message;
}

// `hardpoint optimize` on a study with a bad region: exit status 1 and a message naming the
// file, line and key, and what was expected.
TEST(StudyFileErrors, RegionShapesAreCheckedThroughTheCommandLine) {
  const fs::path dir = scratch("region_errors");
  fs::create_directories(dir);
  fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir / "model.yaml");
  const std::string text = slurp(kRun01), sphere = "sphere: {centre: [133.8, 750.0, 191.2], radius: 50}";
  ASSERT_NE(text.find(sphere), std::string::npos);
  const auto expect = [&](const std::string& region, const std::string& message) {
    std::string t = text;
    t.replace(t.find(sphere), sphere.size(), region);
    std::ofstream(dir / "study.yaml") << t;
    const std::string cmd = fmt::format("{} optimize {} --generations 1 --quiet --out {} 2>{}", kHardpoint,
                                        (dir / "study.yaml").string(), (dir / "run").string(), (dir / "err").string());
    const int raw = std::system(cmd.c_str());
    EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1) << region;
    const std::string err = slurp(dir / "err");
    EXPECT_NE(err.find("study.yaml:9: " + message), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(dir / "run" / "run.json"));
  };
  const std::string axis = "axis: [[133.8, 720, 191.2], [133.8, 780, 191.2]]";
  expect("cylinder: {" + axis + ", radius: -5}", "design[1].cylinder.radius must be positive, got -5");
  expect("cylinder: {" + axis + ", radius: 0}", "design[1].cylinder.radius must be positive, got 0");
  expect("cylinder: {axis: [[1, 2, 3], [1, 2, 3]], radius: 5}", "design[1].cylinder.axis: the two end points coincide");
  expect("cylinder: {axis: [[1, 2, 3]], radius: 5}",
         "design[1].cylinder.axis: expected the axis's two end points [[x, y, z], [x, y, z]]");
  expect("ellipsoid: {centre: [133.8, 750.0, 191.2], semi_axes: [50, 0, 20]}",
         "design[1].ellipsoid.semi_axes: every semi-axis must be positive, got [50, 0, 20]");
  expect("ellipsoid: {centre: [.nan, 750.0, 191.2], semi_axes: [50, 10, 20]}",
         "design[1].ellipsoid.centre: expected a number, got '.nan'");
  expect("ellipsoid: {centre: [133.8, 750.0, 191.2], semi_axes: [50, 10, .inf]}",
         "design[1].ellipsoid.semi_axes: expected a number, got '.inf'");
  expect(sphere + ", cylinder: {" + axis + ", radius: 5}",
         "design[1]: give exactly one of box, sphere, cylinder, ellipsoid");
  expect(sphere + ", exclude: [{box: [[0, 600, 0], [300, 900, 400]]}]",
         "design[1].exclude: the exclusions leave none of 2000 uniform points of the region allowed");
  expect(sphere + ", exclude: [{ellipsoid: {centre: [0, 0, 0], semi_axes: [1, 1, 1]}}]",
         "unknown key design[1].exclude[0].ellipsoid (expected one of: box, sphere, cylinder)");
  expect(sphere + ", exclude: [{sphere: {centre: [133.8, 750.0, 191.2], radius: 10}, box: [[0, 0, 0], [1, 1, 1]]}]",
         "design[1].exclude[0]: give exactly one of box, sphere, cylinder");
  expect(sphere + ", exclude: {sphere: {centre: [133.8, 750.0, 191.2], radius: 10}}",
         "design[1].exclude: expected a list of {box: ...}, {sphere: ...} or {cylinder: ...}");
}

// The packaging example (a cylinder region less a keep-out sphere, a box less a keep-out
// cylinder), GA and polish: the best design lies in its regions and outside the exclusions by
// the study's own numbers, and the report draws the keep-out regions.
TEST(Regions, PackagingExampleKeepsItsRegionsAndDrawsTheExclusions) {
  const fs::path dir = scratch("packaging");
  const std::string study = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/packaging.yaml";
  ASSERT_EQ(run(fmt::format("optimize {} --out {} --generations 20 --quiet", study, dir.string())), 0);
  const ModelSpec best = io::read_model_spec(dir / "best.yaml");
  const Vec3 inner = at(best.axle(Axle::Front).left, "CHAS_TiePnt");
  const Vec3 outer = at(best.axle(Axle::Front).left, "UPRI_TiePnt");
  const double slack = 1e-9;
  const Vec3 lo(63.3, 203.0, 233.2), hi(73.3, 213.0, 243.2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(inner[k], lo[k] - slack);
    EXPECT_LE(inner[k], hi[k] + slack);
  }
  EXPECT_GE(std::hypot(inner.x() - 63.3, inner.z() - 234.0), 4 - slack);  // the rack housing spans the box in y
  EXPECT_LE(std::hypot(outer.x() - 133.9, outer.z() - 191.3), 40 + slack);
  EXPECT_GE(outer.y(), 715 - slack);
  EXPECT_LE(outer.y(), 775 + slack);
  EXPECT_GE((outer - Vec3(160.0, 745.0, 215.0)).norm(), 22 - slack);
  const io::RunDir r = io::read_run_dir(dir);
  ASSERT_EQ(r.regions.size(), 4u);
  EXPECT_EQ(r.regions[1].shape, io::Region::Shape::cylinder);
  EXPECT_TRUE(r.regions[1].exclusion);
  EXPECT_EQ(r.regions[2].shape, io::Region::Shape::cylinder);
  EXPECT_FALSE(r.regions[2].exclusion);
  EXPECT_EQ(r.regions[2].radius, 40);
  ASSERT_EQ(run(fmt::format("report {} -o {}", dir.string(), (dir / "report.html").string())), 0);
  EXPECT_NE(slurp(dir / "report.html").find("keep-out region"), std::string::npos);
  // `evaluate` warns of a design whose outer tie-rod joint sits in the keep-out sphere's centre.
  std::string model = slurp(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml");
  const std::string joint = "UPRI_TiePnt: [133.9, 750.0, 191.3]";
  ASSERT_NE(model.find(joint), std::string::npos);
  std::ofstream(dir / "caliper.yaml") << model.replace(model.find(joint), joint.size(), "UPRI_TiePnt: [160, 745, 215]");
  ASSERT_EQ(std::system(fmt::format("{} evaluate {} --design {} >/dev/null 2>{}", kHardpoint, study,
                                    (dir / "caliper.yaml").string(), (dir / "err").string()).c_str()), 0);
  EXPECT_NE(slurp(dir / "err").find("design UPRI_TiePnt_front lies outside its hard region or inside one of its exclusions"),
            std::string::npos) << slurp(dir / "err");
}

}  // namespace
}  // namespace hardpoint
