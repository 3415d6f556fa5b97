// The wheel and the links as solids (kinematics/packaging.hpp): the distances by hand, and the
// GT3 car's checks at its static position against the wheel's placement.
#include <gtest/gtest.h>

#include <cmath>

#include "io/model_file.hpp"
#include "kinematics/packaging.hpp"
#include "kinematics/sweep.hpp"

namespace hardpoint {
namespace {

TEST(Packaging, SegmentDistancesByHand) {
  const auto d = [](Vec3 a0, Vec3 a1, Vec3 b0, Vec3 b1) { return segment_distance(a0, a1, b0, b1); };
  // Parallel, overlapping: the distance between the lines.
  EXPECT_DOUBLE_EQ(d({0, 0, 0}, {10, 0, 0}, {2, 3, 0}, {8, 3, 0}), 3.0);
  // Parallel, apart along their direction: end to end, (1, 0, 0) to (4, 4, 0).
  EXPECT_DOUBLE_EQ(d({0, 0, 0}, {1, 0, 0}, {4, 4, 0}, {6, 4, 0}), 5.0);
  EXPECT_DOUBLE_EQ(d({0, 0, 0}, {1, 0, 0}, {6, 4, 0}, {4, 4, 0}), 5.0);
  // Crossing at right angles 2 apart, and meeting.
  EXPECT_DOUBLE_EQ(d({-1, 0, 0}, {1, 0, 0}, {0, -1, 2}, {0, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(d({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}), 0.0);
  // Touching at an end; and skew lines whose closest points lie beyond one segment's end:
  // (1, 0, 0) and (3, 0, 1).
  EXPECT_DOUBLE_EQ(d({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 5, 0}), 0.0);
  EXPECT_DOUBLE_EQ(d({0, 0, 0}, {1, 0, 0}, {3, -1, 1}, {3, 1, 1}), std::sqrt(5.0));
  // A point and a segment; two points.
  EXPECT_DOUBLE_EQ(d({3, 4, 0}, {3, 4, 0}, {0, 0, 0}, {10, 0, 0}), 4.0);
  EXPECT_DOUBLE_EQ(d({3, 4, 0}, {3, 4, 0}, {0, 0, 0}, {0, 0, 0}), 5.0);
}

TEST(Packaging, RimExcessByHand) {
  // Barrel radius 200 about +y through the origin, inner edge at y = -150, mounting face at
  // y = +30; clearance 10: inside means y <= 20, and r <= 190 where y >= -160.
  const Rim rim{Vec3::Zero(), Vec3::UnitY(), 200, -150, 30};
  const auto at = [&](Vec3 p) { return rim_excess(rim, 10, p, p); };
  EXPECT_DOUBLE_EQ(at({0, 0, 0}), -20.0);      // 20 inboard of the face less the clearance
  EXPECT_DOUBLE_EQ(at({0, 25, 0}), 5.0);       // 5 beyond it
  EXPECT_DOUBLE_EQ(at({195, 0, 0}), 5.0);      // 5 beyond the barrel less the clearance
  EXPECT_DOUBLE_EQ(at({0, 0, -190}), 0.0);     // touching
  EXPECT_DOUBLE_EQ(at({195, -170, 0}), -190.0);  // inboard of the rim: free (the face margin)
  // A link from inboard, outside the barrel, to a point inside: it crosses y = -160 at
  // t = 140 / 300, where x = 300 - 200 t = 206.67, so 16.67 beyond the barrel less the clearance.
  EXPECT_NEAR(rim_excess(rim, 10, {300, -300, 0}, {100, 0, 0}), 50.0 / 3, 1e-12);
  // The same from x = 150: inside all along (x = 126.67 at the edge); the face limits it.
  EXPECT_DOUBLE_EQ(rim_excess(rim, 10, {150, -300, 0}, {100, 0, 0}), -20.0);
  // Tilted: the axis along +x, a point 25 beyond the face.
  const Rim turned{Vec3(5, 0, 0), Vec3::UnitX(), 200, -150, 30};
  EXPECT_DOUBLE_EQ(rim_excess(turned, 10, {50, 3, 4}, {50, 3, 4}), 25.0);
}

// The GT3 car with a rim of 330 mm width and 20 mm offset and 10 mm clearance, its rear
// UPRI_TiePnt moved to y = 906.9 (60 mm outboard of the wheel centre plane, issue 21).
TEST(Packaging, TheGT3RearTieRodPointBeyondTheMountingFace) {
  ModelSpec spec = io::read_model_spec(HARDPOINT_SOURCE_DIR "/examples/gt3/gt3.yaml");
  spec.packaging = {true, 10, 0};
  for (Axle a : kAxles) spec.axle(a).wheel_left.rim_width = 330, spec.axle(a).wheel_left.rim_offset = 20;
  at(spec.axle(Axle::Rear).left, "UPRI_TiePnt").y() = 906.9;
  const Model model = build_model(spec);
  const Packaging packaging(model);
  SweepOptions o;
  o.positions = true;
  const SweepResult r = static_position(model, o);
  const auto v = packaging.violations(model, r);
  // The rear wheel's centre plane is y = half_track 847.043 (camber and toe 0: the spin axis is
  // +y): the point lies 59.857 outboard of it, 39.857 beyond the face, 49.857 beyond the limit;
  // on both rear corners (the right one mirrors the left).
  std::vector<std::string> rear;
  for (const auto& x : v)
    if (x.parts == "UPRI_TiePnt and the rim") {
      EXPECT_NEAR(x.by, 906.9 - 847.043 - 20 + 10, 1e-9);
      EXPECT_FALSE(x.step.has_value());
      rear.push_back(std::string(corner_name(x.corner)));
    }
  EXPECT_EQ(rear, (std::vector<std::string>{"rl", "rr"}));
  const auto e = packaging.excess(model, r, packaging.locate(r.layout));
  EXPECT_GE(e.rim, 906.9 - 847.043 - 10);  // the tie rod out to it reaches as far
  EXPECT_EQ(e.links, -std::numeric_limits<double>::infinity());  // link distances not asked
}

}  // namespace
}  // namespace hardpoint
