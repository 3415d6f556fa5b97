#include "report/views.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "report/style.hpp"

namespace hardpoint::report {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct View {
  std::string title;
  int across, up;                      // the coordinates drawn to the right and upwards
  bool across_reversed;
  Vec3 look;                           // viewing direction
  std::vector<std::string> corners;    // corners drawn
};

const std::vector<View>& views() {
  static const std::vector<View> all = {
      {"Front view, front axle: looking along -X (from the front), +Y to the right", 1, 2, false, {-1, 0, 0}, {"fl", "fr"}},
      {"Front view, rear axle: looking along -X (from the front), +Y to the right", 1, 2, false, {-1, 0, 0}, {"rl", "rr"}},
      {"Side view, left corners: from the left (looking along -Y), +X to the left", 0, 2, true, {0, -1, 0}, {"fl", "rl"}},
      {"Top view: from above (looking along -Z), +X to the right, +Y up", 0, 1, false, {0, 0, -1}, {"fl", "fr", "rl", "rr"}},
  };
  return all;
}

const char* axis_name(int i) { return i == 0 ? "X [mm]" : i == 1 ? "Y [mm]" : "Z [mm]"; }

Vec3 operator+(Vec3 a, Vec3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator*(double s, Vec3 a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3 cross(Vec3 a, Vec3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(Vec3 a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec3 unit(Vec3 a) { return (1 / norm(a)) * a; }

// The corner a point key belongs to; empty when it has none (drawn in every view).
std::string corner_of(const Geometry& g, const std::string& key) {
  const auto it = g.corners.find(key);
  return it == g.corners.end() ? "" : it->second;
}

bool shows(const View& view, const std::string& corner) {
  return corner.empty() || std::ranges::find(view.corners, corner) != view.corners.end();
}

void add(Series& s, const View& view, Vec3 p) {
  s.x.push_back(p[view.across]);
  s.y.push_back(p[view.up]);
}
void gap(Series& s) {
  s.x.push_back(nan);
  s.y.push_back(nan);
}

// Both rims of the tyre and, where the cylinder is seen from its side, its two outline edges.
void add_wheel(Series& s, const View& view, const Wheel& w) {
  const Vec3 a = unit(w.axis);
  const Vec3 u = unit(cross(a, std::fabs(a[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0})), v = cross(a, u);
  const double r = w.diameter / 2;
  for (double side : {-0.5, 0.5}) {
    const Vec3 rim = w.centre + (side * w.width) * a;
    for (int k = 0; k <= 48; ++k) {
      const double t = 2 * std::numbers::pi * k / 48;
      add(s, view, rim + (r * std::cos(t)) * u + (r * std::sin(t)) * v);
    }
    gap(s);
  }
  const Vec3 edge = cross(a, view.look);
  if (norm(edge) < 1e-6) return;   // seen along its axis: the rims are the outline
  for (double sign : {-1.0, 1.0}) {
    const Vec3 p = w.centre + (sign * r) * unit(edge);
    add(s, view, p + (-0.5 * w.width) * a);
    add(s, view, p + (0.5 * w.width) * a);
    gap(s);
  }
}

// The outline of a region as the view sees it (orthographic): a sphere's or an axis-aligned
// ellipsoid's is an ellipse, a cylinder's the convex hull of its two end circles.
void add_region(Series& s, const View& view, const Region& region) {
  const int i = view.across, j = view.up;
  switch (region.shape) {
    case Region::Shape::sphere:
    case Region::Shape::ellipsoid: {
      const bool ball = region.shape == Region::Shape::sphere;
      for (int k = 0; k <= 48; ++k) {
        const double t = 2 * std::numbers::pi * k / 48;
        Vec3 p = region.centre;
        p[i] += (ball ? region.radius : region.semi_axes[i]) * std::cos(t);
        p[j] += (ball ? region.radius : region.semi_axes[j]) * std::sin(t);
        add(s, view, p);
      }
      break;
    }
    case Region::Shape::cylinder: {
      const Vec3 a = region.ends[0], axis = region.ends[1] + (-1.0) * a;
      const Vec3 d = unit(axis), u = unit(cross(d, std::fabs(d[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0})), v = cross(d, u);
      std::vector<std::array<double, 2>> rim;
      for (const Vec3 end : {a, region.ends[1]})
        for (int k = 0; k < 48; ++k) {
          const double t = 2 * std::numbers::pi * k / 48;
          const Vec3 p = end + (region.radius * std::cos(t)) * u + (region.radius * std::sin(t)) * v;
          rim.push_back({p[i], p[j]});
        }
      // Andrew's monotone chain: the lower hull left to right, then the upper hull back.
      std::ranges::sort(rim);
      std::vector<std::array<double, 2>> hull;
      const auto turns_left = [&](const std::array<double, 2>& c) {
        const auto& a2 = hull[hull.size() - 2];
        const auto& b2 = hull.back();
        return (b2[0] - a2[0]) * (c[1] - a2[1]) - (b2[1] - a2[1]) * (c[0] - a2[0]) > 0;
      };
      for (int pass = 0; pass < 2; ++pass) {
        const std::size_t floor = hull.size();
        for (const auto& c : rim) {
          while (hull.size() >= floor + 2 && !turns_left(c)) hull.pop_back();
          hull.push_back(c);
        }
        hull.pop_back();
        std::ranges::reverse(rim);
      }
      for (const auto& c : hull) {
        s.x.push_back(c[0]);
        s.y.push_back(c[1]);
      }
      break;
    }
    case Region::Shape::box: {
      const double corners[4][2] = {{region.min[i], region.min[j]}, {region.max[i], region.min[j]},
                                    {region.max[i], region.max[j]}, {region.min[i], region.max[j]}};
      for (const auto& c : corners) {
        s.x.push_back(c[0]);
        s.y.push_back(c[1]);
      }
      break;
    }
  }
  gap(s);
}

// The symbol of a spring (a zig-zag of kCoilHalfWaves between two straight ends), a damper (a
// rod from the moving end into a body, an open rectangle, at the chassis end) or a coil-over
// (both), drawn along the element's line as the view sees it. Its half width is a share of the
// element's own length, so a short element seen at a slant keeps its proportions.
constexpr int kCoilHalfWaves = 8;
constexpr double kCoilHalfWidth = 0.1, kDamperHalfWidth = 0.05;  // shares of the length
constexpr double kCoilFrom = 0.15, kCoilTo = 0.85;                // where the zig-zag runs
constexpr double kRodEnd = 0.6, kBodyFrom = 0.4;                  // the rod reaches into the body

void add_element(Series& s, const View& view, Element::Kind kind, Vec3 from, Vec3 to) {
  const double ax = from[view.across], ay = from[view.up];
  const double dx = to[view.across] - ax, dy = to[view.up] - ay, seen = std::hypot(dx, dy);
  if (!(seen > 0)) return;  // seen end-on: its two joints are its drawing
  const double length = norm(to + (-1.0) * from), nx = -dy / seen, ny = dx / seen;
  const auto at = [&](double t, double w) {
    s.x.push_back(ax + t * dx + w * length * nx);
    s.y.push_back(ay + t * dy + w * length * ny);
  };
  if (kind != Element::Kind::spring) {
    at(0, 0), at(kRodEnd, 0), gap(s);
    at(1, 0), at(1, kDamperHalfWidth), at(kBodyFrom, kDamperHalfWidth), at(kBodyFrom, -kDamperHalfWidth),
        at(1, -kDamperHalfWidth), at(1, 0), gap(s);
  }
  if (kind != Element::Kind::damper) {
    at(0, 0), at(kCoilFrom, 0);
    for (int k = 0; k < kCoilHalfWaves; ++k)
      at(kCoilFrom + (k + 0.5) * (kCoilTo - kCoilFrom) / kCoilHalfWaves, k % 2 ? -kCoilHalfWidth : kCoilHalfWidth);
    at(kCoilTo, 0), at(1, 0), gap(s);
  }
}

Plot draw(const View& view, const std::vector<Geometry>& designs, const std::vector<Region>& regions,
          const std::vector<Overlay>& overlays) {
  Plot plot;
  plot.title = view.title;
  plot.x = Axis{axis_name(view.across), Scale::linear, std::nullopt, view.across_reversed};
  plot.y = Axis{axis_name(view.up)};
  plot.equal_aspect = true;
  plot.width = 680;
  plot.plot_height = 420;

  Series areas{"design region", {}, {}, Style{style::region, 1, "", style::region_fill}, Mark::area};
  Series keep_out{"keep-out region", {}, {}, Style{style::exclusion, 1, style::exclusion_dash, style::exclusion_fill},
                  Mark::area};
  for (const auto& region : regions)
    if (shows(view, region.corner)) add_region(region.exclusion ? keep_out : areas, view, region);
  for (Series* s : {&areas, &keep_out})
    if (!s->x.empty()) plot.series.push_back(std::move(*s));

  for (size_t d = 0; d < designs.size(); ++d) {
    const Geometry& g = designs[d];
    const std::string& colour = style::design_colour(d);
    Series wheels{"", {}, {}, Style{colour, 0.8, style::design_dash(d)}};
    for (const auto& [corner, wheel] : g.wheels)
      if (shows(view, corner)) add_wheel(wheels, view, wheel);
    const auto drawn = [&](const std::string& a, const std::string& b) {
      return g.points.contains(a) && g.points.contains(b) && shows(view, corner_of(g, a)) && shows(view, corner_of(g, b));
    };
    Series elements{"", {}, {}, Style{colour, 1.2, style::design_dash(d)}};
    for (const auto& e : g.elements)
      if (drawn(e.from, e.to)) add_element(elements, view, e.kind, g.points.at(e.from), g.points.at(e.to));
    const auto element = [&](const std::string& a, const std::string& b) {
      return std::ranges::any_of(g.elements, [&](const Element& e) {
        return (e.from == a && e.to == b) || (e.from == b && e.to == a);
      });
    };
    Series links{g.label, {}, {}, Style{colour, 1.8, style::design_dash(d)}};
    for (const auto& [a, b] : g.links) {
      if (!drawn(a, b) || element(a, b)) continue;
      add(links, view, g.points.at(a));
      add(links, view, g.points.at(b));
      gap(links);
    }
    Series joints{"", {}, {}, Style{colour, 2.2}, Mark::points};
    for (const auto& [key, p] : g.points)
      if (shows(view, corner_of(g, key))) add(joints, view, p);
    plot.series.push_back(std::move(wheels));
    plot.series.push_back(std::move(links));
    plot.series.push_back(std::move(elements));
    plot.series.push_back(std::move(joints));
  }
  for (const Overlay& o : overlays) {
    Series lines{o.name, {}, {}, o.style};
    for (const OverlayLine& l : o.lines)
      if (shows(view, l.corner)) add(lines, view, l.from), add(lines, view, l.to), gap(lines);
    if (!lines.x.empty()) plot.series.push_back(std::move(lines));
  }
  return plot;
}

}  // namespace

std::vector<Plot> three_views(const std::vector<Geometry>& designs, const std::vector<Region>& regions,
                              const std::vector<Overlay>& overlays) {
  std::vector<Plot> out;
  for (const auto& view : views()) {
    Plot plot = draw(view, designs, regions, overlays);
    if (std::ranges::any_of(plot.series, [](const Series& s) { return !s.x.empty(); })) out.push_back(std::move(plot));
  }
  return out;
}

}  // namespace hardpoint::report
