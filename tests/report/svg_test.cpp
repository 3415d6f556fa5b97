// The SVG geometry of plots against values mapped by hand from the axis limits and the frame.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>

#include "report/svg.hpp"
#include "report/views.hpp"

namespace hp = hardpoint::report;
using ::testing::ElementsAre;
using ::testing::DoubleNear;

namespace {

struct Frame {
  double x, y, w, h;
};

Frame frame(const std::string& svg) {
  std::smatch m;
  const std::regex re(R"re(<rect class="frame" x="([-0-9.]+)" y="([-0-9.]+)" width="([-0-9.]+)" height="([-0-9.]+)")re");
  EXPECT_TRUE(std::regex_search(svg, m, re)) << svg;
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])};
}

// The vertices of the first <path> of the series, in order.
std::vector<std::pair<double, double>> path_points(const std::string& svg) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(svg, m, std::regex(R"re(<path d="([^"]*)")re"))) << svg;
  const std::string d = m[1];
  std::vector<std::pair<double, double>> out;
  const std::regex vertex(R"(([-0-9.]+),([-0-9.]+))");
  for (auto it = std::sregex_iterator(d.begin(), d.end(), vertex); it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return out;
}

hp::Plot one_line(hp::Axis x, hp::Axis y, std::vector<double> xs, std::vector<double> ys) {
  hp::Plot p{"test", std::move(x), std::move(y)};
  p.width = 460;
  p.series.emplace_back("curve", std::move(xs), std::move(ys), hp::Style{"#ff0000"});
  return p;
}

}  // namespace

TEST(Svg, FrameFollowsTheLayout) {
  const Frame f = frame(hp::render(one_line({"x"}, {"y"}, {0, 1}, {0, 1})));
  // 460 px wide, 70 px left of the frame, 18 px right of it, 30 px above, 230 px tall.
  EXPECT_DOUBLE_EQ(f.x, 70);
  EXPECT_DOUBLE_EQ(f.y, 30);
  EXPECT_DOUBLE_EQ(f.w, 460 - 70 - 18);
  EXPECT_DOUBLE_EQ(f.h, 230);
}

TEST(Svg, CurvePointLandsAtItsPixel) {
  const std::string svg =
      hp::render(one_line({"x [mm]", hp::Scale::linear, hp::Range{0, 10}}, {"y [deg]", hp::Scale::linear, hp::Range{-1, 3}},
                          {0, 2.5, 10}, {-1, 0, 3}));
  const Frame f = frame(svg);
  const auto pts = path_points(svg);
  ASSERT_EQ(pts.size(), 3u);
  // x = 2.5 is a quarter of the way across [0, 10]; y = 0 a quarter of the way up [-1, 3].
  EXPECT_NEAR(pts[1].first, f.x + 0.25 * f.w, 0.01);
  EXPECT_NEAR(pts[1].second, f.y + f.h - 0.25 * f.h, 0.01);
  EXPECT_NEAR(pts[0].first, f.x, 0.01);
  EXPECT_NEAR(pts[0].second, f.y + f.h, 0.01);
  EXPECT_NEAR(pts[2].first, f.x + f.w, 0.01);
  EXPECT_NEAR(pts[2].second, f.y, 0.01);
}

TEST(Svg, LogAxisPlacesDecadesEvenly) {
  const std::string svg = hp::render(
      one_line({"generation"}, {"fitness", hp::Scale::log, hp::Range{1, 1000}}, {0, 1}, {10, 1000}));
  const Frame f = frame(svg);
  const auto pts = path_points(svg);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].second, f.y + f.h * (1 - 1.0 / 3), 0.01);   // 10 is one decade of three up
  EXPECT_NEAR(pts[1].second, f.y, 0.01);
}

TEST(Svg, ReversedAxisGrowsToTheLeft) {
  const std::string svg =
      hp::render(one_line({"X [mm]", hp::Scale::linear, hp::Range{0, 10}, true}, {"y", hp::Scale::linear, hp::Range{0, 1}},
                          {2.5, 10}, {0, 1}));
  const Frame f = frame(svg);
  const auto pts = path_points(svg);
  EXPECT_NEAR(pts[0].first, f.x + 0.75 * f.w, 0.01);
  EXPECT_NEAR(pts[1].first, f.x, 0.01);
}

