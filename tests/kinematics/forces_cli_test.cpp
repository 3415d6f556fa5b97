// `hardpoint forces` end to end: load-case files and named cases, the outputs, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tests/files.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status;
  std::string out, err;
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hp_forces_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

Outcome hardpoint(const std::string& args) {
  const std::string cmd = std::string(HARDPOINT_BINARY_DIR) + "/hardpoint " + args + " >" + scratch("out").string() +
                          " 2>" + scratch("err").string();
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, hardpoint::test::slurp(scratch("out")),
          hardpoint::test::slurp(scratch("err"))};
}

const std::string kGt3 = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml";

std::string case_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name + ".yaml");
  hardpoint::test::spit(p, text);
  return p.string();
}

void expect_error(const Outcome& r, const std::string& pattern) {
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern))) << "stderr was: " << r.err;
}

TEST(ForcesCommand, BadLoadCasesNameTheFileLineAndKey) {
  const std::string corners = "    fl: {Fz: 4000}\n    fr: {Fz: 4000}\n    rl: {Fz: 4000}\n";
  std::string f = case_file("no_corner", "cases:\n  bump:\n" + corners);
  expect_error(hardpoint("forces " + kGt3 + " --case " + f), f + ":3: cases.bump: no load for corner rr");
  f = case_file("unknown_corner", "cases:\n  bump:\n" + corners + "    rr: {}\n    rx: {}\n");
  expect_error(hardpoint("forces " + kGt3 + " --case " + f), f + ":7: unknown key cases.bump.rx");
  f = case_file("not_a_number", "cases:\n  bump:\n" + corners + "    rr: {Fy: lots}\n");
  expect_error(hardpoint("forces " + kGt3 + " --case " + f), f + ":6: cases.bump.rr.Fy: expected a number, got 'lots'");
  f = case_file("unknown_key", "cases:\n  bump:\n" + corners + "    rr: {Fq: 1}\n");
  expect_error(hardpoint("forces " + kGt3 + " --case " + f), "unknown key cases.bump.rr.Fq \\(expected one of: Fx, Fy");
  f = case_file("no_cases", "bump:\n" + corners);
  expect_error(hardpoint("forces " + kGt3 + " --case " + f), "unknown key load cases.bump");
  expect_error(hardpoint("forces " + kGt3 + " --case sideways"), "--case sideways: no such file, and not a named case \\(cornering, braking");
  expect_error(hardpoint("forces " + kGt3 + " --case bump --motion roll"), "--motion roll: expected NAME=VALUE");
  // A front-axle model has no rear corners to load.
  const fs::path front = scratch("front.yaml");
  std::string model = hardpoint::test::slurp(kGt3);
  model = model.substr(0, model.find("\nrear:")) + "\n";
  model.replace(model.find("vehicle:\n"), 9, "vehicle:\n  wheelbase: 2700\n");
  hardpoint::test::spit(front, model);
  f = case_file("rear_on_front", "cases:\n  bump:\n    fl: {}\n    fr: {}\n    rl: {}\n");
  expect_error(hardpoint("forces " + front.string() + " --case " + f), "cases.bump.rl: not a corner of the model \\(it has: fl, fr\\)");
}

