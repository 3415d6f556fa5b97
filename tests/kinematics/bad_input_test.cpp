// Bad input through the command line, as a user meets it: a clear message naming the file,
// line or key, and a non-zero exit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string out, err;
};

Outcome hardpoint(const std::string& args) {
  const fs::path dir = fs::temp_directory_path() / ("hp_bad_input_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(HARDPOINT_BINARY_DIR) + "/hardpoint " + args + " >" +
                          (dir / "out").string() + " 2>" + (dir / "err").string();
  const int raw = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

std::string example_text(const std::string& example) {
  std::ifstream f(std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + example);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Writes the example model with `from` replaced by `to` (first occurrence).
std::string variant_of(const std::string& example, const std::string& name, const std::string& from,
                       const std::string& to) {
  std::string text = example_text(example);
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const fs::path p = fs::temp_directory_path() / (name + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  return variant_of("gt3/gt3.yaml", name, from, to);
}
const std::string kStrut = "macpherson/model.yaml";
const std::string kFsae = "fsae/model.yaml";

void expect_error(const Outcome& r, const std::string& pattern) {
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << "stderr was: " << r.err;
}

TEST(BadInput, MissingFile) {
  expect_error(hardpoint("check /nonexistent/model.yaml"), "/nonexistent/model.yaml: no such file");
}

TEST(BadInput, MalformedYaml) {
  const std::string f = variant("malformed", "  mass: 1420", "  mass: [1420");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: invalid YAML");
}

TEST(BadInput, MissingPoint) {
  const std::string f = variant("missing", "    CHAS_TiePnt: [64.998, 472.384, 240.045]\n", "");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.hardpoints: missing point CHAS_TiePnt");
}

TEST(BadInput, DuplicatedPoint) {
  const std::string f = variant("duplicated", "    CHAS_TiePnt: [64.998, 472.384, 240.045]\n",
                                "    CHAS_TiePnt: [64.998, 472.384, 240.045]\n    CHAS_TiePnt: [1, 2, 3]\n");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.hardpoints.CHAS_TiePnt is given twice");
}

TEST(BadInput, CoincidentPoints) {
  const std::string f = variant("coincident", "CHAS_LowAft: [-249.314, 415.522, 146.651]",
                                "CHAS_LowAft: [137.456, 416.950, 110.042]");
  expect_error(hardpoint("check " + f), "front axle, left side: CHAS_LowFor and CHAS_LowAft coincide");
}

TEST(BadInput, NotANumber) {
  const std::string f = variant("nan", "cg_height: 388", "cg_height: tall");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: vehicle.cg_height: expected a number, got 'tall'");
}

// Values no physical car has are refused with the range, however small (a cg_height of
// 1e-300 mm gave an anti-dive of 4.9e302 %).
TEST(BadInput, ValuesOutsideAPhysicalCarAreRefusedWithTheRange) {
  expect_error(hardpoint("check " + variant("cg", "cg_height: 388", "cg_height: 1e-300")),
               "vehicle.cg_height: expected 50 to 3000 mm, got 1e-300");
  expect_error(hardpoint("check " + variant("mass", "mass: 1420", "mass: 0.001")),
               "vehicle.mass: expected 50 to 50000 kg, got 0.001");
  expect_error(hardpoint("check " + variant("cfactor", "c_factor: 60.4", "c_factor: 1e8")),
               "front axle: steering.c_factor: expected 10 to 500 mm per steering-wheel revolution, got 1e\\+08");
  // 137 m ahead of its wheel: the wheel centre is 868.517 mm out and half the 663 mm tyre up, so
  // the point is sqrt(137456^2 + 451.567^2 + 221.458^2) = 137456.9 mm from it.
  expect_error(hardpoint("check " + variant("far", "CHAS_LowFor: [137.456,", "CHAS_LowFor: [137456,")),
               "front axle, left side: CHAS_LowFor: expected 0 to 5000 mm from the corner's wheel centre, got 137457");
  // Every hardpoint in metres (the wheels still in mm): the front linkage spans under 2 mm.
  std::istringstream gt3(example_text("gt3/gt3.yaml"));
  std::ostringstream metres;
  const std::regex point(R"((\s+[A-Z]{4}_\w+: \[)([-0-9.]+), ([-0-9.]+), ([-0-9.]+)(\].*))");
  std::smatch m;
  for (std::string line; std::getline(gt3, line);)
    metres << (std::regex_match(line, m, point) ? m.str(1) + std::to_string(std::stod(m.str(2)) / 1000) + ", " +
                                                       std::to_string(std::stod(m.str(3)) / 1000) + ", " +
                                                       std::to_string(std::stod(m.str(4)) / 1000) + m.str(5)
                                                 : line)
           << '\n';
  const fs::path f = fs::temp_directory_path() / ("hp_metres_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(f) << metres.str();
  expect_error(hardpoint("check " + f.string()),
               "front axle, left side: the hardpoints span [01]\\.[0-9]+ mm \\([A-Z]{4}_\\w+ to [A-Z]{4}_\\w+\\), expected at "
               "least 50 mm: a file in metres read as mm\\?");
}

TEST(BadInput, UnknownKey) {
  const std::string f = variant("unknown", "  half_track: 868.517", "  half_trak: 868.517");
  expect_error(hardpoint("check " + f), "unknown key front.wheel.half_trak");
}

TEST(BadInput, HorizontalKingpinIsRefused) {
  // UPRI_UppPnt at UPRI_LowPnt's height: caster and KPI would be 90 deg, scrub and trail NaN.
  const std::string f = variant("kingpin", "UPRI_UppPnt: [-66.624, 752.534, 445.662]",
                                "UPRI_UppPnt: [-66.624, 752.534, 145.399]");
  expect_error(hardpoint("check " + f), "front axle, left side: UPRI_UppPnt is not above UPRI_LowPnt: the steering "
                                        "axis UPRI_LowPnt-UPRI_UppPnt must rise");
  const std::string strut = variant_of(kStrut, "strut_kingpin", "CHAS_StrPnt: [-30.0, 560.0, 750.0]",
                                       "CHAS_StrPnt: [-30.0, 560.0, 100.0]");
  expect_error(hardpoint("check " + strut), "front axle, left side: CHAS_StrPnt is not above UPRI_LowPnt");
}

TEST(BadInput, ZeroStep) {
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";
  expect_error(hardpoint("simulate " + model + " --motion heave --range -50:50:0"),
               "sweep range: step must be positive");
}

TEST(BadInput, LinkThatCannotReachStopsTheSweepAndSaysWhere) {
  // 400 mm of rebound pulls the uprights past the arms' reach.
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";
  const fs::path csv = fs::temp_directory_path() / ("reach" + std::to_string(::getpid()) + ".csv");
  const Outcome r = hardpoint("simulate " + model + " --motion heave --range 0:400:20 --csv " + csv.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("heave \\+[0-9]+ mm: corner (fl|fr|rl|rr) could not be assembled")))
      << r.err;
  // The steps solved before are kept, and the file says where it stopped.
  std::ifstream f(csv);
  std::string line, last;
  int rows = 0;
  while (std::getline(f, line)) {
    rows += !line.empty() && line[0] != '#' ? 1 : 0;
    last = line;
  }
  EXPECT_GT(rows, 2);
  EXPECT_EQ(last.rfind("# stopped: heave", 0), 0u) << last;
}


TEST(BadInput, UnknownSuspensionTypeListsTheKnownOnes) {
  const std::string f = variant("type", "front:\n  hardpoints:", "front:\n  type: multilink\n  hardpoints:");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.type: unknown suspension type 'multilink' "
                                            "\\(expected one of: double_wishbone, macpherson, five_link, semi_trailing_arm, solid_axle\\)");
}

TEST(BadInput, MissingPointNamesTheTypeAndThePoint) {
  const std::string f = variant_of(kStrut, "strut_missing", "    CHAS_StrPnt: [-30.0, 560.0, 750.0]", "");
  expect_error(hardpoint("check " + f),
               f + ":[0-9]+: front.hardpoints: missing point CHAS_StrPnt \\(a macpherson suspension has");
}

TEST(BadInput, PointOfAnotherTypeIsUnknown) {
  const std::string f = variant("other_type", "front:\n  hardpoints:", "front:\n  type: macpherson\n  hardpoints:");
  expect_error(hardpoint("check " + f),
               f + ":[0-9]+: front.hardpoints: unknown point CHAS_UppFor for a macpherson suspension");
}

TEST(BadInput, StrutOfZeroLength) {
  const std::string f = variant_of(kStrut, "strut_zero", "UPRI_StrPnt: [-10.0, 620.0, 400.0]",
                                   "UPRI_StrPnt: [-30.0, 560.0, 750.0]");
  expect_error(hardpoint("check " + f), "front axle, left side: UPRI_StrPnt and CHAS_StrPnt coincide");
}

TEST(BadInput, StrutThatCannotReachStopsTheSweepAndSaysWhere) {
  // 400 mm of bump swings the lower arm past where the strut corner can follow.
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + kStrut;
  const Outcome r = hardpoint("simulate " + model + " --motion heave --range -400:0:20");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("heave -[0-9]+ mm: corner f[lr] could not be assembled"))) << r.err;
}

TEST(BadInput, SingleAxleModelWithoutAWheelbase) {
  const std::string f = variant_of("parametric/model.yaml", "no_wheelbase",
                                   "  wheelbase: 2500 ", "  # wheelbase: 2500 ");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: missing key vehicle.wheelbase \\(mm\\): a model with one axle");
}

TEST(BadInput, MotionAxisIsInstantOrSixNumbersAndInstantNeedsBothAxles) {
  const std::string gt3 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";
  expect_error(hardpoint("simulate " + gt3 + " --motion roll --range -1:1:1 --roll-axis sideways"),
               "--roll-axis sideways: expected instant or X,Y,Z,DX,DY,DZ");
  expect_error(hardpoint("simulate " + gt3 + " --motion pitch --range -1:1:1 --pitch-axis 0,0,0,0,1"),
               "--pitch-axis 0,0,0,0,1: expected instant or X,Y,Z,DX,DY,DZ");
  const std::string one = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml";
  expect_error(hardpoint("simulate " + one + " --motion roll --range -1:1:1 --roll-axis instant"),
               "the instantaneous roll axis needs both axles' corners .*only the front axle: give a fixed axis");
  EXPECT_EQ(hardpoint("simulate " + gt3 + " --motion roll --range -1:1:0.5 --roll-axis instant").status, 0);
}

TEST(BadInput, LoadsNeedBothAxles) {
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/parametric/model.yaml";
  expect_error(hardpoint("loads " + model + " --speed 100 --lateral-g 1 --cla 2 --downforce-front 0.4 --air-density 1.2 --lltd-front 0.5"),
               "no rear axle: loads need both axles");
}

// The shipped example simulates each motion (with every body's positions) without an error.
void expect_every_motion_simulates(const std::string& example, std::initializer_list<std::string> motions) {
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + example;
  for (const std::string& motion : motions) {
    const Outcome r = hardpoint("simulate " + model + " --positions --motion " + motion);
    EXPECT_EQ(r.status, 0) << motion << ": " << r.err;
  }
}

TEST(Examples, MacPhersonCarSimulatesEveryMotion) {
  expect_every_motion_simulates(kStrut, {"heave --range -80:80:10", "roll --range -3:3:0.5", "pitch --range -2:2:0.5",
                                         "steer --range -360:360:30"});
}

TEST(BadInput, RockerAxisOfZeroLength) {
  const std::string f = variant_of(kFsae, "rocker_axis", "CHAS_RocAx2: [-20.0, 220.0, 400.0]",
                                   "CHAS_RocAx2: [20.0, 220.0, 400.0]");
  expect_error(hardpoint("check " + f), f + ": front axle, left side: CHAS_RocAx1 and CHAS_RocAx2 coincide");
}

TEST(BadInput, MissingRockerPointNamesTheActuationAndThePoint) {
  const std::string f = variant_of(kFsae, "no_rod_point", "ROCK_RodPnt: [0.0, 250.0, 460.0]", "");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.hardpoints: missing point ROCK_RodPnt \\(a double_wishbone "
                                            "suspension with a push_rod and a u_bar has CHAS_LowFor, ");
}

TEST(BadInput, UnknownActuationListsTheKnownOnes) {
  const std::string f = variant_of(kFsae, "actuation", "type: push_rod", "type: pushrod");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.actuation.type: unknown actuation 'pushrod' "
                                            "\\(expected one of: direct, push_rod, pull_rod\\)");
}