TEST(Svg, RightAxisSeriesUsesItsOwnRange) {
  hp::Plot p{"weights", {"x", hp::Scale::linear, hp::Range{0, 1}}, {"y", hp::Scale::linear, hp::Range{0, 100}}};
  p.width = 460;
  p.y2 = hp::Axis{"weight", hp::Scale::linear, hp::Range{0, 2}};
  p.series.emplace_back("weight", std::vector<double>{0, 1}, std::vector<double>{0.5, 2}, hp::Style{}, hp::Mark::line, true);
  const std::string svg = hp::render(p);
  const Frame f = frame(svg);
  EXPECT_DOUBLE_EQ(f.w, 460 - 70 - 62);   // room for the right-hand tick labels
  const auto pts = path_points(svg);
  EXPECT_NEAR(pts[0].second, f.y + f.h * 0.75, 0.01);
  EXPECT_NEAR(pts[1].second, f.y, 0.01);
}

TEST(Svg, NanAndNonPositiveOnLogBreakTheLine) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string linear = hp::render(one_line({"x"}, {"y"}, {0, 1, nan, 2, 3}, {1, 2, 0, 3, 4}));
  EXPECT_EQ(std::count(linear.begin(), linear.end(), 'M'), 2);
  const std::string log = hp::render(one_line({"x"}, {"y", hp::Scale::log}, {0, 1, 2, 3}, {1, 0, 3, 4}));
  const auto d = log.substr(log.find("<path d="));
  EXPECT_EQ(std::count(d.begin(), d.begin() + d.find('"', 9), 'M'), 2);
}

TEST(Svg, EqualAspectMakesAMillimetreTheSameLengthBothWays) {
  hp::Plot p{"view", {"X [mm]"}, {"Z [mm]"}};
  p.equal_aspect = true;
  p.series.emplace_back("", std::vector<double>{0, 100, 0}, std::vector<double>{0, 0, 10}, hp::Style{});
  const auto pts = path_points(hp::render(p));
  ASSERT_EQ(pts.size(), 3u);
  const double px_per_mm_x = (pts[1].first - pts[0].first) / 100;
  const double px_per_mm_y = (pts[0].second - pts[2].second) / 10;
  EXPECT_NEAR(px_per_mm_x, px_per_mm_y, 0.01);
}