// The model file's compliance keys (docs/model.md, "Compliance").
TEST(ForcesCommand, BadCompliance) {
  const std::string model = hardpoint::test::slurp(kGt3);
  auto with = [&](const std::string& name, const std::string& keys) {
    std::string text = model;
    text.replace(text.find("front:\n"), 7, "front:\n" + keys);
    const fs::path p = scratch(name + ".yaml");
    hardpoint::test::spit(p, text);
    return p.string();
  };
  std::string f = with("negative", "  bushings:\n    CHAS_LowFor: {stiffness: [-5, 1000, 1000]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_LowFor.stiffness: expected a positive stiffness \\(N/mm\\) or rigid, got -5");
  f = with("nan", "  tire: {vertical_stiffness: .nan}\n");
  expect_error(hardpoint("check " + f), f + ":14: front.tire.vertical_stiffness: .*not a number");
  f = with("zero", "  tire: {lateral_stiffness: 0}\n");
  expect_error(hardpoint("check " + f), f + ":14: front.tire.lateral_stiffness: expected a positive stiffness");
  f = with("rocker", "  bushings:\n    CHAS_RocAx1: {stiffness: [1000, 1000, 1000]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_RocAx1: a bushing must sit at an end of a link holding "
                                        "the upright of this double_wishbone suspension \\(one of: CHAS_LowFor");
  f = with("unknown", "  bushings:\n    CHAS_Foo: {stiffness: [1000, 1000, 1000]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_Foo: a bushing must sit");
  f = with("rotational_link", "  bushings:\n    CHAS_TiePnt: {stiffness: [1000, 1000, 1000], rotational: [1, 1, 1]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_TiePnt.rotational: only an arm's pivot turns in its bushing \\(here: CHAS_LowFor, CHAS_LowAft, CHAS_UppFor, CHAS_UppAft\\)");
  f = with("rotational_negative", "  bushings:\n    CHAS_UppAft: {stiffness: [rigid, rigid, rigid], rotational: [0, -2, 1]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_UppAft.rotational: expected a stiffness of zero or more \\(N m/deg\\), got -2");
  f = with("rotational_infinite", "  bushings:\n    CHAS_LowFor: {stiffness: [rigid, rigid, rigid], rotational: [.inf, 0, 0]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_LowFor.rotational: .*infinite");
  f = with("axes", "  bushings:\n    CHAS_LowFor: {stiffness: [1000, 1000, 1000], x_axis: [1, 0, 0], z_axis: [1, 0, 1]}\n");
  expect_error(hardpoint("check " + f), f + ":15: front.bushings.CHAS_LowFor: x_axis and z_axis must be non-zero and perpendicular");
}

