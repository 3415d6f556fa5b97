#include "report/view3d.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "report/style.hpp"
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

// The script: reads the sweeps from #hp3d-data and draws design i in colours[i]. The camera
// looks at the scene's centre from azimuth `yaw` and elevation `elev` (deg), orthographic;
// window.hardpointView exposes the step and the points drawn (world and canvas coordinates).
constexpr std::string_view kScript = R"JS(
(function () {
  const root = document.getElementById('hp3d');
  const sweeps = JSON.parse(document.getElementById('hp3d-data').textContent);
  const colours = JSON.parse(root.dataset.colours);
  const canvas = root.querySelector('canvas'), ctx = canvas.getContext('2d');
  const slider = root.querySelector('input[type=range]'), value = root.querySelector('.hp3d-value');
  const play = root.querySelector('.hp3d-play'), select = root.querySelector('select');
  const views = {front: [0, 0], side: [90, 0], top: [-90, 90], iso: [35, 25]};
  const rad = Math.PI / 180;
  let sweep = 0, step = 0, yaw = 35, elev = 25, zoom = 1, timer = null, drag = null, drawn = [];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const mul = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = a => mul(a, 1 / Math.hypot(a[0], a[1], a[2]));
  const at = (xyz, i) => xyz.slice(3 * i, 3 * i + 3);
  // An orthonormal frame of a wheel carrier: its centre and two more of its points.
  function frame(xyz, w) {
    const c = at(xyz, w.centre), e1 = unit(sub(at(xyz, w.carrier[0]), c));
    const e3 = unit(cross(e1, sub(at(xyz, w.carrier[1]), c)));
    return [e1, cross(e3, e1), e3];
  }
  // The spin axis at a step: the static axis turned with the carrier.
  function axis(d, xyz, w) {
    const f0 = frame(d.rest, w), f = frame(xyz, w);
    return f.reduce((s, e, i) => add(s, mul(e, dot(w.axis, f0[i]))), [0, 0, 0]);
  }
  // The design's step with the input of design 0's step k (designs may have stopped early).
  function row(d, k) {
    const v = sweeps[sweep].designs[0].input[k];
    return d.input.findIndex(u => Math.abs(u - v) <= 1e-9 * (1 + Math.abs(v)));
  }
  function extent() {
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (const d of sweeps[sweep].designs)
      for (const xyz of d.xyz)
        for (let i = 0; i < xyz.length; ++i) lo[i % 3] = Math.min(lo[i % 3], xyz[i]), hi[i % 3] = Math.max(hi[i % 3], xyz[i]);
    return {centre: mul(add(lo, hi), 0.5), radius: Math.max(1, 0.5 * Math.hypot(...sub(hi, lo)))};
  }
  let box = extent();
  function draw() {
    const s = sweeps[sweep], w = canvas.width, h = canvas.height;
    const e = [Math.cos(elev * rad) * Math.cos(yaw * rad), Math.cos(elev * rad) * Math.sin(yaw * rad), Math.sin(elev * rad)];
    const right = [-Math.sin(yaw * rad), Math.cos(yaw * rad), 0], up = cross(e, right);
    const px = Math.min(w, h) / (1.6 * box.radius) * zoom;
    const project = p => { const q = sub(p, box.centre); return [w / 2 + px * dot(q, right), h / 2 - px * dot(q, up)]; };
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, w, h);
    drawn = [];
    s.designs.forEach((d, i) => {
      const k = row(d, step);
      if (k < 0) return;
      const xyz = d.xyz[k];
      ctx.strokeStyle = ctx.fillStyle = colours[i % colours.length];
      ctx.lineWidth = 1;
      for (const wh of d.wheels) {
        const c = at(xyz, wh.centre), a = axis(d, xyz, wh);
        const u = unit(cross(a, Math.abs(a[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0])), t = cross(a, u), r = wh.diameter / 2;
        for (const side of [-0.5, 0.5]) {
          const o = add(c, mul(a, side * wh.width));
          ctx.beginPath();
          for (let j = 0; j <= 48; ++j) {
            const p = project(add(o, add(mul(u, r * Math.cos(j * Math.PI / 24)), mul(t, r * Math.sin(j * Math.PI / 24)))));
            j ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]);
          }
          ctx.globalAlpha = 0.08;
          ctx.fill();
          ctx.globalAlpha = 0.6;
          ctx.stroke();
          ctx.globalAlpha = 1;
        }
      }
      ctx.lineWidth = 2;
      ctx.beginPath();
      for (const [a, b] of d.segments) {
        const p = project(at(xyz, a)), q = project(at(xyz, b));
        ctx.moveTo(p[0], p[1]);
        ctx.lineTo(q[0], q[1]);
      }
      ctx.stroke();
      d.points.forEach((key, j) => {
        const world = at(xyz, j), screen = project(world);
        ctx.fillRect(screen[0] - 2, screen[1] - 2, 4, 4);
        drawn.push({design: i, key, world, screen});
      });
    });
    // The axes, bottom left: X red, Y green, Z blue.
    [[1, 0, 0, '#c0392b', 'X'], [0, 1, 0, '#27ae60', 'Y'], [0, 0, 1, '#2c6fbb', 'Z']].forEach(([x, y, z, c, n]) => {
      const d = [x, y, z], p = [40 + 28 * dot(d, right), h - 40 - 28 * dot(d, up)];
      ctx.strokeStyle = ctx.fillStyle = c;
      ctx.beginPath();
      ctx.moveTo(40, h - 40);
      ctx.lineTo(p[0], p[1]);
      ctx.stroke();
      ctx.fillText(n, p[0] + 3, p[1] - 3);
    });
    const v = s.designs[0].input[step];
    value.textContent = s.input + ' = ' + (Math.abs(v) < 5e-10 ? 0 : +v.toPrecision(6));
    slider.value = step;
  }
  function reset() {
    const input = sweeps[sweep].designs[0].input;
    slider.max = input.length - 1;
    step = input.reduce((best, v, k) => Math.abs(v) < Math.abs(input[best]) ? k : best, 0);
    box = extent();
  }
  canvas.addEventListener('pointerdown', ev => { drag = [ev.clientX, ev.clientY]; canvas.setPointerCapture(ev.pointerId); });
  canvas.addEventListener('pointermove', ev => {
    if (!drag) return;
    yaw -= 0.5 * (ev.clientX - drag[0]);
    elev = Math.max(-90, Math.min(90, elev + 0.5 * (ev.clientY - drag[1])));
    drag = [ev.clientX, ev.clientY];
    draw();
  });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('wheel', ev => { ev.preventDefault(); zoom *= Math.exp(-0.001 * ev.deltaY); draw(); }, {passive: false});
  root.querySelectorAll('button[data-view]').forEach(b => b.addEventListener('click', () => {
    [yaw, elev] = views[b.dataset.view];
    zoom = 1;
    draw();
  }));
  slider.addEventListener('input', () => { step = +slider.value; draw(); });
  play.addEventListener('click', () => {
    if (timer) { clearInterval(timer); timer = null; play.textContent = 'play'; return; }
    timer = setInterval(() => { step = (step + 1) % sweeps[sweep].designs[0].input.length; draw(); }, 150);
    play.textContent = 'pause';
  });
  if (select) select.addEventListener('change', () => { sweep = +select.value; reset(); draw(); });
  window.hardpointView = {
    steps: () => sweeps[sweep].designs[0].input.length,
    step: () => step,
    setStep: k => { step = k; draw(); },
    setView: name => { [yaw, elev] = views[name]; zoom = 1; draw(); },
    drawn: () => drawn,
  };
  reset();
  draw();
})();
)JS";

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
  return {{"label", a.label}, {"points", a.points}, {"segments", a.segments}, {"wheels", wheels},
          {"input", a.input}, {"rest", rest}, {"xyz", xyz}};
}

}  // namespace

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
  for (const auto& [corner, w] : g.wheels) {
    const auto centre = index.find("TIRE_WheelCentre_" + corner);
    if (centre == index.end()) continue;
    const Vec3& c = g.points.at(centre->first);
    // The two upright points that span the largest triangle with the centre turn the axis best.
    std::vector<std::string> carrier;
    for (const auto& [key, i] : index)
      if (key.starts_with("UPRI_") && key.ends_with("_" + corner)) carrier.push_back(key);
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

std::string view3d_html(const std::vector<SweepScene>& sweeps) {
  json data = json::array();
  std::vector<std::string> legend;
  for (const auto& s : sweeps) {
    if (s.designs.empty() || s.designs[0].input.empty()) throw std::invalid_argument("the 3-D view needs a design with steps");
    json designs = json::array();
    for (const auto& d : s.designs) designs.push_back(to_json(d));
    data.push_back({{"input", s.input}, {"designs", designs}});
  }
  for (std::size_t d = 0; d < sweeps[0].designs.size(); ++d)
    legend.push_back(fmt::format("<span style=\"color:{}\">&#9632; {}</span>", style::design_colour(d),
                                 escape(sweeps[0].designs[d].label)));
  std::string options;
  for (std::size_t i = 0; i < sweeps.size(); ++i)
    options += fmt::format("<option value=\"{}\">{}</option>", i, escape(sweeps[i].input));
  std::string text = data.dump();
  for (std::size_t p = 0; (p = text.find("</", p)) != std::string::npos;) text.replace(p, 2, "<\\/");
  return fmt::format(
      "<div class=\"hp3d\" id=\"hp3d\" data-colours='[\"{}\",\"{}\"]'>\n"
      "<div style=\"display:flex;flex-wrap:wrap;gap:6px;align-items:center;font-size:13px;margin:4px 0\">{}"
      "<button data-view=\"front\">front</button><button data-view=\"side\">side</button>"
      "<button data-view=\"top\">top</button><button data-view=\"iso\">isometric</button>"
      "<button class=\"hp3d-play\">play</button><input type=\"range\" min=\"0\" max=\"0\" step=\"1\" value=\"0\" "
      "style=\"width:280px\"><span class=\"hp3d-value\"></span></div>\n"
      "<canvas width=\"900\" height=\"560\" style=\"max-width:100%;border:1px solid #d0d0d0;touch-action:none;cursor:grab\">"
      "</canvas>\n<p class=\"note\">{} &nbsp; Drag to rotate, wheel to zoom. ISO 8855 axes (X red, Y green, Z blue), mm, "
      "ground at z = 0.</p>\n</div>\n<script type=\"application/json\" id=\"hp3d-data\">{}</script>\n<script>{}</script>\n",
      style::design_colour(0), style::design_colour(1),
      sweeps.size() > 1 ? "<select>" + options + "</select>" : std::string(), fmt::join(legend, " "), text, kScript);
}

}  // namespace hardpoint::report
