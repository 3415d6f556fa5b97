// hardpoint's exit status, as the README promises it: 0 done (and --help, --version), 1 bad
// input (usage errors included, whatever CLI11's own code), 2 could not finish, 3 I/O failure.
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
// not at all: an export whose vehicle file cannot be written leaves none of its siblings.
TEST(Outputs, AMultiFileExportRefusesDashAndAppearsWholeOrNotAtAll) {
  const fs::path dir = fs::temp_directory_path() / ("hp_export_" + std::to_string(::getpid()));
  fs::create_directories(dir / "car.json");  // the vehicle file's name is taken by a directory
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
  EXPECT_THAT(left, ::testing::ElementsAre("car.json")) << "only the directory that was there";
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
