// Reading the fixture run directory (tests/report/fixtures/run, made by make_run.py), the
// errors for broken files, and the content of the report page.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "report/run_report.hpp"
#include "tests/files.hpp"

namespace hp = hardpoint::report;
namespace fs = std::filesystem;
using hardpoint::test::slurp;
using hardpoint::test::spit;
using ::testing::HasSubstr;

namespace {

const fs::path fixture = fs::path(HARDPOINT_SOURCE_DIR) / "tests/report/fixtures/run";

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A copy of the fixture to break, removed afterwards.
class BrokenRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::path(HARDPOINT_BINARY_DIR) / "report-test-runs" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    fs::copy(fixture, dir, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string error() {
    try {
      hardpoint::io::read_run_dir(dir);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  }
  void replace(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = slurp(dir / file);
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    spit(dir / file, text.replace(at, from.size(), to));
  }
  fs::path dir;
};

}  // namespace

TEST(RunDir, ReadsTheFixture) {
  const hardpoint::io::RunDir run = hardpoint::io::read_run_dir(fixture);
  EXPECT_EQ(run.summary.study, "gt3-fixture");
  EXPECT_EQ(run.summary.seed, 42);
  EXPECT_TRUE(run.summary.complete);
  EXPECT_EQ(run.convergence.generation.size(), 61u);
  ASSERT_EQ(run.objectives.size(), 6u);
  EXPECT_EQ(run.objectives[0].name, "rc_z_front");
  EXPECT_EQ(run.objectives[0].motion, "heave");
  EXPECT_DOUBLE_EQ(run.objectives[0].scaling, 0.1);
  EXPECT_EQ(run.objectives[0].curve.input, "heave_mm");
  ASSERT_EQ(run.objectives[0].curve.x.size(), 21u);
  EXPECT_DOUBLE_EQ(run.objectives[0].curve.x.front(), -50);
  EXPECT_DOUBLE_EQ(run.objectives[0].curve.target.front(), 55);
  ASSERT_EQ(run.points.size(), 8u);
  EXPECT_EQ(run.points[0].point, "CHAS_TiePnt_l");
  EXPECT_DOUBLE_EQ(run.points[0].best[1], 432.4);   // 472.4 moved by -40
  EXPECT_DOUBLE_EQ(run.points[0].delta[2], -30);
  EXPECT_EQ(run.population.rank.size(), 60u);
  EXPECT_EQ(run.pareto.fitness.at("toe_fl").size(), 12u);
  ASSERT_EQ(run.designs.size(), 2u);
  EXPECT_EQ(run.designs[1].label, "best");
  EXPECT_EQ(run.designs[0].wheels.at("fl").diameter, 680);
  ASSERT_EQ(run.regions.size(), 4u);
  EXPECT_EQ(run.regions[1].shape, hardpoint::io::Region::Shape::sphere);
  EXPECT_DOUBLE_EQ(run.regions[1].radius, 100);
}

TEST_F(BrokenRun, CurveFileNameIsTheObjectiveMadeSafe) {
  replace("objectives.csv", "\ntoe_fl,heave", "\ntoe:fl,heave");
  replace("population.csv", "f_toe_fl", "f_toe:fl");
  replace("pareto.csv", "f_toe_fl", "f_toe:fl");
  replace("archive.csv", "f_toe_fl", "f_toe:fl");
  const hardpoint::io::RunDir run = hardpoint::io::read_run_dir(dir);   // reads curves/toe_fl.csv
  EXPECT_EQ(run.objectives[1].name, "toe:fl");
  EXPECT_EQ(run.objectives[1].curve.x.size(), 21u);
}

TEST_F(BrokenRun, MissingFileIsNamed) {
  fs::remove(dir / "summary.json");
  EXPECT_THAT(error(), HasSubstr("summary.json: no such file"));
}

TEST_F(BrokenRun, MissingCurveIsNamed) {
  fs::remove(dir / "curves/toe_fl.csv");
  EXPECT_THAT(error(), HasSubstr("curves/toe_fl.csv: no such file"));
}

TEST_F(BrokenRun, MissingKeyIsNamed) {
  replace("summary.json", "\"seed\"", "\"sead\"");
  EXPECT_THAT(error(), HasSubstr("summary.json: missing \"seed\""));
}

TEST_F(BrokenRun, WrongJsonTypeIsNamed) {
  replace("geometry.json", "\"diameter\": 680.0", "\"diameter\": \"big\"");
  EXPECT_THAT(error(), HasSubstr("geometry.json designs[0] wheels.fl: \"diameter\" has the wrong type"));
}

TEST_F(BrokenRun, InvalidJsonIsNamed) {
  spit(dir / "summary.json", "{\"study\": ");
  EXPECT_THAT(error(), HasSubstr("summary.json: not valid JSON"));
}

TEST_F(BrokenRun, BadNumberIsNamed) {
  replace("convergence.csv", "\n1,120,", "\n1,120,x");
  EXPECT_THAT(error(), HasSubstr("convergence.csv: data row 2, column \"failed_evaluations\": expected a number"));
}

TEST_F(BrokenRun, ShortRowIsNamed) {
  std::ofstream(dir / "points.csv", std::ios::app) << "UPRI_TiePnt_l,front,1,2\n";
  EXPECT_THAT(error(), HasSubstr("points.csv: line 10 has 4 fields, the header has 12"));
}

TEST_F(BrokenRun, MissingColumnIsNamed) {
  replace("population.csv", "f_camber_rl", "f_camber");
  EXPECT_THAT(error(), HasSubstr("population.csv: no column \"f_camber_rl\""));
}

TEST_F(BrokenRun, FailedReportLeavesTheOldFile) {
  const fs::path out = dir / "report.html";
  spit(out, "old report");
  fs::remove(dir / "pareto.csv");
  EXPECT_THROW(hp::write_run_report(dir, out), std::runtime_error);
  EXPECT_EQ(slurp(out), "old report");
  EXPECT_FALSE(fs::exists(dir / "report.html.tmp"));
}

TEST_F(BrokenRun, InterruptedRunSaysSo) {
  replace("summary.json", "\"complete\": true", "\"complete\": false");
  replace("summary.json", "\"stop_reason\": \"generations\"", "\"stop_reason\": \"signal\"");
  const std::string page = hp::run_report_html(hardpoint::io::read_run_dir(dir));
  EXPECT_THAT(page, HasSubstr("Interrupted run"));
  EXPECT_THAT(page, HasSubstr("stop reason: signal"));
}

TEST_F(BrokenRun, InfeasibleDesignsAreTabledByReason) {
  // 57 failed evaluations (the fixture's count): 40 + 10 + 7, shares 70.2, 17.5 and 12.3 %. The
  // second reason has no step, as summary.json had before steps were logged.
  replace("summary.json", "\"study\":",
          R"("infeasible": {"total": 57, "reasons": [
             {"kind": "sweep", "evaluation": "heave", "step": "heave +30 mm", "corner": "fl", "status": "not_converged", "count": 40},
             {"kind": "sweep", "evaluation": "heave", "corner": "rr", "status": "singular", "count": 10},
             {"kind": "model", "evaluation": "", "step": "", "corner": "", "status": "", "count": 7}]},
           "study":)");
  const std::string page = hp::run_report_html(hardpoint::io::read_run_dir(dir));
  EXPECT_THAT(page, HasSubstr("<h2>Infeasible designs</h2>"));
  EXPECT_THAT(page, HasSubstr("57 evaluations of the GA made a design infeasible"));
  EXPECT_THAT(page, HasSubstr("<th>evaluation</th><th>step</th><th>corner</th>"));
  for (const char* row :
       {"a step cannot be assembled</td><td>heave</td><td>heave +30 mm</td><td>fl</td><td>not_converged</td>",
        "40</td><td class=\"num\">70.2</td>", "<td>heave</td><td>not logged</td><td>rr</td><td>singular</td>",
        "17.5", "the model cannot be built</td><td></td><td></td><td></td><td></td>", "12.3"})
    EXPECT_THAT(page, HasSubstr(row));
}