TEST(Svg, AutoRangeEndsOnTicks) {
  const std::string svg = hp::render(one_line({"x"}, {"y"}, {0, 1}, {0.3, 9.6}));
  EXPECT_THAT(hp::ticks(0, 10, hp::Scale::linear), ElementsAre(0, 2, 4, 6, 8, 10));
  EXPECT_NE(svg.find(">10</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
}

TEST(Svg, Ticks) {
  EXPECT_THAT(hp::ticks(-3.2, 7.9, hp::Scale::linear), ElementsAre(-2, 0, 2, 4, 6));
  EXPECT_THAT(hp::ticks(0, 1, hp::Scale::linear),
              ElementsAre(0, DoubleNear(0.2, 1e-12), DoubleNear(0.4, 1e-12), DoubleNear(0.6, 1e-12),
                          DoubleNear(0.8, 1e-12), 1));
  EXPECT_THAT(hp::ticks(1, 1e4, hp::Scale::log), ElementsAre(1, 10, 100, 1000, 10000));
  EXPECT_THAT(hp::ticks(1, 100, hp::Scale::log), ElementsAre(1, 2, 5, 10, 20, 50, 100));
  EXPECT_THAT(hp::ticks(1e-6, 1e12, hp::Scale::log), ElementsAre(1e-6, 1e-3, 1, 1e3, 1e6, 1e9, 1e12));
  // A span of 64 at 1e17 (the Chrono car's pitch centre in heave: its side-view lines are
  // almost parallel): ticks every 10, whose index 1e16 is past 2^53. It ran out of memory.
  const std::vector<double> far = hp::ticks(1e17, 1e17 + 64, hp::Scale::linear);
  EXPECT_FALSE(far.empty());
  EXPECT_LE(far.size(), 32u);
  for (double t : far) EXPECT_TRUE(t >= 1e17 && t <= 1e17 + 64) << t;
}

TEST(Svg, EscapesText) {
  EXPECT_EQ(hp::escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  hp::Plot p = one_line({"x<1>"}, {"y"}, {0, 1}, {0, 1});
  EXPECT_EQ(hp::render(p).find("x<1>"), std::string::npos);
}

TEST(Svg, BarLengthsAreProportionalToValues) {
  hp::BarChart chart{"shares", "share [%]"};
  chart.categories = {"a", "b"};
  chart.bars = {hp::Bars{"optimized", {25, 50}, "#d6402b"}};
  const std::string svg = hp::render(chart);
  const std::regex bar(R"re(<rect x="[-0-9.]+" y="[-0-9.]+" width="([-0-9.]+)" height="[-0-9.]+" fill="#d6402b")re");
  std::vector<double> widths;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator(); ++it)
    widths.push_back(std::stod((*it)[1]));
  ASSERT_EQ(widths.size(), 3u);   // two bars and the legend swatch
  const Frame f = frame(svg);
  EXPECT_NEAR(widths[1], f.w, 0.01);         // 50 ends the axis [0, 50]
  EXPECT_NEAR(widths[0], f.w / 2, 0.01);
}

namespace {

const hp::Series& named(const hp::Plot& p, const std::string& name, hp::Mark mark) {
  for (const auto& s : p.series)
    if (s.name == name && s.mark == mark) return s;
  throw std::runtime_error("no series " + name);
}

std::pair<double, double> extent(const std::vector<double>& v) {
  double lo = INFINITY, hi = -INFINITY;
  for (double x : v)
    if (!std::isnan(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return {lo, hi};
}

}  // namespace

TEST(Views, ProjectEachViewOntoItsAxes) {
  hp::Geometry g{"baseline", {{"UPRI_LowPnt_fl", {10, 500, 300}}, {"UPRI_LowPnt_rl", {-2600, 510, 280}}}, {}, {}};
  g.corners = {{"UPRI_LowPnt_fl", "fl"}, {"UPRI_LowPnt_rl", "rl"}};
  const auto views = hp::three_views({g}, {});
  ASSERT_EQ(views.size(), 4u);
  const auto& joints = [&](size_t v) -> const hp::Series& {
    for (const auto& s : views[v].series)
      if (s.mark == hp::Mark::points) return s;
    throw std::runtime_error("no joints");
  };
  // front view of the front axle: Y across, Z up; the rear corner is not in it
  EXPECT_THAT(joints(0).x, ElementsAre(500));
  EXPECT_THAT(joints(0).y, ElementsAre(300));
  EXPECT_EQ(views[0].x.label, "Y [mm]");
  EXPECT_THAT(joints(1).x, ElementsAre(510));
  // side view from the left: X across, growing to the left (points in key order: fl, rl)
  EXPECT_THAT(joints(2).x, ElementsAre(10, -2600));
  EXPECT_TRUE(views[2].x.reversed);
  // top view: X across, Y up
  EXPECT_THAT(joints(3).y, ElementsAre(500, 510));
  EXPECT_TRUE(views[3].equal_aspect);
}

TEST(Views, WheelOutlineSpansDiameterAndWidth) {
  hp::Geometry g{"baseline", {}, {}, {{"fl", hp::Wheel{{0, 800, 340}, {0, 1, 0}, 680, 300}}}};
  const auto views = hp::three_views({g}, {});
  ASSERT_EQ(views.size(), 3u);   // nothing on the rear axle
  const hp::Series& front = views[0].series.front();   // wheels come first
  EXPECT_THAT(extent(front.x), ::testing::Pair(DoubleNear(650, 1e-9), DoubleNear(950, 1e-9)));
  EXPECT_THAT(extent(front.y), ::testing::Pair(DoubleNear(0, 1e-9), DoubleNear(680, 1e-9)));
  const hp::Series& top = views[2].series.front();
  EXPECT_THAT(extent(top.x), ::testing::Pair(DoubleNear(-340, 1e-9), DoubleNear(340, 1e-9)));
}

TEST(Views, RegionsAreDrawnOnTheirCorner) {
  hp::Region box{"CHAS_TiePnt", "front", "fl", hp::Region::Shape::box, {-10, 400, 180}, {90, 480, 280}};
  hp::Region sphere{"UPRI_TiePnt", "rear", "rl", hp::Region::Shape::sphere};
  sphere.centre = {-2800, 790, 280};
  sphere.radius = 100;
  const auto views = hp::three_views({}, {box, sphere});
  ASSERT_EQ(views.size(), 4u);
  const auto& front = named(views[0], "design region", hp::Mark::area);
  EXPECT_THAT(extent(front.x), ::testing::Pair(400, 480));
  EXPECT_THAT(extent(front.y), ::testing::Pair(180, 280));
  const auto& rear = named(views[1], "design region", hp::Mark::area);
  EXPECT_THAT(extent(rear.x), ::testing::Pair(DoubleNear(690, 1e-9), DoubleNear(890, 1e-9)));
}

// An oblique cylinder's outline in each view spans its exact extent there (the end discs reach
// r * sqrt(1 - u_c^2) beyond the axis ends); an ellipsoid's spans its semi-axes; exclusions
// are a series of their own.
TEST(Views, CylindersEllipsoidsAndExclusionsAreOutlined) {
  hp::Region cylinder{"UPRI_TiePnt", "front", "fl", hp::Region::Shape::cylinder};
  cylinder.ends = {{{0, 700, 200}, {30, 740, 200}}};  // axis (3, 4, 0) / 5
  cylinder.radius = 10;
  hp::Region ellipsoid{"CHAS_TiePnt", "front", "fl", hp::Region::Shape::ellipsoid};
  ellipsoid.centre = {50, 300, 250};
  ellipsoid.semi_axes = {20, 10, 5};
  ellipsoid.exclusion = true;
  const auto views = hp::three_views({}, {cylinder, ellipsoid});
  ASSERT_EQ(views.size(), 3u);  // nothing on the rear axle
  const auto& front = named(views[0], "design region", hp::Mark::area);  // across Y, up Z
  EXPECT_THAT(extent(front.x), ::testing::Pair(DoubleNear(700 - 6, 1e-9), DoubleNear(740 + 6, 1e-9)));  // 10 * 3/5
  EXPECT_THAT(extent(front.y), ::testing::Pair(DoubleNear(190, 0.03), DoubleNear(210, 0.03)));  // 48 rim points
  const auto& top = named(views[2], "design region", hp::Mark::area);  // across X, up Y
  EXPECT_THAT(extent(top.x), ::testing::Pair(DoubleNear(-8, 1e-9), DoubleNear(38, 1e-9)));  // 10 * 4/5
  const auto& keep_out = named(views[0], "keep-out region", hp::Mark::area);
  EXPECT_THAT(extent(keep_out.x), ::testing::Pair(DoubleNear(290, 1e-9), DoubleNear(310, 1e-9)));
  EXPECT_THAT(extent(keep_out.y), ::testing::Pair(DoubleNear(245, 1e-9), DoubleNear(255, 1e-9)));
  EXPECT_NE(named(views[0], "keep-out region", hp::Mark::area).style.dash, named(views[0], "design region", hp::Mark::area).style.dash);
}

// A spring, a damper and a coil-over in the front view (across Y, up Z), each in that view's
// plane, so its length there is its own: the spring's zig-zag starts and ends on its two
// joints and swings 0.1 of its length to either side; the damper is a rod from the moving end
// and a closed body ending on the chassis end; the coil-over is both. Their links are not drawn
// as lines, and an element seen end-on (the side view looks along the spring) adds nothing.
TEST(Views, SpringsAndDampersAreDrawnAsTheirSymbols) {
  hp::Geometry g{"baseline",
                 {{"S1_fl", {0, 500, 200}}, {"S2_fl", {0, 500 + 60, 200 + 80}},   // length 100
                  {"D1_fl", {0, 600, 200}}, {"D2_fl", {0, 600, 400}},             // length 200
                  {"C1_fl", {0, 700, 200}}, {"C2_fl", {0, 700, 300}},
                  {"L1_fl", {0, 800, 200}}, {"L2_fl", {0, 850, 200}}},
                 {{"S1_fl", "S2_fl"}, {"D2_fl", "D1_fl"}, {"C1_fl", "C2_fl"}, {"L1_fl", "L2_fl"}},
                 {},
                 {{hp::Element::Kind::spring, "S1_fl", "S2_fl"},
                  {hp::Element::Kind::damper, "D1_fl", "D2_fl"},
                  {hp::Element::Kind::coilover, "C1_fl", "C2_fl"}}};
  for (const auto& [key, p] : g.points) g.corners[key] = "fl";
  // Each design's symbols follow its links (named after the design).
  const auto symbols_of = [](const hp::Plot& plot) -> const hp::Series& {
    const auto links = std::ranges::find_if(plot.series, [](const hp::Series& s) { return s.name == "baseline"; });
    if (links == plot.series.end() || links + 1 == plot.series.end()) throw std::runtime_error("no links");
    return *(links + 1);
  };
  const auto views = hp::three_views({g}, {});
  EXPECT_THAT((&symbols_of(views[0]) - 1)->x, ElementsAre(800, 850, ::testing::IsNan()));   // only the plain link
  const hp::Series& symbols = symbols_of(views[0]);
  // The NaN-separated runs: spring; damper rod, body; coil-over rod, body, coil.
  std::vector<std::vector<std::pair<double, double>>> runs(1);
  for (size_t i = 0; i < symbols.x.size(); ++i)
    if (std::isnan(symbols.x[i])) runs.emplace_back();
    else runs.back().emplace_back(symbols.x[i], symbols.y[i]);
  runs.pop_back();
  ASSERT_EQ(runs.size(), 6u);
  const auto near = [](std::pair<double, double> p, double x, double y) {
    return std::hypot(p.first - x, p.second - y) < 1e-9;
  };
  const auto& spring = runs[0];
  ASSERT_EQ(spring.size(), 2u + 8u + 2u);  // two straight ends and 8 half waves
  EXPECT_TRUE(near(spring.front(), 500, 200) && near(spring.back(), 560, 280));
  for (size_t k = 2; k < 10; ++k) {
    // signed distance from the spring's line, unit normal (-0.8, 0.6)
    const double d = -0.8 * (spring[k].first - 500) + 0.6 * (spring[k].second - 200);
    EXPECT_NEAR(d, (k % 2 ? -10.0 : 10.0), 1e-9) << k;
  }
  EXPECT_TRUE(near(runs[1].front(), 600, 200));                       // the rod on the moving end
  EXPECT_TRUE(near(runs[2].front(), 600, 400) && near(runs[2].back(), 600, 400));  // the body on the chassis end
  EXPECT_EQ(runs[2].size(), 6u);
  EXPECT_TRUE(near(runs[5].front(), 700, 200) && near(runs[5].back(), 700, 300));  // the coil-over's coil
  EXPECT_EQ(runs[5].size(), 12u);
  // The side view (across X, up Z) looks along a spring that runs along Y: it adds no run.
  hp::Geometry across = g;
  across.points["S2_fl"] = {0, 600, 200};
  const auto side = hp::three_views({across}, {});
  ASSERT_EQ(side[1].title.substr(0, 9), "Side view");
  EXPECT_EQ(std::ranges::count_if(symbols_of(side[1]).x, [](double x) { return std::isnan(x); }), 5);
}