TEST(BadInput, BarOnABodyTheAxleDoesNotHave) {
  // Without its actuation block the front axle has no rocker for the bar's drop link.
  const std::string f = variant_of(kFsae, "bar_on", "  actuation:\n    type: push_rod", "");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.anti_roll_bar.on: rocker: this double_wishbone axle "
                                            "with actuation direct has no rocker \\(it has: lower_arm, upper_arm, upright\\)");
}

TEST(BadInput, RockerThatCannotReachStopsTheSweepAndSaysWhere) {
  // 65 mm of bump or droop turns the rear rocker until its pull rod cannot reach.
  const std::string model = std::string(HARDPOINT_SOURCE_DIR) + "/examples/" + kFsae;
  const Outcome r = hardpoint("simulate " + model + " --motion heave --range -100:0:5");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("heave -[0-9.]+ mm: corner r[lr] could not be assembled: the rocker's "
                                                  "rod cannot reach: it is [0-9.e-]+ mm too (long|short) at every rocker "
                                                  "angle")))
      << r.err;
}

const std::string kFsaeTBar = "fsae/model-tbar.yaml";

TEST(BadInput, MissingTBarPointNamesTheBarAndThePoint) {
  const std::string f = variant_of(kFsaeTBar, "no_lever_end", "TBAR_LnkPnt: [0.0, 160.0, 480.0]", "");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.hardpoints: missing point TBAR_LnkPnt \\(a double_wishbone "
                                            "suspension with a push_rod and a t_bar has CHAS_LowFor, ");
}

