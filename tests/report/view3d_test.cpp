// The 3-D view's data: whatever points and links the geometry gives are drawn (a body the
// view has no code for included), each step's positions come from the sweep's columns,
// and the wheel is turned by the upright points that span the largest triangle.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/view3d.hpp"

namespace hp = hardpoint::report;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

namespace {

// A column by its name (registry.hpp); the test's names are all real.
hardpoint::Column col(const std::string& name) { return *hardpoint::find_column(name); }

// One corner: an upright of three points, a wheel centre, and a rocker with a push rod.
hp::Geometry geometry() {
  hp::Geometry g;
  g.label = "test";
  g.points = {{"UPRI_LowPnt_fl", {0, 700, 150}},  {"UPRI_UppPnt_fl", {-10, 650, 450}},
              {"UPRI_TiePnt_fl", {30, 760, 250}}, {"TIRE_WheelCentre_fl", {0, 800, 300}},
              {"CHAS_RocAx1_fl", {0, 300, 500}},    {"ROCK_RodPnt_fl", {0, 320, 540}}};
  g.links = {{"UPRI_LowPnt_fl", "UPRI_UppPnt_fl"}, {"CHAS_RocAx1_fl", "ROCK_RodPnt_fl"},
             {"ROCK_RodPnt_fl", "UPRI_LowPnt_fl"}, {"UPRI_LowPnt_fl", "NOT_APoint_fl"}};
  g.wheels["fl"] = {{0, 800, 300}, {0, 1, 0}, 600, 250, {"UPRI_LowPnt_fl", "UPRI_UppPnt_fl", "UPRI_TiePnt_fl"}};
  g.elements = {{hardpoint::Element::Kind::coilover, "ROCK_RodPnt_fl", "CHAS_RocAx1_fl"},
                {hardpoint::Element::Kind::damper, "UPRI_LowPnt_fl", "NOT_APoint_fl"}};
  return g;
}

TEST(View3d, DrawsEveryPointAndLinkTheSweepGivesPositionsFor) {
  hp::ChannelTable sweep{"test", {col("heave_mm"), col("toe_fl")}, {}};
  for (const auto& [key, p] : geometry().points)
    for (const char* xyz : {"_x", "_y", "_z"}) sweep.columns.push_back(col(key + xyz));
  // Step k moves every point by (k, 2k, 3k) mm.
  for (int k = 0; k < 2; ++k) {
    std::vector<double> row = {10.0 * k, 0.1};
    for (const auto& [key, p] : geometry().points)
      for (int i = 0; i < 3; ++i) row.push_back(p[i] + (i + 1) * k);
    sweep.rows.push_back(row);
  }
  const hp::Animation a = hp::animation(geometry(), sweep);
  // Points in the geometry's (sorted) order.
  EXPECT_THAT(a.points, ElementsAre("CHAS_RocAx1_fl", "ROCK_RodPnt_fl", "TIRE_WheelCentre_fl", "UPRI_LowPnt_fl",
                                    "UPRI_TiePnt_fl", "UPRI_UppPnt_fl"));
  // The link to a point that does not exist is left out; the rocker's are kept.
  EXPECT_THAT(a.segments, ElementsAre(std::array<int, 2>{3, 5}, std::array<int, 2>{0, 1}, std::array<int, 2>{1, 3}));
  ASSERT_EQ(a.xyz.size(), 2u);
  EXPECT_THAT(a.input, ElementsAre(0.0, 10.0));
  // UPRI_UppPnt_fl (index 5) at step 1: (-10 + 1, 650 + 2, 450 + 3).
  EXPECT_EQ(a.xyz[1][15], -9);
  EXPECT_EQ(a.xyz[1][16], 652);
  EXPECT_EQ(a.xyz[1][17], 453);
  // Triangle areas with the centre (0, 800, 300), by hand: Low-Tie |(0,-100,-150)x(30,-40,-50)|
  // = |(-1000, -4500, 3000)| = 5500; Low-Upp |(0,-100,-150)x(-10,-150,150)| = |(-37500, 1500,
  // -1000)| = 37543; Tie-Upp |(30,-40,-50)x(-10,-150,150)| = |(-13500, -4000, -4900)| = 14908.
  ASSERT_EQ(a.wheels.size(), 1u);
  EXPECT_EQ(a.wheels[0].centre, 2);
  EXPECT_EQ(a.wheels[0].carrier, (std::array<int, 2>{3, 5}));
  EXPECT_EQ(a.wheels[0].diameter, 600);
  // The coil-over between ROCK_RodPnt_fl (1) and CHAS_RocAx1_fl (0); the damper to a point that
  // does not exist is left out.
  ASSERT_EQ(a.elements.size(), 1u);
  EXPECT_EQ(a.elements[0].kind, "coilover");
  EXPECT_EQ(a.elements[0].from, 1);
  EXPECT_EQ(a.elements[0].to, 0);
}

TEST(View3d, WithoutPositionColumnsTheStaticGeometry) {
  const hp::Animation a = hp::animation(geometry(), hp::ChannelTable{"test", {col("heave_mm"), col("toe_fl")}, {{0, 0.1}}});
  ASSERT_EQ(a.xyz.size(), 1u);
  EXPECT_EQ(a.xyz[0], a.rest);
  EXPECT_EQ(a.points.size(), 6u);
  const std::string html = hp::view3d_html({{"heave [mm]", {a}}});
  EXPECT_THAT(html, HasSubstr("id=\"hp3d\""));
  EXPECT_THAT(html, HasSubstr("ROCK_RodPnt_fl"));
  EXPECT_EQ(html.find("<select"), std::string::npos);  // one sweep: no selector
  // three.js and the view inline, nothing fetched.
  EXPECT_THAT(html, HasSubstr("var THREE="));
  EXPECT_THAT(html, HasSubstr("window.hardpointView3d = create"));
  EXPECT_EQ(html.find(" src="), std::string::npos);
}

TEST(View3d, LabelsCannotCloseTheScript) {
  hp::Geometry g = geometry();
  g.label = "</script><b>x";
  const std::string html = hp::view3d_html({{"heave [mm]", {hp::animation(g, {})}}});
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
}

}  // namespace
