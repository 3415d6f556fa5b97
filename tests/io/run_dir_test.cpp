// The run directory as `hardpoint optimize` writes and resumes it: a resume continues from its
// checkpoint (and refuses a missing, damaged or foreign one), a second run into the same
// directory is refused, a reused directory keeps nothing of the old run, a run without a
// feasible design is written whole. The study includes its baseline design, so a run that
// restarted instead of resuming would end differently.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/file.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "../kinematics/test_models.hpp"
#include "../study/infeasible_designs.hpp"
#include "io/model_file.hpp"
#include "io/run_dir.hpp"
#include "io/study_file.hpp"
#include "tests/files.hpp"

namespace hardpoint {
namespace {

namespace fs = std::filesystem;
using hardpoint::test::slurp;
using hardpoint::test::spit;
using ::testing::HasSubstr;

const std::string kHardpoint = std::string(HARDPOINT_BINARY_DIR) + "/hardpoint";

struct Outcome {
  int status;
  std::string out, err;
};

class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           fmt::format("hp_run_dir_{}_{}", ::testing::UnitTest::GetInstance()->current_test_info()->name(), ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml", dir_ / "model.yaml");
    run01_ = slurp(std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/run01.yaml");
    study("study.yaml", {{"include_baseline: false", "include_baseline: true"}});
  }
  void TearDown() override { fs::remove_all(dir_); }

  // run01 with replacements, written into the scratch directory.
  fs::path study(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string t = run01_;
    for (const auto& [from, to] : edits) {
      const auto at = t.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      t.replace(at, from.size(), to);
    }
    spit(dir_ / name, t);
    return dir_ / name;
  }

  Outcome hardpoint(const std::string& args) {
    const std::string quiet = args.starts_with("optimize") ? " --quiet" : "";
    const std::string cmd = "cd " + dir_.string() + " && " + kHardpoint + " " + args + quiet + " >out 2>err";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir_ / "out"), slurp(dir_ / "err")};
  }

  void expect_cut_refused(const std::string& table);