TEST(BadInput, TBarPivotAxisOfZeroLength) {
  const std::string f = variant_of(kFsaeTBar, "tbar_axis", "CHAS_TbrAxs: [-100.0, 40.0, 480.0]",
                                   "CHAS_TbrAxs: [-100.0, 0.0, 480.0]");
  expect_error(hardpoint("check " + f), f + ": front axle, left side: CHAS_TbrPiv and CHAS_TbrAxs coincide");
}

TEST(BadInput, TBarOffTheCentrePlaneIsNotOneBody) {
  const std::string f = variant_of(kFsaeTBar, "tbar_off_centre", "TBAR_Junc: [0.0, 0.0, 480.0]",
                                   "TBAR_Junc: [0.0, 10.0, 480.0]");
  expect_error(hardpoint("check " + f), f + ": front axle: the T-bar is one body for both sides, so the left and right "
                                            "TBAR_Junc must be one point");
}

TEST(BadInput, UnknownBarTypeListsTheKnownOnes) {
  const std::string f = variant_of(kFsaeTBar, "bar_type", "type: t_bar", "type: x_bar");
  expect_error(hardpoint("check " + f),
               f + ":[0-9]+: front.anti_roll_bar.type: unknown anti-roll bar 'x_bar' \\(expected u_bar or t_bar\\)");
}