TEST_F(BrokenRun, ManyInfeasibleReasonsShowTheLargestAndSumTheRest) {
  // 20 reasons, "heave +i mm" failing i times (i = 1..20), listed out of order (i = 7k mod 20 + 1):
  // 210 evaluations. The table keeps 15 rows: the 14 largest (20 down to 7) and one row for the
  // other 6 reasons, 1 + 2 + ... + 6 = 21 evaluations; 189 + 21 = 210. Shares: 20/210 = 9.5 %,
  // 7/210 = 3.3 %, 21/210 = 10.0 %.
  std::string reasons;
  for (int k = 0; k < 20; ++k) {
    const int i = 7 * k % 20 + 1;
    reasons += fmt::format(R"({}{{"kind": "sweep", "evaluation": "heave", "step": "heave +{} mm", "corner": "fl", )"
                           R"("status": "not_converged", "count": {}}})",
                           k ? ", " : "", i, i);
  }
  replace("summary.json", "\"study\":", R"("infeasible": {"total": 210, "reasons": [)" + reasons + "]}, \"study\":");
  const std::string page = hp::run_report_html(hardpoint::io::read_run_dir(dir));
  const auto from = page.find("<h2>Infeasible designs</h2>");
  ASSERT_NE(from, std::string::npos);
  const std::string section = page.substr(from, page.find("</table>", from) - from);
  const std::regex row(R"(<tr><td>[^<]*</td><td>[^<]*</td><td>([^<]*)</td><td>[^<]*</td><td>[^<]*</td>)"
                       R"(<td class="num">(\d+)</td><td class="num">([\d.]+)</td></tr>)");
  std::vector<std::string> steps, shares;
  long long sum = 0;
  for (auto m = std::sregex_iterator(section.begin(), section.end(), row); m != std::sregex_iterator(); ++m) {
    steps.push_back((*m)[1]);
    sum += std::stoll((*m)[2]);
    shares.push_back((*m)[3]);
  }
  ASSERT_EQ(steps.size(), 15u);
  for (int i = 20; i >= 7; --i) EXPECT_EQ(steps[20 - i], fmt::format("heave +{} mm", i));
  EXPECT_EQ(steps.back(), "");
  EXPECT_EQ(shares.front(), "9.5");
  EXPECT_EQ(shares[13], "3.3");
  EXPECT_EQ(shares.back(), "10.0");
  EXPECT_EQ(sum, 210);
  EXPECT_THAT(section, HasSubstr("<td>other 6 reasons: 21 evaluations</td>"));
  EXPECT_THAT(page, HasSubstr("All 20 reasons: summary.json"));
}

