// The channel registry against the columns the sweeps write and against docs/channels.md.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "kinematics/sweep.hpp"
#include "test_models.hpp"

namespace hardpoint {
namespace {

TEST(ChannelRegistry, EveryColumnIsTypedWithAUnitAndEveryChannelIsWritten) {
  // Front rack, rear toe link; spring rates for the rate channels.
  ModelSpec spec = io::read_model_spec(std::string(HARDPOINT_SOURCE_DIR) + "/examples/gt3/gt3.yaml");
  for (Axle a : kAxles) spec.axle(a).spring_rate = 100;
  const Model gt3 = build_model(spec);
  std::set<ChannelId> written;
  // FSAE: rockers and anti-roll bars (U-bars, T-bars), torsion bars and third springs.
  // Heave again under a load: the force channels (refused with a torsion bar). The five-link
  // car: its links' forces. The truck front: its Pitman arm.
  const Model five_link = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/five-link/model.yaml");
  const Model pitman = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/pitman/model.yaml");
  // The truck: a solid axle's own channels.
  const Model truck = io::load_model(std::string(HARDPOINT_SOURCE_DIR) + "/examples/truck/model.yaml");
  // Its rear as a three-link (the upper link on the centreline) with a Watt's linkage.
  ModelSpec watt = truck.spec;
  SolidAxleSpec axle = *watt.axle(Axle::Rear).solid_axle;
  axle.links = AxleLinks::ThreeLink;
  axle.lateral = LateralLocator::Watt;
  axle.point[std::size_t(AxlePoint::CHAS_PanPnt)] = axle.point[std::size_t(AxlePoint::AXLE_PanPnt)] = std::nullopt;
  axle.set(AxlePoint::AXLE_UppLnk, {-3380, 0, 560});
  axle.set(AxlePoint::CHAS_UppLnk, {-2930, 0, 620});
  axle.set(AxlePoint::AXLE_WatPiv, {-3300, 0, 420});
  axle.set(AxlePoint::WATT_UppPnt, {-3300, 0, 500});
  axle.set(AxlePoint::WATT_LowPnt, {-3300, 0, 340});
  axle.set(AxlePoint::CHAS_WatUpp, {-3300, -500, 500});
  axle.set(AxlePoint::CHAS_WatLow, {-3300, 500, 340});
  watt.axle(Axle::Rear).solid_axle = std::make_shared<const SolidAxleSpec>(axle);
  watt.present[int(Axle::Rear)] = true;  // build_model hides a solid axle from has()
  const Model truck_watt = build_model(watt);
  for (const Model& model : {gt3, test::fsae(), test::fsae_tbar(), test::fsae_third_spring(), five_link, pitman, truck, truck_watt})
    for (std::size_t k = 0; k <= kMotions.size(); ++k) {
      const Motion m = k < kMotions.size() ? kMotions[k] : Motion::Heave;
      SweepOptions opt;
      opt.positions = true;
      if (k == kMotions.size()) {
        if (model.spec.axle(Axle::Front).actuation.torsion_bar) continue;
        opt.load.emplace();
      }
      const SweepResult r = run_sweep(model, SweepSpec{m, 0, 0, 1, {}, {}, {}}, opt);
      ASSERT_EQ(r.layout.ids.size(), r.layout.columns.size());
      for (std::size_t i = 0; i < r.layout.ids.size(); ++i) {
        const Column& c = r.layout.ids[i];
        EXPECT_EQ(column_name(c), r.layout.columns[i]);
        EXPECT_FALSE(column_unit(c).empty()) << r.layout.columns[i];
        // The name leads back to the column: names are unique and find_column inverts them.
        EXPECT_EQ(find_column(r.layout.columns[i]), c) << r.layout.columns[i];
        EXPECT_EQ(r.layout.find(c), i) << r.layout.columns[i];
        if (c.kind == Column::Kind::Channel) written.insert(c.channel);
        if (c.kind == Column::Kind::Channel) { EXPECT_FALSE(c.info().kc) << r.layout.columns[i]; }
      }
      EXPECT_EQ(r.layout.ids[0].kind, Column::Kind::Input);
    }
  // The K&C rig's gradients are the columns of a K&C layout, named as the sweeps' are, and no others.
  const ChannelLayout kc = ChannelLayout::make_kc(gt3);
  for (std::size_t i = 1; i < kc.ids.size(); ++i) {
    EXPECT_EQ(find_column(kc.columns[i]), kc.ids[i]) << kc.columns[i];
    EXPECT_TRUE(kc.ids[i].info().kc) << kc.columns[i];
    written.insert(kc.ids[i].channel);
  }
  EXPECT_TRUE(kc.find("kc_steering_ratio_front") && !kc.find("kc_steering_ratio_rear"));  // the rear has no rack
  for (const ChannelInfo& c : channel_registry()) EXPECT_TRUE(written.count(c.id)) << c.name;
  // By hand, from docs/channels.md:
  EXPECT_EQ(column_unit(*find_column("camber_body_fl")), "deg");
  EXPECT_EQ(column_unit(*find_column("steering_ratio_front")), "-");
  EXPECT_EQ(column_unit(*find_column("anti_squat_rr")), "%");
  EXPECT_EQ(column_unit(*find_column("UPRI_TiePnt_fl_z")), "mm");
  EXPECT_EQ(column_unit(*find_column("roll_deg")), "deg");
  EXPECT_EQ(find_column("roll_centre_z_rear")->axle, Axle::Rear);
  EXPECT_EQ(column_unit(*find_column("rocker_angle_rate_fr")), "deg/mm");
  EXPECT_EQ(column_unit(*find_column("force_lower_front_leg_rl")), "N");
  EXPECT_EQ(find_column("force_tie_rod_fr")->channel, ChannelId::force_tie_rod);
  EXPECT_EQ(find_column("link_force_max_rr")->corner, Corner::RR);
  EXPECT_EQ(member_channel("drop_link")->id, ChannelId::force_drop_link);
  EXPECT_FALSE(member_channel("damper"));  // quasi-static: no force
  EXPECT_EQ(find_column("TIRE_ContactPatch_rl_y")->locus, Column::Locus::ContactPatch);
  EXPECT_FALSE(find_column("camber_front"));  // camber is a corner channel
  EXPECT_FALSE(find_column("camber"));
}

TEST(ChannelRegistry, DocsListExactlyTheRegistrysChannelsWithTheirUnitsAndScopes) {
  std::ifstream docs(std::string(HARDPOINT_SOURCE_DIR) + "/docs/channels.md");
  ASSERT_TRUE(docs);
  std::map<std::string, std::pair<std::string, Scope>> listed;
  std::optional<Scope> scope;
  for (std::string line; std::getline(docs, line);) {
    if (line.starts_with("## ")) {
      scope = line.starts_with("## Per corner") ? std::optional(Scope::Corner)
              : line.starts_with("## Per axle") ? std::optional(Scope::Axle)
              : line.starts_with("## Vehicle")  ? std::optional(Scope::Vehicle)
                                                : std::nullopt;
      continue;
    }
    if (!scope || !line.starts_with("| ") || line.starts_with("| channel") || line.starts_with("|---")) continue;
    const std::size_t a = line.find(" | "), b = line.find(" | ", a + 3);
    listed[line.substr(2, a - 2)] = {line.substr(a + 3, b - a - 3), *scope};
  }
  EXPECT_EQ(listed.size(), channel_registry().size());
  for (const ChannelInfo& c : channel_registry()) {
    ASSERT_TRUE(listed.count(std::string(c.name))) << c.name << " is not in docs/channels.md";
    EXPECT_EQ(listed[std::string(c.name)].first, c.unit) << c.name;
    EXPECT_EQ(listed[std::string(c.name)].second, c.scope) << c.name;
  }
}

}  // namespace
}  // namespace hardpoint
