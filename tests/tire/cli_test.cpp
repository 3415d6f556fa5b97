// The `tire` and `loads` commands, parsed and run as `hardpoint` would.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/tire_commands.hpp"
#include "io/model_file.hpp"
#include "tests/kinematics/test_models.hpp"
#include "tests/tire/files.hpp"

namespace hardpoint::cli {
namespace {

using ::testing::HasSubstr;

std::string run(const std::string& command_line) {
  CLI::App app;
  add_tire_commands(app);
  testing::internal::CaptureStdout();
  try {
    app.parse(command_line, false);
  } catch (...) {
    testing::internal::GetCapturedStdout();
    throw;
  }
  return testing::internal::GetCapturedStdout();
}

const std::string kGt3 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";
const std::string kTable13 =
    " --speed 120 --lateral-g 1.65 --cla 2.27 --downforce-front 0.328 --air-density 1.12 --lltd-front 0.5367";

// Table 13 with the GT3 model's tracks: eq. 32-39 with m g, worked by hand in load_transfer_test.
TEST(TireCli, LoadsOfTheGt3Model) {
  const std::string out = run("loads " + kGt3 + kTable13);
  EXPECT_THAT(out, HasSubstr("downforce              1412.4 N (front 463.3, rear 949.2)"));
  EXPECT_THAT(out, HasSubstr("fl 645.6  fr 6225.6  rl 1827.3  rr 6644.1"));

  const auto j = nlohmann::json::parse(run("loads " + kGt3 + kTable13 + " --json"));
  EXPECT_NEAR(j["tire_load_N"]["fl"].get<double>(), 645.62, 0.01);
  EXPECT_NEAR(j["lateral_transfer_N"]["front"].get<double>(), 2789.96, 0.01);
}

// Without --lltd-front the LLTD is the front share of the model's roll stiffness. By hand:
// test::Planar has the same geometry, motion ratio MR and track t on both axles, so each
// axle's roll stiffness 2 k MR^2 (t/2)^2 is proportional to its spring rate k, and with
// k = 50 front and 80 rear N/mm the LLTD is 50 / (50 + 80) = 0.384615.
TEST(TireCli, LoadsTakeTheLltdFromTheModelsRollStiffnessesUnlessGiven) {
  const auto dir = std::filesystem::path(HARDPOINT_BINARY_DIR) / "tire_cli_test";
  std::filesystem::create_directories(dir);
  ModelSpec spec = hardpoint::test::Planar{}.spec();
  const std::string plain = (dir / "planar.yaml").string(), rated = (dir / "planar_rates.yaml").string();
  io::write_model_spec(spec, plain);
  spec.axle(Axle::Front).spring_rate = 50;
  spec.axle(Axle::Rear).spring_rate = 80;
  io::write_model_spec(spec, rated);
  const std::string manoeuvre = " --speed 100 --lateral-g 1 --cla 0 --downforce-front 0.5 --air-density 1.2 --json";
  const auto from_model = nlohmann::json::parse(run("loads " + rated + manoeuvre));
  EXPECT_NEAR(from_model["lltd_front"].get<double>(), 50.0 / 130.0, 1e-9);
  EXPECT_THAT(from_model["lltd_from"].get<std::string>(), HasSubstr("roll stiffnesses"));
  // The lateral transfer m g A_y h / t = 1000 * 9.81 * 1 * 300 / 1600 N, split by the LLTD.
  EXPECT_NEAR(from_model["lateral_transfer_N"]["front"].get<double>(), 1000 * 9.81 * 300 / 1600 * 50 / 130, 1e-6);
  const auto given = nlohmann::json::parse(run("loads " + rated + manoeuvre + " --lltd-front 0.6"));
  EXPECT_EQ(given["lltd_front"].get<double>(), 0.6);  // the flag wins
  EXPECT_THAT([&] { run("loads " + plain + manoeuvre); },
              ::testing::ThrowsMessage<io::InputError>(HasSubstr("no front.spring_rate: give --lltd-front")));
}

TEST(TireCli, LoadsRejectsOutOfRangeOptions) {
  EXPECT_THROW(run("loads " + kGt3 +
                   " --speed 120 --lateral-g 1.65 --cla 2.27 --downforce-front 1.3 --air-density 1.12 "
                   "--lltd-front 0.5"),
               CLI::ValidationError);
  EXPECT_THROW(run("loads " + kGt3 + " --speed 120"), CLI::RequiredError);
  // A number too large to compute with (1e308 km/h squared is infinite) is refused where it is read.
  for (const char* bad : {" --speed 1e308", " --speed nan", " --lateral-g inf", " --longitudinal-g nan"})
    EXPECT_THROW(run("loads " + kGt3 + kTable13 + bad), CLI::ValidationError) << bad;
}

TEST(TireCli, TireWritesCurvesAsCsvAndHtml) {
  const auto dir = std::filesystem::path(HARDPOINT_BINARY_DIR) / "tire_cli_test";
  std::filesystem::create_directories(dir);
  const std::string out = run("tire " + tire::test::shipped("mf_185_80R14.tir").string() +
                              " --loads 2000,6000 --camber=0,-2,-4 --csv " + (dir / "c.csv").string() +
                              " --plot " + (dir / "p.html").string());
  EXPECT_THAT(out, HasSubstr("PAC2002, measured on the left), outside wheel"));
  EXPECT_THAT(out, HasSubstr("best camber [deg]"));
  EXPECT_THAT(out, HasSubstr("-15.00 (limit)"));  // this file's friction grows with camber

  const std::string csv = tire::test::text_of(dir / "c.csv");
  // 2 loads x 3 cambers x 121 slip angles, 3 peak curves and the best camber over 41 loads.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 3 * 121 + 3 * 41 + 41);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "curve,load_N,camber_deg,slip_deg,fy_N");
  const std::string html = tire::test::text_of(dir / "p.html");
  std::size_t svgs = 0;
  for (auto at = html.find("<svg xmlns"); at != std::string::npos; at = html.find("<svg xmlns", at + 1))
    ++svgs;
  EXPECT_EQ(svgs, 4u);  // one standalone <svg> per plot
}

TEST(TireCli, TireRejectsBadOptions) {
  const std::string file = tire::test::shipped("mf_185_80R14.tir").string();
  EXPECT_THROW(run("tire " + file + " --loads 2000,-5"), CLI::ValidationError);
  EXPECT_THROW(run("tire " + file + " --loads 2000 --wheel middle"), CLI::ValidationError);
  EXPECT_THROW(run("tire /nonexistent.tir --loads 2000"), IoError);  // exit 3: an input that cannot be read
  for (const char* loads : {"1e308", "nan", "inf"})
    EXPECT_THROW(run("tire " + file + " --loads " + loads), CLI::ValidationError) << loads;
}

// Loads and cambers outside what the file was fitted for are computed, with the same note.
TEST(TireCli, NotesLoadsAndCambersOutsideTheFilesRanges) {
  const std::string file = tire::test::shipped("mf_185_80R14.tir").string();  // 190..8550 N, +-15 deg
  testing::internal::CaptureStderr();
  run("tire " + file + " --loads 9000 --camber=-20,-2");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_THAT(err, HasSubstr("note: 9000 N is outside the file's load range 190..8550 N"));
  EXPECT_THAT(err, HasSubstr("note: camber -20 deg (inclination 20 deg) is outside the file's inclination range"));
  EXPECT_THAT(err, ::testing::Not(HasSubstr("camber -2 deg")));
}

}  // namespace
}  // namespace hardpoint::cli