TEST(RunReport, HoldsEveryPart) {
  const fs::path out = fs::path(HARDPOINT_BINARY_DIR) / "report-test-fixture.html";
  hp::write_run_report(fixture, out);
  const std::string page = slurp(out);
  fs::remove(out);
  // 3 convergence plots, the shares chart, 6 objective curves, the pairs of the 4 objectives
  // with the largest shares (6), and 4 views
  EXPECT_EQ(count(page, "class=\"frame\""), 3u + 1 + 6 + 6 + 4);
  EXPECT_EQ(page.find("Interrupted run"), std::string::npos);
  for (const char* text : {"gt3-fixture", "<b>seed:</b> 42", "1 h 02 min 05 s", "0.1.0", "heave [mm]",
                           "steering wheel angle [deg]", "anti_dive_fl [%]", "f ackerman_front [-]",
                           "Top view", "CHAS_TiePnt_l", "design region"})
    EXPECT_THAT(page, HasSubstr(text));
  // Self-contained: no tag fetches anything (no src or href attribute); the scripts are inline:
  // three.js (its licence notice kept), the 3-D view and the line that starts it.
  for (const char* tag : {"<script", "<link", "<img", "<iframe"})
    for (auto at = page.find(tag); at != std::string::npos; at = page.find(tag, at + 1)) {
      const std::string open = page.substr(at, page.find('>', at) - at);
      EXPECT_EQ(open.find("src="), std::string::npos) << open;
      EXPECT_EQ(open.find("href="), std::string::npos) << open;
    }
  EXPECT_EQ(count(page, "<script>"), 3u);
  EXPECT_THAT(page, HasSubstr("Copyright 2010-2026 Three.js Authors"));
  EXPECT_THAT(page, HasSubstr("SPDX-License-Identifier: MIT"));
  EXPECT_THAT(page, HasSubstr("id=\"hp3d\""));
}