// The K&C rig: a load the compliant linkage cannot hold names the event, the load and the
// corner; the summary's JSON alone on standard output is the mirror image side to side.
// A third spring on a T-bar is refused naming the file and axle; between the rockers it is
// carried: the table has its row.
TEST(ForcesCommand, AThirdSpringOnATBarIsRefusedNamingTheFileAndAxle) {
  std::string text = hardpoint::test::slurp(std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/model-tbar.yaml");
  text.replace(text.find("front:\n"), 7, "front:\n  third_spring: {on: t_bar, rate: 40, hardpoints: {TBAR_3rdPnt: "
                                          "[-40, 0, 480], CHAS_3rdPnt: [-40, 0, 600]}}\n");
  const std::string model = scratch("tbar-third.yaml").string();
  hardpoint::test::spit(model, text);
  for (const std::string& command : {"forces " + model + " --case combined", "kc " + model})
    expect_error(hardpoint(command), model + ": front axle: its third spring on the T-bar, which the member forces "
                                             "and the K&C rig do not carry yet");
  const Outcome r = hardpoint("forces " + std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/model-third-spring.yaml --case bump");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("third_spring "), std::string::npos) << r.out;
}

TEST(KcCommand, ALoadTooLargeIsNamedAndTheSummaryIsSymmetric) {
  const std::string fsae = std::string(HARDPOINT_SOURCE_DIR) + "/examples/fsae/model.yaml";
  expect_error(hardpoint("kc " + fsae + " --lateral 3e6:1e6"),
               "the K&C rig cannot hold lateral_in_phase fy_N -?[0-9e+.]+: corner f[lr]: ");
  expect_error(hardpoint("kc " + fsae + " --bump 5:10"), "the bump event needs a positive range and a step within it");
  const Outcome r = hardpoint("kc " + fsae + " --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const auto& [name, g] : j["summary"].items()) {
    if (!g["values"].contains("fl")) continue;
    // Per corner the same on both sides of a mirror-image car, but for roll (one side bumps as
    // the other rebounds) and the aligning moment (Mz along +z on both: mirrored, it turns).
    const bool opposite = name == "kc_roll_steer" || name == "kc_roll_camber" || name == "kc_aligning_steer";
    const double fl = g["values"]["fl"].get<double>(), fr = g["values"]["fr"].get<double>();
    EXPECT_NEAR(fr, opposite ? -fl : fl, 1e-6 * std::abs(fl) + 1e-12) << name;
  }
}

// Mirror-image loads on a symmetric car: the right corners' members carry the left ones' forces.
TEST(ForcesCommand, MirroredLoadsFromAFileGiveEqualMembersOnBothSides) {
  const std::string f = case_file(
      "mirrored", "cases:\n  turn:\n    fl: {Fx: -900, Fy: 2600, Fz: 3900, Mz: 40}\n"
                  "    fr: {Fx: -900, Fy: -2600, Fz: 3900, Mz: -40}\n    rl: {Fz: 3000, wheel_centre: {Fx: 1500}}\n"
                  "    rr: {Fz: 3000, wheel_centre: {Fx: 1500}}\n");
  const fs::path csv = scratch("mirrored.csv");
  const Outcome r = hardpoint("forces " + kGt3 + " --case " + f + " --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::map<std::string, double> force;  // "corner member" -> N
  std::istringstream lines(hardpoint::test::slurp(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "case,corner,kind,name,ends,value,unit,sense,x_N,y_N,z_N");
  int members = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> cell;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cell.push_back(c);
    if (cell[2] != "member") continue;
    force[cell[1] + " " + cell[3]] = std::stod(cell[5]);
    ++members;
  }
  EXPECT_EQ(members, 4 * 6);
  for (const auto& [key, value] : force) {
    if (key[1] != 'l') continue;
    const std::string right = std::string(1, key[0]) + "r" + key.substr(2);
    ASSERT_TRUE(force.count(right)) << right;
    EXPECT_NEAR(force[right], value, 1e-5 * std::abs(value) + 1e-6) << key;
  }
}

// Where a solid axle is not taken yet, the command says so, naming the axle: the K&C rig (a
// warning; the corners' values are still given), packaging (refused).
TEST(ForcesCommand, WhatASolidAxleIsNotTakenByIsNamed) {
  const std::string truck = std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml";
  const Outcome kc = hardpoint("kc " + truck + " --quiet");
  EXPECT_EQ(kc.status, 0) << kc.err;
  EXPECT_NE(kc.err.find("warning: " + truck + ": the rear axle, a four_link solid axle with a Panhard rod, is not on the K&C rig yet"),
            std::string::npos)
      << kc.err;
  const std::string packed = case_file("truck_packaging", hardpoint::test::slurp(truck) + "packaging: {rim_clearance: 5}\n");
  expect_error(hardpoint("simulate " + packed + " --motion heave --range -10:10:10"),
               "packaging: the rear axle is a four_link solid axle with a Panhard rod, whose wheels and links packaging "
               "does not check yet");
}

// The static table lists each channel once: a solid axle's wheels in the corners' rows (camber
// of all four wheels on one line), its track beside the front's.
TEST(SimulateCommand, ASolidAxlesStaticValuesJoinTheCornersRows) {
  const Outcome r = hardpoint("simulate " + std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml --motion heave --range 0:0:1");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const std::string row : {"camber [deg]", "track [mm]", "toe [deg]"}) {
    std::size_t count = 0;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
      if (line.starts_with(row + " ")) {
        ++count;
        std::istringstream cells(line.substr(row.size()));
        for (std::string c; cells >> c;) EXPECT_NE(c, "-") << line;  // every wheel (or both axles) has a value
      }
    EXPECT_EQ(count, 1u) << row << "\n" << r.out;
  }
}

// The CSV's rows as maps from column to value.
std::vector<std::map<std::string, double>> csv_rows(const fs::path& file) {
  std::istringstream lines(hardpoint::test::slurp(file));
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(lines, line)) {
    std::stringstream s(line);
    auto& row = rows.emplace_back();
    std::size_t k = 0;
    for (std::string c; std::getline(s, c, ',') && k < header.size(); ++k) row[header[k]] = std::stod(c);
  }
  return rows;
}

// The truck's solid rear axle: its members under rl, rr and rear; what reaches the chassis at
// its pickups is, in every case of the shipped file, what the road puts on its wheels (the
// file's rl and rr, summed by hand here: braking 2 x (-3600, 0, 4500), the left turn (0, 1900 +
// 5900, 3300 + 8100), traction 2 x (5100, 0, 6500)).
TEST(ForcesCommand, ASolidAxlesPickupsTakeItsWheelsLoads) {
  const std::string truck = std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml";
  const fs::path csv = scratch("truck.csv");
  const Outcome r = hardpoint("forces " + truck + " --case " + std::string(HARDPOINT_SOURCE_DIR) +
                              "/examples/truck/load-cases.yaml --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("rear axle, four_link solid axle with a Panhard rod"), std::string::npos) << r.out;
  const std::map<std::string, std::array<double, 3>> expected{
      {"braking", {-7200, 0, 9000}}, {"left_turn", {0, 7800, 11400}}, {"traction", {10200, 0, 13000}}};
  std::map<std::string, std::array<double, 3>> sum;
  std::map<std::string, int> members;
  std::map<std::string, double> braking;  // "member_where" -> N
  std::istringstream lines(hardpoint::test::slurp(csv));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::vector<std::string> cell;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cell.push_back(c);
    if (cell[1] != "rl" && cell[1] != "rr" && cell[1] != "rear") continue;
    if (cell[2] == "member") ++members[cell[0] + " " + cell[1]];
    if (cell[2] == "member" && cell[0] == "braking") braking[cell[3] + "_" + cell[1]] = std::stod(cell[5]);
    if (cell[2] != "pickup") continue;
    for (int k = 0; k < 3; ++k) sum[cell[0]][std::size_t(k)] += std::stod(cell[std::size_t(8 + k)]);
  }
  for (const auto& [name, load] : expected) {
    EXPECT_EQ(members[name + " rl"], 3) << name;  // lower and upper link, spring
    EXPECT_EQ(members[name + " rr"], 3) << name;
    EXPECT_EQ(members[name + " rear"], 1) << name;  // the Panhard rod
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(sum[name][k], load[k], 0.01) << name << " " << k;
  }
  // A sweep under the braking case has them as columns: at its static step the same as here,
  // and link_force_max of a wheel the largest of its side's and the Panhard rod's.
  const fs::path swept = scratch("truck-sweep.csv");
  const Outcome sweep = hardpoint("simulate " + truck + " --motion heave --range -10:10:10 --case " +
                                  std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/load-cases.yaml --case-name braking --csv " +
                                  swept.string());
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const std::map<std::string, double> row = csv_rows(swept).at(1);
  ASSERT_EQ(row.at("heave_mm"), 0);
  for (const auto& [member, force] : braking) {
    const std::string column = "force_" + member;
    ASSERT_TRUE(row.count(column)) << column;
    EXPECT_NEAR(row.at(column), force, 1e-3 * std::abs(force) + 1e-3) << column;
  }
  for (const std::string wheel : {"rl", "rr"})
    EXPECT_NEAR(row.at("link_force_max_" + wheel),
                std::max({std::abs(braking["lower_link_" + wheel]), std::abs(braking["upper_link_" + wheel]),
                          std::abs(braking["panhard_rod_rear"])}),
                1e-3 * std::abs(braking["lower_link_" + wheel]))
        << wheel;
}

// `simulate --case`: a heave sweep under one case of a file has, at each step, the members'
// forces that `forces` gives at that pose; a file of several cases needs --case-name. A study's
// evaluation under the same case: its objectives read link_force_max like any channel.
TEST(SimulateCommand, ACaseAddsTheMembersForcesAndAStudyReadsThem) {
  const std::string cases = std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/load-cases.yaml";
  const fs::path csv = scratch("left_turn.csv");
  const Outcome r = hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:10 --case " + cases +
                              " --case-name left_turn --quiet --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(csv);
  ASSERT_EQ(rows.size(), 3u);
  const Outcome at = hardpoint("forces " + kGt3 + " --case " + cases + " --motion heave=10 --json -");
  ASSERT_EQ(at.status, 0) << at.err;
  const nlohmann::json j = nlohmann::json::parse(at.out);
  for (const auto& c : j["cases"])
    if (c["name"] == "left_turn")  // every corner's load its own
      for (const std::string corner : {"fl", "fr", "rl", "rr"}) {
        double most = 0;
        for (const auto& m : c["corners"][corner]["members"]) {
          const std::string column = "force_" + m["name"].get<std::string>() + "_" + corner;
          const double f = m["force_N"].get<double>();
          ASSERT_TRUE(rows[2].count(column)) << column;
          EXPECT_NEAR(rows[2].at(column), f, 1e-6 * std::abs(f) + 1e-6) << column;
          if (m["name"] != "spring") most = std::max(most, std::abs(f));
        }
        EXPECT_NEAR(rows[2].at("link_force_max_" + corner), most, 1e-6 * most) << corner;
      }
  expect_error(hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:10 --case " + cases),
               "--case .*load-cases.yaml: give one of its cases with --case-name \\(it has: braking, left_turn, traction\\)");
  expect_error(hardpoint("simulate " + kGt3 + " --motion heave --range -10:10:10 --case " + cases + " --case-name nope"),
               "no case 'nope' \\(it has: braking");

  const std::string study = "model: " + kGt3 + "\ndesign:\n  - {point: CHAS_TiePnt, axle: front, sphere: {centre: [0, 0, 0], radius: 1}}\n"
                            "evaluations:\n  braking: {motion: heave, range: [-10, 10, 10], load: {file: " + cases + ", case: braking}}\n"
                            "objectives:\n  - {name: below_1e9, evaluation: braking, channel: link_force_max_fl, target: 1e9, penalty: above}\n"
                            "  - {name: above_0, evaluation: braking, channel: link_force_max_fl, target: 0, penalty: above}\n"
                            "constraints:\n  - {name: links_1MN, evaluation: braking, channel: link_force_max_fl, max: 1e6}\n"
                            "  - {name: links_1kN, evaluation: braking, channel: link_force_max_fl, max: 1000}\n"
                            "ga: {population: 4, generations: 1}\n";
  const fs::path s = scratch("study.yaml"), table = scratch("objectives.csv");
  hardpoint::test::spit(s, study);
  const Outcome e = hardpoint("evaluate " + s.string() + " --design " + kGt3 + " --csv " + table.string());
  ASSERT_EQ(e.status, 0) << e.err;
  const std::string text = hardpoint::test::slurp(table);
  EXPECT_TRUE(std::regex_search(text, std::regex("below_1e9,heave,link_force_max_fl,N,1,0,"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("above_0,heave,link_force_max_fl,N,1,[1-9][0-9]*\\.?[0-9]*,"))) << text;
  // As hard constraints ("no link above 1 kN" is broken, 1 MN kept).
  EXPECT_TRUE(std::regex_search(e.out, std::regex("links_1MN +hard +0 "))) << e.out;
  EXPECT_TRUE(std::regex_search(e.out, std::regex("links_1kN +hard +[1-9]"))) << e.out;
  EXPECT_NE(e.out.find("1 hard constraint broken"), std::string::npos) << e.out;
  std::string bad = study;
  bad.replace(bad.find("case: braking"), 13, "case: nope");
  hardpoint::test::spit(s, bad);
  expect_error(hardpoint("evaluate " + s.string() + " --design " + kGt3),
               s.string() + ":5: evaluations.braking.load.case: .*load-cases.yaml has no case 'nope' \\(it has: braking, left_turn, traction\\)");
}

// A named bump: every tyre carries 3 G of its static load, nothing sideways or along (GT3:
// 1420 kg, g 9.81 m/s^2); the JSON alone on standard output.
TEST(ForcesCommand, NamedBumpCarriesThreeTimesTheWeight) {
  const Outcome r = hardpoint("forces " + kGt3 + " --case bump --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  double fz = 0, fxy = 0;
  for (const auto& [corner, c] : j["cases"][0]["corners"].items()) {
    fz += c["load"]["contact_patch_force_N"][2].get<double>();
    fxy += std::abs(c["load"]["contact_patch_force_N"][0].get<double>()) + std::abs(c["load"]["contact_patch_force_N"][1].get<double>());
    EXPECT_EQ(c["members"].size(), 6u) << corner;
  }
  EXPECT_NEAR(fz, 3 * 1420 * 9.81, 1e-6);
  EXPECT_EQ(fxy, 0);
}

}  // namespace