  // Starts `optimize study.yaml --out run` and stops it with SIGTERM after its first checkpoint.
  void interrupted(const std::string& run, const char* generations, const char* extra = nullptr) {
    const pid_t child = ::fork();
    if (child == 0) {
      ::chdir(dir_.c_str());
      ::execl(kHardpoint.c_str(), "hardpoint", "optimize", "study.yaml", "--generations", generations, "--quiet",
              "--threads", "1", "--out", run.c_str(), extra, static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Up to a minute (the loop ends when the checkpoint appears): with 12 s, at load ~8, a run
    // was once stopped with 0 generations done, which leaves nothing to resume.
    for (int i = 0; i < 6000 && !fs::exists(dir_ / run / "checkpoint.ga"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ::kill(child, SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 2) << "the run should have been interrupted, not finished";
  }

  fs::path dir_;
  std::string run01_;
};

// Every setting given on the command line is recorded in run.json and kept by --resume: a run
// started with --no-polish, interrupted and resumed without it, ends as the uninterrupted run
// with --no-polish (no polish stage, the same best design), not with the study's polish.
TEST_F(RunDirTest, ResumeKeepsEveryCommandLineSetting) {
  spit(dir_ / "study.yaml", slurp(dir_ / "study.yaml") + "polish: {evaluations: 100}\n");
  ASSERT_EQ(hardpoint("optimize study.yaml --generations 30 --threads 2 --no-polish --out whole").status, 0);
  interrupted("parts", "30", "--no-polish");
  const std::string record = slurp(dir_ / "parts" / "run.json");
  EXPECT_THAT(record, HasSubstr("\"overrides\""));
  EXPECT_THAT(record, HasSubstr("\"polish\": false"));
  EXPECT_THAT(record, HasSubstr("\"generations\": 30"));
  const Outcome r = hardpoint("optimize --resume parts --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const io::RunDir whole = io::read_run_dir(dir_ / "whole"), resumed = io::read_run_dir(dir_ / "parts");
  EXPECT_FALSE(whole.polish.present);
  EXPECT_FALSE(resumed.polish.present);
  EXPECT_EQ(resumed.summary.best_overall_fitness, whole.summary.best_overall_fitness);
  EXPECT_EQ(slurp(dir_ / "parts" / "best.yaml"), slurp(dir_ / "whole" / "best.yaml"));
  // Given again at the resume, a setting that changes where the run stops is recorded in turn.
  EXPECT_THAT(slurp(dir_ / "parts" / "run.json"), HasSubstr("\"threads\": 2"));
}

TEST_F(RunDirTest, ResumeContinuesFromTheCheckpointAndEndsAsAnUninterruptedRun) {
  // An upper ball joint that may sit inboard of its chassis pivots: about a third of the
  // initial designs cannot be heaved (counted by reason; the counts must survive the resume).
  // The outer tie-rod joint in an ellipsoid less a keep-out cylinder (genetic/region.hpp).
  const std::string sphere = "radius: 50}}";
  study("study.yaml", {{"include_baseline: false", "include_baseline: true"},
                       {sphere, sphere + "\n  - {point: UPRI_UppPnt, axle: front, box: [[-45, 300, 460], [-45, 730, 460]]}"},
                       {"sphere: {centre: [133.8, 750.0, 191.2], radius: 50}",
                        "ellipsoid: {centre: [133.8, 750.0, 191.2], semi_axes: [50, 30, 40]}, "
                        "exclude: [{cylinder: {axis: [[100, 750, 215], [170, 750, 215]], radius: 15}}]"}});
  ASSERT_EQ(hardpoint("optimize study.yaml --generations 100 --threads 2 --out whole").status, 0);
  interrupted("parts", "100");
  const io::RunDir stopped = io::read_run_dir(dir_ / "parts");
  // geometry.json keeps the coil-overs (one per front corner) for the drawings' symbols.
  ASSERT_EQ(stopped.designs.at(0).elements.size(), 2u);
  EXPECT_EQ(stopped.designs[0].elements[0].kind, Element::Kind::coilover);
  EXPECT_EQ(stopped.designs[0].elements[0].from, "NSMA_AttPnt_fl");
  EXPECT_EQ(stopped.designs[0].elements[1].to, "CHAS_AttPnt_fr");
  EXPECT_FALSE(stopped.summary.complete);
  const long long at = stopped.summary.generations, done = stopped.summary.evaluations;
  ASSERT_GE(at, 1);
  ASSERT_LT(at, 100);

  const Outcome r = hardpoint("optimize --resume parts --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  // Only the generations after the checkpoint were evaluated: 40 offspring each (population
  // 50, truncation to 10 parents, generational replacement).
  const io::RunDir resumed = io::read_run_dir(dir_ / "parts");
  EXPECT_EQ(resumed.summary.evaluations, 50 + 100 * 50);
  EXPECT_THAT(r.out, HasSubstr(fmt::format("resumed at generation {}: {} evaluations in this run", at,
                                           resumed.summary.evaluations - done)));
  for (const char* file : {"population.csv", "pareto.csv", "points.csv", "objectives.csv", "best.yaml"})
    EXPECT_EQ(slurp(dir_ / "whole" / file), slurp(dir_ / "parts" / file)) << file;
  EXPECT_EQ(slurp(dir_ / "whole" / "infeasible.csv"), slurp(dir_ / "parts" / "infeasible.csv"));
  const io::Infeasible& failed = resumed.infeasible;
  EXPECT_GT(failed.total, 0);
  EXPECT_EQ(failed.total, resumed.summary.failed_evaluations);
  for (const auto& reason : failed.reasons) {  // both sides move: the front-left corner is solved first
    EXPECT_EQ(reason.evaluation + reason.corner + reason.status, "heaveflnot_converged");
  }
  const std::string convergence = slurp(dir_ / "parts" / "convergence.csv");
  EXPECT_THAT(convergence.substr(0, convergence.find('\n')),
              HasSubstr("elapsed_s,infeasible,infeasible_model,infeasible_non_finite,infeasible_heave,infeasible_fl"));
  const io::Convergence a = io::read_run_dir(dir_ / "whole").convergence, b = resumed.convergence;
  EXPECT_EQ(a.generation, b.generation);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.mean, b.mean);
}

TEST_F(RunDirTest, ResumeRefusesAMissingDamagedOrForeignCheckpoint) {
  interrupted("run", "400");
  const std::string good = slurp(dir_ / "run" / "checkpoint.ga");
  const auto refused = [&](const std::string& args, const std::string& message) {
    const Outcome r = hardpoint(args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
  };
  refused("optimize --resume run --seed 7", "--seed 7 differs from the run's 1");
  refused("optimize --resume run --population 20", "--population 20 differs from the run's 50");
  // A fault of run.json is said as one, with its key and what was found, not blamed on the
  // checkpoint or given in nlohmann's words.
  const std::string record = slurp(dir_ / "run" / "run.json");
  const auto seed = record.find("\"seed\": 1");
  ASSERT_NE(seed, std::string::npos);
  spit(dir_ / "run" / "run.json", std::string(record).replace(seed, 9, "\"seed\": \"one\""));
  refused("optimize --resume run", "run/run.json: \"seed\": expected a whole number, got \"one\"");
  // Another valid seed or population in run.json: the intact checkpoint was written with 1 and
  // 50, so run.json is the file that changed.
  spit(dir_ / "run" / "run.json", std::string(record).replace(seed, 9, "\"seed\": 2"));
  refused("optimize --resume run", "run/run.json: \"seed\": expected 1, the value its run's checkpoint");
  const auto population = record.find("\"population\": 50");
  ASSERT_NE(population, std::string::npos);
  spit(dir_ / "run" / "run.json", std::string(record).replace(population, 16, "\"population\": 60"));
  refused("optimize --resume run", "run/run.json: \"population\": expected 50, the value its run's checkpoint");
  spit(dir_ / "run" / "run.json", record);

  fs::remove(dir_ / "run" / "checkpoint.ga");
  refused("optimize --resume run", "run/checkpoint.ga: missing; the run cannot be resumed");

  spit(dir_ / "run" / "checkpoint.ga", good.substr(0, good.size() / 2));
  refused("optimize --resume run", "cannot be resumed");

  // One digit of a gene changed: still readable, but not what was written.
  std::string damaged = good;
  const auto gene = damaged.find("\nindividual 1 ") + 14;
  damaged[gene] = damaged[gene] == '0' ? '1' : '0';
  spit(dir_ / "run" / "checkpoint.ga", damaged);
  refused("optimize --resume run", "the checksum does not match the content; the file is damaged");

  // The checkpoint of a run of another study of the same shape (another region).
  study("other.yaml", {{"include_baseline: false", "include_baseline: true"}, {"radius: 50", "radius: 40"}});
  const pid_t child = ::fork();
  if (child == 0) {
    ::chdir(dir_.c_str());
    ::execl(kHardpoint.c_str(), "hardpoint", "optimize", "other.yaml", "--generations", "1", "--quiet", "--out",
            "other", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::waitpid(child, nullptr, 0);
  fs::copy_file(dir_ / "other" / "checkpoint.ga", dir_ / "run" / "checkpoint.ga", fs::copy_options::overwrite_existing);
  refused("optimize --resume run", "was written for another problem");

  // With the good checkpoint back, --generations applies: the run ends there.
  spit(dir_ / "run" / "checkpoint.ga", good);
  const io::RunDir before = io::read_run_dir(dir_ / "run");
  const Outcome r = hardpoint(fmt::format("optimize --resume run --generations {}", before.summary.generations + 3));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(io::read_run_dir(dir_ / "run").summary.generations, before.summary.generations + 3);
}

TEST_F(RunDirTest, ASecondRunIntoALockedDirectoryIsRefused) {
  fs::create_directories(dir_ / "run");
  const int fd = ::open((dir_ / "run" / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a running optimize holds it
  const Outcome r = hardpoint("optimize study.yaml --generations 2 --out run");
  ::close(fd);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("another hardpoint optimize is writing this run directory"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "run.json"));
  EXPECT_EQ(hardpoint("optimize study.yaml --generations 2 --out run").status, 0);  // once it is released
}

TEST_F(RunDirTest, AReusedDirectoryKeepsNothingOfTheOldRun) {
  ASSERT_EQ(hardpoint("optimize study.yaml --generations 2 --out run").status, 0);
  ASSERT_TRUE(fs::exists(dir_ / "run" / "curves" / "bump_steer.csv"));
  study("renamed.yaml", {{"name: bump_steer", "name: toe"}});
  ASSERT_EQ(hardpoint("optimize renamed.yaml --generations 2 --out run").status, 0);
  EXPECT_FALSE(fs::exists(dir_ / "run" / "curves" / "bump_steer.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "run" / "curves" / "toe.csv"));
  // The run's own copy of its study can be run again into the same directory.
  fs::copy_file(dir_ / "model.yaml", dir_ / "run" / "model.yaml");
  EXPECT_EQ(hardpoint("optimize run/study.yaml --generations 2 --out run").status, 0);
}

// A table cut at a line boundary parses as a whole one; its row count in summary.json does not match.
void RunDirTest::expect_cut_refused(const std::string& table) {
  const std::string text = slurp(dir_ / "run" / table);
  const std::size_t last = text.rfind('\n', text.size() - 2);
  spit(dir_ / "run" / table, text.substr(0, last + 1));
  EXPECT_THAT([&] { io::read_run_dir(dir_ / "run"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr(table + ": ")))
      << table;
  EXPECT_NE(hardpoint("report run -o run/report.html").status, 0) << table;
  spit(dir_ / "run" / table, text);
}

TEST_F(RunDirTest, ATableCutAtALineBoundaryIsRefused) {
  ASSERT_EQ(hardpoint("optimize study.yaml --generations 2 --out run").status, 0);
  const io::RunDir whole = io::read_run_dir(dir_ / "run");
  EXPECT_EQ(whole.summary.rows.at("population.csv"), 50);  // run01's population
  EXPECT_EQ(whole.summary.rows.at("curves/bump_steer.csv"), 21);  // heave -50..50 by 5
  EXPECT_EQ(whole.summary.rows.at("sensitivity.csv"), 3 * 2);  // run01's two design points
  for (const char* table : {"population.csv", "convergence.csv", "curves/bump_steer.csv", "sensitivity.csv"})
    expect_cut_refused(table);
  EXPECT_EQ(hardpoint("report run -o run/report.html").status, 0);
}

TEST_F(RunDirTest, ARunWithoutAFeasibleDesignIsWrittenWholeAndSaysSo) {
  // Every tie-rod point within 1 micrometre of the lower ball joint: no design assembles.
  study("infeasible.yaml", {{"sphere: {centre: [133.8, 750.0, 191.2], radius: 50}",
                             "sphere: {centre: [47.0, 780.0, 150.0], radius: 0.001}"}});
  const Outcome r = hardpoint("optimize infeasible.yaml --generations 2 --out run");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no feasible design among those evaluated"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "best.yaml"));
  const io::RunDir run = io::read_run_dir(dir_ / "run");  // summary, objectives, points, geometry
  EXPECT_DOUBLE_EQ(run.objectives.at(0).best_fitness, run.objectives.at(0).baseline_fitness);
  EXPECT_EQ(hardpoint("report run -o run/report.html").status, 0);
  EXPECT_GT(run.summary.rows.at("infeasible.csv"), 0);
  expect_cut_refused("infeasible.csv");
}

// A study whose every design has no instantaneous pitch axis. The car is the kinematics
// tests' planar double wishbone (test::Planar): every pivot axis along X, the tie rods parallel
// to the lower arms, so every point of a corner moves in a plane x = const of the body and each
// contact patch moves along the body's z axis. A side's front and rear lines through the patches
// normal to those velocities are then parallel, and apart as soon as the body pitches: the
// pitch centre is at infinity from the first pitch step on. The baseline tilts the front upper
// pivot axis (CHAS_UppFor 20 mm up: the front line slopes, the centre is finite); the design
// region, one point, puts it back level on both sides.
TEST_F(RunDirTest, ADesignWithoutAnInstantaneousAxisIsInfeasibleByThatReason) {
  ModelSpec car = test::Planar{}.spec();
  at(car.axle(Axle::Front).left, "CHAS_UppFor").z() += 20;  // (100, 300, 470)
  io::write_model_spec(car, dir_ / "planar.yaml");
  spit(dir_ / "pitch.yaml", R"(name: no pitch centre
model: planar.yaml
design:
  - {point: CHAS_UppFor, axle: front, box: [[100, 300, 450], [100, 300, 450]]}
evaluations:
  heave: {motion: heave, range: [-10, 10, 5]}
  pitch: {motion: pitch, range: [-1, 1, 0.5], pitch_axis: instant}
objectives:
  - {name: camber, evaluation: pitch, channel: camber_fl, target: 0}
ga:
  population: 6
  generations: 2
  seed: 1
  threads: 1
)");
  const Outcome r = hardpoint("optimize pitch.yaml --out run");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no feasible design among those evaluated"));
  // infeasible.csv -> summary.json and convergence.csv, read back: one reason, every evaluation.
  const io::RunDir run = io::read_run_dir(dir_ / "run");
  EXPECT_GT(run.summary.failed_evaluations, 0);
  EXPECT_EQ(run.summary.failed_evaluations, run.summary.evaluations);
  EXPECT_EQ(run.infeasible.total, run.summary.failed_evaluations);
  ASSERT_EQ(run.infeasible.reasons.size(), 1u);
  const io::Infeasible::Reason& reason = run.infeasible.reasons[0];
  // From the first pitch step on, and the sweep walks up first: pitch +0.5 deg.
  EXPECT_EQ(reason.kind + "/" + reason.evaluation + "/" + reason.step + "/" + reason.corner + "/" + reason.status,
            "instant_axis/pitch/pitch +0.5 deg//");
  EXPECT_EQ(reason.count, run.summary.evaluations);
  const study::Study s = io::read_study(dir_ / "pitch.yaml");
  std::size_t counted = 0;
  for (const study::FailureCounts& generation : io::read_failures(dir_ / "run", s, run.summary.generations + 1))
    for (const auto& [why, count] : generation) {
      EXPECT_EQ(why.kind, study::FailureReason::Kind::InstantAxis);
      EXPECT_EQ(s.evaluations.at(why.evaluation).name, "pitch");
      EXPECT_EQ(why.step, 3u);  // pitch -1 to 1 by 0.5: +0.5 is step 3
      counted += count;
    }
  EXPECT_EQ(counted, std::size_t(run.summary.evaluations));
  const std::string convergence = slurp(dir_ / "run" / "convergence.csv");
  EXPECT_THAT(convergence.substr(0, convergence.find('\n')), ::testing::EndsWith(",infeasible_instant_axis"));
  std::istringstream rows(convergence.substr(convergence.find('\n') + 1));
  for (std::string row; std::getline(rows, row);) {  // the last column counts every failure of the row
    const std::string last = row.substr(row.rfind(',') + 1);
    std::istringstream fields(row);
    std::string field;
    for (int i = 0; i <= 11; ++i) std::getline(fields, field, ',');  // 12th column: infeasible
    EXPECT_EQ(last, field) << row;
    EXPECT_NE(last, "0") << row;
  }
  EXPECT_EQ(hardpoint("report run -o run/report.html").status, 0);
  EXPECT_THAT(slurp(dir_ / "run" / "report.html"),
              HasSubstr("instantaneous roll or pitch axis is undefined or does not settle</td><td>pitch</td><td>pitch "
                        "+0.5 deg</td>"));
  // The level design on its own: evaluate names the motion, the step and the missing centre.
  at(car.axle(Axle::Front).left, "CHAS_UppFor").z() -= 20;
  io::write_model_spec(car, dir_ / "level.yaml");
  const Outcome level = hardpoint("evaluate pitch.yaml --design level.yaml");
  EXPECT_NE(level.status, 0);
  EXPECT_THAT(level.err, HasSubstr("pitch: pitch +0.5 deg: the instantaneous pitch axis is undefined (a pitch centre is at infinity)"));
}

// infeasible.csv through its writer and reader: every kind of reason, a known and an unknown
// step; a file written before steps were logged (no step column) reads with unknown steps; a
// step that is not one of its evaluation's is refused, naming the file, row and column.
TEST_F(RunDirTest, InfeasibleReasonsSurviveTheWriterAndTheReader) {
  using study::FailureReason;
  using Kind = FailureReason::Kind;
  const study::Study s = test::infeasible_study();  // "small" heave -1..1 by 1, "heave" -40..40 by 10
  const std::vector<study::FailureCounts> log{
      {{{Kind::Model}, 1},
       {{Kind::Sweep, 1, Corner::FL, SolveStatus::NotConverged, 7}, 3},
       {{Kind::InstantAxis, 0, {}, {}, 0}, 2}},
      {{{Kind::NonFinite}, 4}, {{Kind::Sweep, 1, Corner::RR, SolveStatus::Singular, std::nullopt}, 5}}};
  io::write_failures(dir_, s, log);
  const std::string csv = slurp(dir_ / "infeasible.csv");
  EXPECT_THAT(csv, HasSubstr("generation,kind,evaluation,step,corner,status,count\n"));
  EXPECT_THAT(csv, HasSubstr("\n0,sweep,heave,heave +30 mm,fl,not_converged,3\n"));
  EXPECT_THAT(csv, HasSubstr("\n0,instant_axis,small,heave -1 mm,,,2\n"));
  EXPECT_THAT(csv, HasSubstr("\n1,sweep,heave,,rr,singular,5\n"));
  EXPECT_EQ(io::read_failures(dir_, s, 2), log);

  spit(dir_ / "infeasible.csv", "generation,kind,evaluation,corner,status,count\n"
                                "0,model,,,,1\n0,sweep,heave,fl,not_converged,3\n1,instant_axis,small,,,2\n");
  const std::vector<study::FailureCounts> old{
      {{{Kind::Model}, 1}, {{Kind::Sweep, 1, Corner::FL, SolveStatus::NotConverged}, 3}},
      {{{Kind::InstantAxis, 0}, 2}}};
  EXPECT_EQ(io::read_failures(dir_, s, 2), old);

  spit(dir_ / "infeasible.csv", "generation,kind,evaluation,step,corner,status,count\n"
                                "0,sweep,heave,heave +35 mm,fl,not_converged,3\n");
  try {
    io::read_failures(dir_, s, 1);
    ADD_FAILURE() << "a step between two of the sweep's was read";
  } catch (const io::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("infeasible.csv: data row 1, column \"step\": \"heave +35 mm\" is not a step of "
                                    "evaluation heave (heave -40 mm to heave +40 mm)"));
  }
}

TEST_F(RunDirTest, StudyTextAndNamesAreCheckedWhenRead) {
  study("utf8.yaml", {{"name: Parametric study run 1", "name: run \xff"}});
  Outcome r = hardpoint("optimize utf8.yaml --generations 2 --out run");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("utf8.yaml:4: study.name: not valid UTF-8"));
  EXPECT_FALSE(fs::exists(dir_ / "run" / "run.json"));

  study("clash.yaml", {{"  - {name: bump_steer, evaluation: heave, channel: toe_fl, target: 0}",
                        "  - {name: 'toe?', evaluation: heave, channel: toe_fl, target: 0}\n"
                        "  - {name: 'toe!', evaluation: heave, channel: toe_fl, target: 1}"}});
  r = hardpoint("optimize clash.yaml --generations 2 --out run");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("objectives[1]: the name 'toe!' and objectives[0]'s 'toe?' both write curves/toe_.csv"));
}

}  // namespace
}  // namespace hardpoint
