// hardpoint's exit status, as the README promises it: 0 done (and --help, --version), 1 bad
// input (usage errors included, whatever CLI11's own code), 2 could not finish, 3 I/O failure.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

TEST(ExitStatus, DashIsStandardOutput) {
  const Outcome r = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:5 --csv -");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\nheave_mm,"));
  EXPECT_FALSE(fs::exists("-"));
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