TEST(BadInput, TBarOnABodyTheAxleDoesNotHave) {
  const std::string f = variant_of(kFsaeTBar, "tbar_on", "  actuation:\n    type: push_rod", "");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.anti_roll_bar.on: rocker: this double_wishbone axle "
                                            "with actuation direct has no rocker \\(it has: lower_arm, upper_arm, upright\\)");
}

TEST(BadInput, TBarThatCannotReachStopsTheSweepAndSaysWhere) {
  // The lever end 10 mm from the pivot axis: the T's heave moves it 10 mm at most, and the
  // rocker's drop link soon asks for more.
  const std::string f = variant_of(kFsaeTBar, "tbar_reach", "TBAR_LnkPnt: [0.0, 160.0, 480.0]",
                                   "TBAR_LnkPnt: [-90.0, 160.0, 480.0]");
  const Outcome r = hardpoint("simulate " + f + " --motion heave --range -60:60:2");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("heave [-+][0-9.]+ mm: corner fl could not be assembled: the T-bar "
                                                  "cannot be assembled: at the nearest pose found its (left|right) drop "
                                                  "link is [0-9.e-]+ mm too (long|short)")))
      << r.err;
}

TEST(BadInput, TorsionBarWithoutADamperOrWithACoilRate) {
  const std::string no_damper = variant_of(kFsae, "torsion_no_damper", "type: push_rod ", "spring: torsion_bar\n    type: push_rod ");
  expect_error(hardpoint("check " + no_damper), no_damper + ":[0-9]+: front.actuation.spring: a torsion bar on the rocker "
                                                            "axis needs a separate damper \\(ROCK_DmpPnt, CHAS_DmpPnt\\)");
  const std::string coil_rate = variant_of(kFsae, "torsion_coil_rate", "type: pull_rod ", "spring: torsion_bar\n    type: pull_rod ");
  expect_error(hardpoint("check " + coil_rate), coil_rate + ":[0-9]+: rear.spring_rate: this axle's spring is a torsion bar: "
                                                            "give torsion_bar_rate \\(N m/deg\\) instead");
}

