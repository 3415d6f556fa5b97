// Channel labels, and the simulation page built from a sweep's typed columns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "report/channels.hpp"
#include "report/simulation_page.hpp"

namespace hp = hardpoint::report;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

hp::ChannelTable sweep(const std::string& label, double toe_gain) {
  hp::ChannelTable t{label, {}, {}};
  for (const char* name : {"heave_mm", "toe_fl", "toe_fr", "camber_fl", "wheelbase_left", "UPRI_LowPnt_fl_x",
                           "roll_centre_z_front"})
    t.columns.push_back(*hardpoint::find_column(name));
  for (double h : {-20.0, 0.0, 20.0}) t.rows.push_back({h, toe_gain * h, -toe_gain * h, -1 - 0.02 * h, 2700 + 0.1 * h, 5, 40 - h});
  return t;
}

}  // namespace

TEST(Channels, Labels) {
  EXPECT_EQ(hp::input_label(hardpoint::Motion::Heave), "heave [mm]");
  EXPECT_EQ(hp::input_label(hardpoint::Motion::Roll), "roll [deg]");
  EXPECT_EQ(hp::input_label(hardpoint::Motion::Steer), "steering wheel angle [deg]");
  EXPECT_EQ(hp::channel_label(hardpoint::channel_info(hardpoint::ChannelId::toe)), "toe [deg]");
  EXPECT_EQ(hp::channel_label(hardpoint::channel_info(hardpoint::ChannelId::roll_stiffness)), "roll_stiffness [N*m/deg]");
}

TEST(SimulationPage, OnePlotPerChannelCornersOverlaid) {
  const std::string page = hp::simulation_page_html({"simulate model.yaml", "0.1.0", {sweep("model.yaml", 0.01)}, {}});
  // toe, camber, wheelbase_left, roll_centre_z; the position column is not a channel
  EXPECT_EQ(count(page, "class=\"frame\""), 4u);
  EXPECT_THAT(page, Not(HasSubstr("UPRI_LowPnt")));
  for (const char* text : {"toe [deg]", "camber [deg]", "wheelbase_left [mm]", "roll_centre_z [mm]", "heave [mm]",
                           ">fl</text>", ">fr</text>", ">front</text>"})
    EXPECT_THAT(page, HasSubstr(text));
  EXPECT_EQ(count(page, "<path d="), 5u);   // one line per column plotted
}

TEST(SimulationPage, ComparesTwoDesigns) {
  const std::string page = hp::simulation_page_html(
      {"compare", "0.1.0", {sweep("a.yaml", 0.01), sweep("b.yaml", 0.02)}, {}});
  EXPECT_EQ(count(page, "class=\"frame\""), 4u);
  EXPECT_EQ(count(page, "<path d="), 10u);
  // legend per plot: each corner or axle drawn, then each design
  EXPECT_EQ(count(page, ">fl</text>"), 2u);   // toe, camber
  EXPECT_EQ(count(page, ">front</text>"), 1u);
  EXPECT_EQ(count(page, ">b.yaml</text>"), 4u);
  EXPECT_THAT(page, HasSubstr("b.yaml (dashed)"));
  EXPECT_EQ(count(page, "stroke-dasharray=\"7 4\""), 5u + 4u);   // b's lines and its legend entries
}

TEST(SimulationPage, DrawsTheGeometry) {
  hp::Geometry g{"model.yaml", {{"UPRI_LowPnt_fl", {0, 700, 200}}, {"CHAS_LowFor_fl", {200, 300, 150}}},
                 {{"UPRI_LowPnt_fl", "CHAS_LowFor_fl"}}, {}};
  g.corners = {{"UPRI_LowPnt_fl", "fl"}, {"CHAS_LowFor_fl", "fl"}};
  const std::string page = hp::simulation_page_html({"simulate", "0.1.0", {sweep("model.yaml", 0.01)}, {g}});
  EXPECT_EQ(count(page, "class=\"frame\""), 4u + 3u);   // no front view of the empty rear axle
  EXPECT_THAT(page, HasSubstr("Side view"));
}

TEST(SimulationPage, RejectsSweepsOfDifferentInputs) {
  hp::ChannelTable roll = sweep("b.yaml", 0.02);
  roll.columns[0] = *hardpoint::find_column("roll_deg");
  EXPECT_THROW(hp::simulation_page_html({"compare", "0.1.0", {sweep("a.yaml", 0.01), roll}, {}}), std::invalid_argument);
  hp::ChannelTable ragged = sweep("a.yaml", 0.01);
  ragged.rows[1].pop_back();
  EXPECT_THROW(hp::simulation_page_html({"x", "0.1.0", {ragged}, {}}), std::invalid_argument);
}
