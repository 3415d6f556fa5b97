#include "report/view3d.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "report/assets.hpp"
#include "report/svg.hpp"   // escape

namespace hardpoint::report {
namespace {

using json = nlohmann::json;

// Positions to 0.001 mm: far below what a drawing shows, and it keeps the page small.
double rounded(double v) { return std::round(v * 1000) / 1000; }

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

json to_json(const Animation& a) {
  json wheels = json::array();
  for (const auto& w : a.wheels)
    wheels.push_back({{"centre", w.centre}, {"carrier", w.carrier}, {"axis", w.axis}, {"diameter", w.diameter},
                      {"width", w.width}});
  json xyz = json::array();
  for (const auto& step : a.xyz) {
    json row = json::array();
    for (double v : step) row.push_back(rounded(v));
    xyz.push_back(std::move(row));
  }
  json rest = json::array();
  for (double v : a.rest) rest.push_back(rounded(v));
  json elements = json::array();
  for (const auto& e : a.elements) elements.push_back({{"kind", e.kind}, {"from", e.from}, {"to", e.to}});
  return {{"label", a.label}, {"points", a.points}, {"segments", a.segments}, {"elements", elements},
          {"wheels", wheels}, {"input", a.input}, {"rest", rest}, {"xyz", xyz}};
}

Animation animation(const Geometry& g, const ChannelTable& sweep) {
  Animation a;
  a.label = g.label;
  // Position columns by their point's key.
  std::map<std::string, std::array<int, 3>> columns;
  for (std::size_t c = 1; c < sweep.columns.size(); ++c) {
    const Column& col = sweep.columns[c];
    if (col.kind != Column::Kind::Position) continue;
    columns.try_emplace(position_key(col), std::array<int, 3>{-1, -1, -1}).first->second[std::size_t(col.xyz)] = int(c);
  }
  bool moving = false;
  for (const auto& [key, p] : g.points) {
    const auto it = columns.find(key);
    moving = moving || (it != columns.end() && std::ranges::none_of(it->second, [](int c) { return c < 0; }));
  }
  std::map<std::string, int> index;
  for (const auto& [key, p] : g.points) {
    const auto it = columns.find(key);
    if (moving && (it == columns.end() || std::ranges::any_of(it->second, [](int c) { return c < 0; }))) continue;
    index[key] = int(a.points.size());
    a.points.push_back(key);
    a.rest.insert(a.rest.end(), p.begin(), p.end());
  }
  for (const auto& [from, to] : g.links)
    if (index.count(from) && index.count(to)) a.segments.push_back({index[from], index[to]});
  for (const auto& e : g.elements)
    if (index.count(e.from) && index.count(e.to))
      a.elements.push_back({std::string(io::kElementKinds[std::size_t(e.kind)]), index[e.from], index[e.to]});
  for (const auto& [corner, w] : g.wheels) {
    const auto centre = index.find("TIRE_WheelCentre_" + corner);
    if (centre == index.end()) continue;
    const Vec3& c = g.points.at(centre->first);
    // The two upright points that span the largest triangle with the centre turn the axis best.
    std::vector<std::string> carrier;
    for (const auto& [key, i] : index)
      if (std::ranges::find(w.carrier, key) != w.carrier.end()) carrier.push_back(key);
    double best = 0;
    std::array<int, 2> pair{-1, -1};
    for (std::size_t i = 0; i < carrier.size(); ++i)
      for (std::size_t j = i + 1; j < carrier.size(); ++j) {
        const double area = norm(cross(minus(g.points.at(carrier[i]), c), minus(g.points.at(carrier[j]), c)));
        if (area > best) best = area, pair = {index[carrier[i]], index[carrier[j]]};
      }
    if (pair[0] >= 0) a.wheels.push_back({centre->second, pair, w.axis, w.diameter, w.width});
  }
  if (!moving) {
    a.input = {0};
    a.xyz = {a.rest};
    return a;
  }
  for (const auto& row : sweep.rows) {
    a.input.push_back(row.at(0));
    std::vector<double> xyz;
    for (const auto& key : a.points)
      for (int c : columns.at(key)) xyz.push_back(row.at(std::size_t(c)));
    a.xyz.push_back(std::move(xyz));
  }
  return a;
}

namespace {

// An inline script may not contain "</script" (nor "<!--"): written "<\/" inside the JSON.
std::string inline_json(const json& data) {
  std::string text = data.dump();
  for (std::size_t p = 0; (p = text.find("</", p)) != std::string::npos;) text.replace(p, 2, "<\\/");
  for (std::size_t p = 0; (p = text.find("<!", p)) != std::string::npos;) text.replace(p, 2, "\\u003c!");
  return text;
}

}  // namespace

std::string view3d_html(const std::vector<SweepScene>& sweeps) {
  json data = json::array();
  for (const auto& s : sweeps) {
    if (s.designs.empty() || s.designs[0].input.empty()) throw std::invalid_argument("the 3-D view needs a design with steps");
    json designs = json::array();
    for (const auto& d : s.designs) designs.push_back(to_json(d));
    data.push_back({{"input", s.input}, {"designs", designs}});
  }
  std::string options;
  for (std::size_t i = 0; i < sweeps.size(); ++i)
    options += fmt::format("<option value=\"{}\">{}</option>", i, escape(sweeps[i].input));
  return fmt::format(
      "<div class=\"hp3d\" id=\"hp3d\">\n"
      "<div style=\"display:flex;flex-wrap:wrap;gap:6px;align-items:center;font-size:13px;margin:4px 0\">{}"
      "<button data-view=\"front\">front</button><button data-view=\"side\">side</button>"
      "<button data-view=\"top\">top</button><button data-view=\"iso\">isometric</button>"
      "<button class=\"hp3d-play\">play</button><input type=\"range\" min=\"0\" max=\"0\" step=\"1\" value=\"0\" "
      "style=\"width:280px\"><span class=\"hp3d-value\"></span></div>\n"
      "<div class=\"hp3d-stage\" style=\"width:900px;max-width:100%;height:560px;border:1px solid #d0d0d0\"></div>\n"
      "<div class=\"hp3d-legend\" style=\"font-size:12px;margin:4px 0\"></div>\n"
      "<p class=\"note\">Left drag orbits, right drag pans, the wheel zooms at the cursor; a point's name shows on "
      "hover. ISO 8855 axes (X red, Y green, Z blue), mm, ground grid at z = 0 (100 mm squares).</p>\n</div>\n"
      "<script type=\"application/json\" id=\"hp3d-data\">{}</script>\n<script>{}</script>\n<script>{}</script>\n"
      "<script>window.hardpointView = hardpointView3d(document.getElementById('hp3d'), "
      "JSON.parse(document.getElementById('hp3d-data').textContent));</script>\n",
      sweeps.size() > 1 ? "<select class=\"hp3d-sweep\">" + options + "</select>" : std::string(), inline_json(data),
      asset("three.min.js"), asset("view3d.js"));
}

}  // namespace hardpoint::report