TEST(BadInput, ThirdSpringOnAnAxleWithoutRockers) {
  const std::string f = variant("third_no_rockers", "  steering:", "  third_spring: {rate: 50}\n  steering:");
  expect_error(hardpoint("check " + f), f + ":[0-9]+: front.third_spring: it runs between the axle's two rockers; "
                                            "a direct actuation has none");
}

TEST(BadInput, ThirdSpringOnATBarTheAxleDoesNotHaveOrMissingAPoint) {
  const std::string none = variant("third_tbar_none", "  steering:",
                                   "  third_spring: {on: t_bar, hardpoints: {TBAR_3rdPnt: [0, 0, 400], CHAS_3rdPnt: [0, 0, 500]}}\n  steering:");
  expect_error(hardpoint("check " + none), none + ":[0-9]+: front.third_spring.on: t_bar: this axle has no T-bar");
  const std::string missing = variant_of(kFsaeTBar, "third_tbar_missing", "  steering:",
                                         "  third_spring: {on: t_bar, hardpoints: {TBAR_3rdPnt: [-40, 0, 480]}}\n  steering:");
  expect_error(hardpoint("check " + missing), missing + ":[0-9]+: front.third_spring.hardpoints: missing point CHAS_3rdPnt "
                                                        "\\(a third spring on a T-bar has TBAR_3rdPnt, CHAS_3rdPnt\\)");
}

TEST(BadInput, SeparateSpringOnARockerAxleOrABodyTheAxleDoesNotHave) {
  const std::string rocker = variant_of(kFsae, "spring_on_rocker", "type: push_rod ", "spring_on: lower_arm\n    type: push_rod ");
  expect_error(hardpoint("check " + rocker), rocker + ":[0-9]+: front.actuation.spring_on: a rocker's spring is on the rocker");
  const std::string strut = variant_of(kStrut, "spring_on_strut", "  hardpoints:", "  actuation: {type: direct, spring_on: upper_arm}\n  hardpoints:");
  expect_error(hardpoint("check " + strut), strut + ":[0-9]+: front.actuation.spring_on: upper_arm: a direct macpherson axle "
                                                    "has no upper_arm \\(it has: lower_arm, upright\\)");
}

