// hardpoint's exit status, as the README promises it: 0 done (and --help, --version), 1 bad
// input (usage errors included, whatever CLI11's own code), 2 could not finish, 3 I/O failure;
// Audit: one hostile case for every reader and kind of output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/files.hpp"

namespace {

namespace fs = std::filesystem;
using hardpoint::test::slurp;
using ::testing::HasSubstr;

struct Outcome {
  int status;
  std::string out, err;
};

Outcome hardpoint(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("hp_exit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(HARDPOINT_BINARY_DIR) + "/hardpoint " + args + " >" +
                          (dir / "out").string() + " 2>" + (dir / "err").string();
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

const std::string kGt3 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";
const std::string kTire = std::string(HARDPOINT_SOURCE_DIR) + "/examples/tires/mf_185_80R14.tir";

TEST(ExitStatus, HelpAndVersionAreZero) {
  EXPECT_EQ(hardpoint("--help").status, 0);
  EXPECT_EQ(hardpoint("--version").status, 0);
  EXPECT_EQ(hardpoint("simulate --help").status, 0);
}

TEST(ExitStatus, UsageErrorsAreOne) {
  EXPECT_EQ(hardpoint("").status, 1);                                         // CLI11: 106
  EXPECT_EQ(hardpoint("simulate " + kGt3).status, 1);                          // required option
  EXPECT_EQ(hardpoint("check " + kGt3 + " --bogus").status, 1);                // extras: 109
  EXPECT_EQ(hardpoint("tire " + kTire + " --loads 1000 --camber 99").status, 1);  // validation: 105
  EXPECT_EQ(hardpoint("tire " + kTire + " --loads x").status, 1);              // conversion
}

TEST(ExitStatus, AnInputThatCannotBeReadIsThree) {
  for (const std::string args : {"check /nonexistent.yaml", "tire /nonexistent.tir --loads 1000 --camber 0",
                                 "report /nonexistent -o /dev/null", "import /nonexistent.sub -o /dev/null"}) {
    const Outcome r = hardpoint(args);
    EXPECT_EQ(r.status, 3) << args << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("/nonexistent")) << args;
    EXPECT_THAT(r.err, HasSubstr(": no such ")) << args;
  }
  const Outcome dir = hardpoint("check " + std::string(HARDPOINT_SOURCE_DIR));
  EXPECT_EQ(dir.status, 3);
  EXPECT_THAT(dir.err, HasSubstr(": is a directory, expected a model or study file"));
  // A load-case input is named as one, by `forces` and `simulate` alike.
  for (const std::string& command : {"forces " + kGt3, "simulate " + kGt3 + " --motion heave --range 0:0:1"}) {
    const Outcome cases = hardpoint(command + " --case " + std::string(HARDPOINT_SOURCE_DIR));
    EXPECT_EQ(cases.status, 3) << command;
    EXPECT_THAT(cases.err, HasSubstr(std::string(HARDPOINT_SOURCE_DIR) + ": is a directory, expected a load-case file"))
        << command << ": " << cases.err;
  }
}

TEST(ExitStatus, AFullDiskIsThreeAndSaysSo) {
  const Outcome r = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:5 --csv /dev/full");
  EXPECT_EQ(r.status, 3);
  EXPECT_THAT(r.err, HasSubstr("error: /dev/full: cannot write: No space left on device"));
}

// With "-" standard output carries the data alone (it can be piped into a parser); the text
// for people (the static table, the summary line, "wrote ...") goes to standard error.
TEST(Outputs, DashIsStandardOutputWithTheDataAlone) {
  const std::string run01 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/run01.yaml";
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml";
  const std::pair<std::string, std::string> cases[] = {
      {"simulate " + kGt3 + " --motion heave --range -10:10:5 --csv -", "heave_mm,"},
      {"simulate " + kGt3 + " --motion heave --range -10:10:5 --json -", "{"},
      {"tire " + kTire + " --loads 2000 --csv -", "curve,load_N,"},
      {"evaluate " + run01 + " --design " + model + " --csv -", "objective,motion,channel,unit,scaling,fitness,share\n"},
      {"export " + kGt3 + " --format csv -o -", "name,axle,side,x,y,z\n"}};
  for (const auto& [args, start] : cases) {
    const Outcome r = hardpoint(args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_TRUE(r.out.starts_with(start)) << args << ": standard output begins " << r.out.substr(0, 80);
    EXPECT_FALSE(r.err.empty()) << args << ": the text for people goes to standard error";
  }
  const Outcome json = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:5 --json -");
  EXPECT_TRUE(json.out.ends_with("}\n")) << json.out.substr(json.out.size() - 40);
  EXPECT_FALSE(fs::exists("-"));
  const Outcome twice = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:5 --csv - --json -");
  EXPECT_EQ(twice.status, 1);
  EXPECT_THAT(twice.err, HasSubstr("only one output can be standard output"));
}

TEST(Outputs, QuietLeavesStandardOutputEmpty) {
  const fs::path csv = fs::temp_directory_path() / ("hp_quiet_" + std::to_string(::getpid()) + ".csv");
  const Outcome r = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:5 --quiet --csv " + csv.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_THAT(slurp(csv), HasSubstr("heave_mm,"));
  fs::remove(csv);
}

// /dev/stdout is this process's own standard output, written directly, into a pipe too (it
// used to be followed into /proc/self/fd, where no temporary can be made: exit 3).
TEST(Outputs, DevStdoutIsWrittenDirectly) {
  const Outcome file = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:5 --csv /dev/stdout");
  EXPECT_EQ(file.status, 0) << file.err;
  EXPECT_TRUE(file.out.starts_with("heave_mm,")) << file.out.substr(0, 80);
  const fs::path piped = fs::temp_directory_path() / ("hp_piped_" + std::to_string(::getpid()));
  const std::string cmd = std::string(HARDPOINT_BINARY_DIR) + "/hardpoint simulate " + kGt3 +
                          " --motion heave --range -10:10:5 --csv /dev/stdout 2>/dev/null | cat >" + piped.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string out = slurp(piped);
  EXPECT_TRUE(out.starts_with("heave_mm,")) << out.substr(0, 80);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 6);  // the header and 5 steps
  fs::remove(piped);
}

// A format of several files cannot go to standard output, and a set of files appears whole or
// not at all: an export whose last file cannot be written leaves none of the others.
TEST(Outputs, AMultiFileExportRefusesDashAndAppearsWholeOrNotAtAll) {
  const fs::path dir = fs::temp_directory_path() / ("hp_export_" + std::to_string(::getpid()));
  fs::create_directories(dir / "car_rear_tire.json");  // the rear tyre file's name is taken by a directory
  for (const char* format : {"adams", "chrono"}) {
    const Outcome dash = hardpoint("export " + kGt3 + " --format " + format + " -o -");
    EXPECT_EQ(dash.status, 1) << format;
    EXPECT_THAT(dash.err, HasSubstr("give a file name, not '-'")) << format;
    EXPECT_EQ(dash.out, "") << format;
  }
  EXPECT_FALSE(fs::exists("-_front.sub"));
  const Outcome r = hardpoint("export " + kGt3 + " --format chrono -o " + (dir / "car.json").string());
  EXPECT_EQ(r.status, 3) << r.err;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_THAT(left, ::testing::ElementsAre("car_rear_tire.json")) << "only the directory that was there";
  fs::remove_all(dir);
}

TEST(ExitStatus, CheckFailsOnAModelItCannotSolve) {
  // The front tie rod moved onto the line of the lower arm's front link, CHAS_LowFor +
  // t (UPRI_LowPnt - CHAS_LowFor) at t = -0.2 and 0.5 (exact in 4 decimals): its Jacobian row
  // is that link's, so the linkage is singular at the static position.
  std::ifstream in(kGt3);
  std::stringstream text;
  text << in.rdbuf();
  const std::string gt3 = text.str();
  std::string edited = gt3;
  for (auto [from, to] : {std::pair{"CHAS_TiePnt: [64.998, 472.384, 240.045]", "CHAS_TiePnt: [165.3418, 336.3134, 102.9706]"},
                          std::pair{"UPRI_TiePnt: [110.913, 786.942, 287.943]", "UPRI_TiePnt: [67.7415, 618.5415, 127.7205]"}}) {
    const std::size_t at = edited.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    edited.replace(at, std::string_view(from).size(), to);
  }
  ASSERT_THAT(gt3, HasSubstr("CHAS_LowFor: [137.456, 416.950, 110.042]"));
  ASSERT_THAT(gt3, HasSubstr("UPRI_LowPnt: [-1.973, 820.133, 145.399]"));
  const fs::path model = fs::temp_directory_path() / ("hp_exit_cfactor_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(model) << edited;
  const Outcome r = hardpoint("check " + model.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(model.string() + ": the static position cannot be solved: heave +0 mm: corner fl"));
  EXPECT_THAT(r.err, HasSubstr("singular Jacobian"));
}

TEST(ExitStatus, NumbersOnTheCommandLineAreNotSaturated) {
  const std::string study = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/run01.yaml --out /nonexistent/x";
  for (const char* bad : {"--seed -1", "--seed 18446744073709551616", "--evaluations -1", "--threads 0",
                          "--threads 100000", "--population 1e12"}) {
    const Outcome r = hardpoint("optimize " + study + " " + bad);
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_THAT(r.err, HasSubstr("expected a whole number from")) << bad;
  }
  const Outcome twice = hardpoint("simulate " + kGt3 + " --motion heave=10 --motion heave --range -10:10:5");
  EXPECT_EQ(twice.status, 1);
  EXPECT_THAT(twice.err, HasSubstr("--motion heave: heave is given twice"));
}

}  // namespace

namespace {

using hardpoint::test::spit;

// The file `from` with its first `what` replaced by `by`, written as `name` in `dir`.
fs::path edited(const fs::path& dir, const std::string& name, const std::string& from, const std::string& what,
                const std::string& by) {
  std::string text = slurp(from);
  const std::size_t at = text.find(what);
  if (at == std::string::npos) throw std::logic_error(from + ": no '" + what + "' to edit");
  spit(dir / name, text.replace(at, what.size(), by));
  return dir / name;
}

// Every reader, every kind of output and every exit status of docs/errors.md, one hostile case
// each: the status, and the file (or option) with what was wrong in the message.
TEST(Audit, EveryReaderAndOutputHasItsStatusAndSaysWhere) {
  const fs::path dir = fs::temp_directory_path() / ("hp_audit_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "empty");
  const fs::path src(HARDPOINT_SOURCE_DIR), data = src / "tests/io/data";
  const std::string d = dir.string() + "/";
  const std::string model = edited(dir, "model.yaml", kGt3, "UPRI_LowPnt: [-1.973,", "UPRI_LowPnt: [-1.9x3,").string();
  const std::string study = edited(dir, "study.yaml", src / "examples/parametric/run01.yaml", "model: model.yaml",
                                   "model: " + (src / "examples/parametric/model.yaml").string()).string();
  const std::string bad_study = edited(dir, "bad_study.yaml", study, "seed: 1", "seed: -1").string();
  const std::string tir = edited(dir, "dup.tir", kTire, "PCY1 ", "PCY1 = 9\nPCY1 ").string();
  spit(dir / "bad.json", "{\"Name\": \"car\",\n \"Type\": }\n");
  const std::string sub = edited(dir, "front.sub", data / "adams/gt3_front.sub", "'lca_rear'",
                                 "'lca_front'  'left/right'  1 2 3\n'lca_rear'").string();
  fs::copy_file(data / "adams/gt3_rear.sub", dir / "rear.sub");
  const std::string csv = edited(dir, "open.csv", data / "csv/gt3.csv", "CHAS_LowAft,", "\"CHAS_LowAft,").string();
  fs::create_directories(dir / "run");
  spit(dir / "run/summary.json", "{\"study\": ");
  spit(dir / "cases.yaml", "cases:\n  a:\n    fl: {Fz: 1000, Fz: 5}\n    fr: {}\n    rl: {}\n    rr: {}\n");
  spit(dir / "afile", "");
  const std::string fsae = (src / "examples/fsae/model.yaml").string(), sweep = " --motion heave --range -10:10:5";
  struct Case {
    std::string args;
    int status;
    std::string says;
  };
  const Case cases[] = {
      // 1: bad input, in every reader
      {"check " + model, 1, d + "model.yaml:19: "},
      {"optimize " + bad_study + " --out " + d + "r1", 1, d + "bad_study.yaml:21: "},
      {"tire " + tir + " --loads 2000", 1, d + "dup.tir:151: [LATERAL_COEFFICIENTS] PCY1 repeated (first at line 150)"},
      {"import " + d + "bad.json -o " + d + "x.yaml", 1, d + "bad.json:2: invalid JSON"},
      {"import " + sub + " " + d + "rear.sub -o " + d + "x.yaml", 1, d + "front.sub:25: "},
      {"import " + csv + " -o " + d + "x.yaml", 1, d + "open.csv:3: a quote (\") is not closed on this line"},
      {"report " + d + "run -o " + d + "r.html", 1, d + "run/summary.json:1: invalid JSON"},
      {"forces " + fsae + " --case " + d + "cases.yaml --quiet", 1, d + "cases.yaml:3: cases.a.fl.Fz is given twice"},
      {"tire " + kTire + " --loads 1e300", 1, "--loads: expected a number, got '1e300': 1e+300 is too large"},
      // 1: an output that cannot be one
      {"simulate " + kGt3 + sweep + " --csv ''", 1, "--csv: an empty value"},
      {"export " + kGt3 + " --format adams -o " + d + "empty", 1, "give a file name, not the directory '" + d + "empty'"},
      {"export " + kGt3 + " --format chrono -o " + d + "empty/", 1, "give a file name, not the directory"},
      {"optimize " + study + " --out -", 1, "a run is a directory of files; give its name, not '-'"},
      // 2: ran, could not finish
      {"simulate " + fsae + " --motion heave --range -100:0:5 --quiet", 2, "the rocker's rod cannot reach"},
      // 3: a file that cannot be read or written
      {"report " + d + "empty -o " + d + "r.html", 3, d + "empty/summary.json: no such file; is " + d + "empty a run directory"},
      {"simulate " + kGt3 + sweep + " --quiet --csv " + d + "empty", 3, d + "empty: cannot write: Is a directory"},
      {"simulate " + kGt3 + sweep + " --quiet --csv " + d + "no/x.csv", 3, d + "no/x.csv: cannot create a file in " + d + "no"},
      {"optimize " + study + " --out " + d + "afile", 3, d + "afile: cannot create the run directory: "},
      {"pick " + d + "nothere --design 0 -o " + d + "x.yaml", 3, d + "nothere: no such directory"},
  };
  for (const Case& c : cases) {
    const Outcome r = hardpoint(c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.says)) << c.args;
  }
  EXPECT_FALSE(fs::exists(d + "x.yaml"));  // no import was written
  EXPECT_FALSE(fs::exists(d + "empty_front.sub") || fs::exists(d + "empty/_front.sub"));
  EXPECT_FALSE(fs::exists("-"));
  fs::remove_all(dir);
}

}  // namespace