const std::string kPitman = "pitman/model.yaml";

TEST(BadInput, PitmanArmMissingAPointOrWithAnArmOnItsAxis) {
  const std::string missing = variant_of(kPitman, "pitman_missing", "      IDLR_LnkPnt:", "      # IDLR_LnkPnt:");
  expect_error(hardpoint("check " + missing), missing + ":[0-9]+: front.steering.hardpoints: missing point IDLR_LnkPnt "
                                                        "\\(a pitman_arm steering has CHAS_PitAx1, CHAS_PitAx2, PITM_LnkPnt, "
                                                        "CHAS_IdlAx1, CHAS_IdlAx2, IDLR_LnkPnt\\)");
  const std::string on_axis = variant_of(kPitman, "pitman_on_axis", "PITM_LnkPnt: [-316, 249, 19]", "PITM_LnkPnt: [-445, 249, 60]");
  expect_error(hardpoint("check " + on_axis), on_axis + ": front axle: steering \\(pitman_arm\\): PITM_LnkPnt lies on the "
                                                        "Pitman arm's axis \\(CHAS_PitAx1-CHAS_PitAx2\\): the arm has no lever");
}

TEST(BadInput, PitmanArmWhoseIdlerCannotFollowStopsTheSweepAndSaysWhere) {
  // A 20 mm idler arm: once the Pitman arm (129 mm) has turned some 20 deg its end is farther
  // from the idler's axis than the link's length and the idler arm together.
  const std::string f = variant_of(kPitman, "pitman_reach", "      CHAS_IdlAx1: [-445, -325, 19]   # the idler arm's axis\n      CHAS_IdlAx2: [-445, -325, 119]",
                                   "      CHAS_IdlAx1: [-336, -325, 19]\n      CHAS_IdlAx2: [-336, -325, 119]");
  const Outcome r = hardpoint("simulate " + f + " --motion steer --range -480:480:40");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(std::regex_search(r.err, std::regex("steer [-+][0-9.]+ deg: corner fl could not be assembled: the steering "
                                                  "linkage cannot be assembled: its link PITM_LnkPnt-IDLR_LnkPnt is "
                                                  "[0-9.e-]+ mm too (long|short) to reach the idler arm at any idler-arm angle")))
      << r.err;
}

TEST(Examples, PitmanArmTruckFrontSimulatesEveryMotion) {
  expect_every_motion_simulates(kPitman, {"heave --range -80:80:10", "roll --range -3:3:0.5", "pitch --range -2:2:0.5",
                                          "steer --range -480:480:40"});
}

TEST(Examples, FsaeCarSimulatesEveryMotion) {
  for (const std::string& example : {kFsae, kFsaeTBar, std::string("fsae/model-third-spring.yaml")})
    expect_every_motion_simulates(example, {"heave --range -40:40:5", "roll --range -3:3:0.5", "pitch --range -2:2:0.5",
                                            "steer --range -150:150:30"});
}

TEST(Examples, FsaeStudyRunsEndToEndAndItsBestDesignReadsBack) {
  // A few generations of the shipped study; its best design, written with its actuation and
  // bar blocks, must read back as a model.
  const fs::path out = fs::temp_directory_path() / ("hp_fsae_study_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Outcome r = hardpoint("optimize " + std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/study.yaml --generations 3 "
                              "--quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Outcome best = hardpoint("check " + (out / "best.yaml").string());
  EXPECT_EQ(best.status, 0) << best.err;
  EXPECT_NE(best.out.find("bar_motion_ratio"), std::string::npos) << best.out;
  fs::remove_all(out);
}

}  // namespace
