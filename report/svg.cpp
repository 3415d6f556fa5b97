#include "report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace hardpoint::report {
namespace {

bool usable(double v, Scale scale) { return std::isfinite(v) && (scale == Scale::linear || v > 0); }

// A step of 1, 2 or 5 times a power of ten giving about five intervals over span.
double nice_step(double span) {
  const double raw = span / 5;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  return (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
}

std::string tick_label(double v, double step, Scale scale) {
  if (scale == Scale::log) return fmt::format("{:g}", v);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(v) < step * 1e-6) v = 0;   // no "-0.0"
  return fmt::format("{:.{}f}", v, decimals);
}

// Data extent of the values on one axis; nullopt when there is none.
std::optional<Range> extent(const std::vector<const std::vector<double>*>& columns, Scale scale) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto* values : columns)
    for (double v : *values)
      if (usable(v, scale)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (lo > hi) return std::nullopt;
  return Range{lo, hi};
}

// The limits an axis gets: the caller's, or the data's widened to whole ticks (nice) or by a
// small margin (drawings, whose aspect is fixed afterwards).
Range axis_range(const Axis& axis, std::optional<Range> data, bool nice) {
  if (axis.range) return *axis.range;
  if (axis.scale == Scale::log) {
    Range r = data.value_or(Range{1, 10});
    r = {std::pow(10.0, std::floor(std::log10(r.first))), std::pow(10.0, std::ceil(std::log10(r.second)))};
    if (r.first == r.second) r.second *= 10;
    return r;
  }
  auto [lo, hi] = data.value_or(Range{0, 1});
  if (lo == hi) {
    const double pad = lo == 0 ? 1 : std::fabs(lo) * 0.1;
    lo -= pad, hi += pad;
  }
  if (!nice) {
    const double pad = (hi - lo) * 0.05;
    return {lo - pad, hi + pad};
  }
  const double step = nice_step(hi - lo);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

// Widens one of the ranges so that a data unit has the same pixel length on both axes.
void equalise(Range& x, Range& y, double width, double height) {
  const double per_px = std::max((x.second - x.first) / width, (y.second - y.first) / height);
  auto widen = [](Range& r, double span) {
    const double mid = (r.first + r.second) / 2;
    r = {mid - span / 2, mid + span / 2};
  };
  widen(x, per_px * width);
  widen(y, per_px * height);
}

// Maps data values on one axis to pixels: p0 is where lo lands, p1 where hi lands.
struct Mapping {
  Range range;
  Scale scale;
  double p0, p1;
  double operator()(double v) const {
    const double t = scale == Scale::log
        ? (std::log10(v) - std::log10(range.first)) / (std::log10(range.second) - std::log10(range.first))
        : (v - range.first) / (range.second - range.first);
    return p0 + t * (p1 - p0);
  }
};

Mapping horizontal(const Axis& axis, Range r, double x0, double w) {
  return axis.reversed ? Mapping{r, axis.scale, x0 + w, x0} : Mapping{r, axis.scale, x0, x0 + w};
}
Mapping vertical(const Axis& axis, Range r, double y0, double h) {
  return axis.reversed ? Mapping{r, axis.scale, y0, y0 + h} : Mapping{r, axis.scale, y0 + h, y0};
}

std::string num(double v) { return fmt::format("{:.2f}", v); }

std::string text(double x, double y, std::string_view s, std::string_view attributes = {}) {
  return fmt::format("<text x=\"{}\" y=\"{}\" {}>{}</text>", num(x), num(y), attributes, escape(s));
}

std::string stroke(const Style& s) {
  std::string out = fmt::format("stroke=\"{}\" stroke-width=\"{}\"", s.colour, num(s.width));
  if (!s.dash.empty()) out += fmt::format(" stroke-dasharray=\"{}\"", s.dash);
  return out;
}

std::string series_svg(const Series& s, const Mapping& mx, const Mapping& my, Scale sx, Scale sy) {
  const size_t n = std::min(s.x.size(), s.y.size());
  if (n == 0) return {};
  if (s.mark == Mark::points) {
    std::string out = fmt::format("<g fill=\"{}\">", s.style.colour);
    for (size_t i = 0; i < n; ++i)
      if (usable(s.x[i], sx) && usable(s.y[i], sy))
        out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"/>", num(mx(s.x[i])), num(my(s.y[i])), num(s.style.width));
    return out + "</g>";
  }
  std::string d;
  bool pen_down = false;
  for (size_t i = 0; i < n; ++i) {
    if (!usable(s.x[i], sx) || !usable(s.y[i], sy)) {
      if (pen_down && s.mark == Mark::area) d += "Z";
      pen_down = false;
      continue;
    }
    d += fmt::format("{}{},{} ", pen_down ? "L" : "M", num(mx(s.x[i])), num(my(s.y[i])));
    pen_down = true;
  }
  if (pen_down && s.mark == Mark::area) d += "Z";
  const std::string fill = s.mark == Mark::area && !s.style.fill.empty() ? s.style.fill : "none";
  return fmt::format("<path d=\"{}\" fill=\"{}\" {} stroke-linejoin=\"round\"/>", d, fill, stroke(s.style));
}

struct LegendEntry {
  std::string name;
  Style style;
  Mark mark;
};

// Entries in rows under the plot, wrapping at the SVG width; returns the markup and its height.
std::pair<std::string, double> legend(const std::vector<LegendEntry>& entries, double y, double width) {
  std::string out;
  constexpr double start = 30;
  double x = start, row_y = y;
  for (const auto& e : entries) {
    const double w = 30 + e.name.size() * layout::char_width + 14;
    if (x + w > width && x > start) x = start, row_y += 16;
    switch (e.mark) {
      case Mark::points:
        out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>", num(x + 11), num(row_y - 4),
                           num(std::max(e.style.width, 2.5)), e.style.colour);
        break;
      case Mark::area:
        out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"22\" height=\"10\" fill=\"{}\" {}/>", num(x), num(row_y - 9),
                           e.style.fill.empty() ? "none" : e.style.fill, stroke(e.style));
        break;
      case Mark::line:
        out += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>", num(x), num(row_y - 4), num(x + 22),
                           num(row_y - 4), stroke(e.style));
        break;
    }
    out += text(x + 28, row_y, e.name);
    x += w;
  }
  return {out, entries.empty() ? 0 : row_y - y + 16};
}

std::string svg_open(double width, double height) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"{2}\">",
      num(width), num(height), layout::font_size);
}

std::string title_svg(const std::string& title, double width) {
  return text(width / 2, 18, title, "text-anchor=\"middle\" font-weight=\"bold\" font-size=\"12\"");
}

// Gridlines, tick marks and tick labels of one axis along the frame.
std::string axis_svg(const Axis& axis, Range r, const Mapping& m, char side, double x0, double y0, double w, double h) {
  std::string out;
  const auto positions = ticks(r.first, r.second, axis.scale);
  const double step = positions.size() > 1 ? positions[1] - positions[0] : 1;
  for (double v : positions) {
    const double p = m(v);
    const std::string label = tick_label(v, step, axis.scale);
    if (side == 'b') {
      out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#e4e4e4\"/>", num(p), num(y0), num(y0 + h));
      out += text(p, y0 + h + 15, label, "text-anchor=\"middle\"");
    } else if (side == 'l') {
      out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#e4e4e4\"/>", num(x0), num(p), num(x0 + w));
      out += text(x0 - 5, p + 4, label, "text-anchor=\"end\"");
    } else {
      out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#444\"/>", num(x0 + w), num(p), num(x0 + w + 4));
      out += text(x0 + w + 7, p + 4, label, "text-anchor=\"start\"");
    }
  }
  return out;
}

}  // namespace

std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<double> ticks(double lo, double hi, Scale scale) {
  if (lo > hi) std::swap(lo, hi);
  std::vector<double> out;
  if (scale == Scale::log) {
    const int first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int last = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool few = last - first <= 2;
    const int stride = std::max(1, (last - first + 7) / 8);   // at most about eight labels
    for (int k = first; k <= last; k += stride)
      for (double m : few ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, k);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
      }
    return out;
  }
  const double step = nice_step(hi - lo);
  // Counted from the first: past |lo| / step = 2^53 (a pitch centre 1e17 mm away moving by
  // 50 mm) ++k no longer moves k, and that loop grew the vector until memory ran out. A span
  // has at most 9 ticks (nice_step), so 32 bounds only such an axis, whose labels are all alike.
  const double first = std::ceil(lo / step - 1e-9);
  for (int i = 0; i < 32 && (first + i) * step <= hi + step * 1e-9; ++i) out.push_back((first + i) * step);
  return out;
}

std::string render(const Plot& plot) {
  const double x0 = layout::left, y0 = layout::top;
  const double w = plot.width - x0 - (plot.y2 ? layout::right_with_y2 : layout::right);
  double h = plot.plot_height;

  auto columns = [&](bool x, bool right) {
    std::vector<const std::vector<double>*> out;
    for (const auto& s : plot.series)
      if (x || s.right_axis == right) out.push_back(x ? &s.x : &s.y);
    return out;
  };
  const bool nice = !plot.equal_aspect;
  Range rx = axis_range(plot.x, extent(columns(true, false), plot.x.scale), nice);
  Range ry = axis_range(plot.y, extent(columns(false, false), plot.y.scale), nice);
  if (plot.equal_aspect) {
    h = std::clamp(w * (ry.second - ry.first) / (rx.second - rx.first), 120.0, plot.plot_height);
    equalise(rx, ry, w, h);
  }
  const Mapping mx = horizontal(plot.x, rx, x0, w), my = vertical(plot.y, ry, y0, h);

  std::string body = title_svg(plot.title, plot.width);
  body += axis_svg(plot.x, rx, mx, 'b', x0, y0, w, h);
  body += axis_svg(plot.y, ry, my, 'l', x0, y0, w, h);
  body += text(x0 + w / 2, y0 + h + 34, plot.x.label, "text-anchor=\"middle\"");
  body += text(0, 0, plot.y.label,
               fmt::format("text-anchor=\"middle\" transform=\"translate(14 {}) rotate(-90)\"", num(y0 + h / 2)));
  std::optional<Mapping> my2;
  if (plot.y2) {
    const Range r2 = axis_range(*plot.y2, extent(columns(false, true), plot.y2->scale), true);
    my2 = vertical(*plot.y2, r2, y0, h);
    body += axis_svg(*plot.y2, r2, *my2, 'r', x0, y0, w, h);
    body += text(0, 0, plot.y2->label,
                 fmt::format("text-anchor=\"middle\" transform=\"translate({} {}) rotate(90)\"", num(plot.width - 10),
                             num(y0 + h / 2)));
  }
  // The series are drawn in a nested viewport with the same coordinates, which clips them to the frame.
  body += fmt::format("<svg x=\"{0}\" y=\"{1}\" width=\"{2}\" height=\"{3}\" viewBox=\"{0} {1} {2} {3}\">", num(x0),
                      num(y0), num(w), num(h));
  std::vector<LegendEntry> entries;
  for (const auto& s : plot.series) {
    const bool right = s.right_axis && my2;
    body += series_svg(s, mx, right ? *my2 : my, plot.x.scale, right ? plot.y2->scale : plot.y.scale);
    if (!s.name.empty()) entries.push_back({s.name, s.style, s.mark});
  }
  body += "</svg>";
  body += fmt::format("<rect class=\"frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>",
                      num(x0), num(y0), num(w), num(h));
  const auto [legend_svg, legend_height] = legend(entries, y0 + h + layout::bottom + 10, plot.width);
  const double height = y0 + h + layout::bottom + legend_height + 4;
  return svg_open(plot.width, height) + body + legend_svg + "</svg>";
}

std::string render(const BarChart& chart) {
  size_t longest = 0;
  for (const auto& c : chart.categories) longest = std::max(longest, c.size());
  const double x0 = 16 + std::min<size_t>(longest, 48) * layout::char_width, y0 = layout::top;
  const double w = chart.width - x0 - 60;   // room right of the longest bar for its value
  const double bar = 9, group = chart.bars.size() * bar + 8;
  const double h = chart.categories.size() * group;

  std::vector<const std::vector<double>*> values;
  for (const auto& b : chart.bars) values.push_back(&b.values);
  auto data = extent(values, Scale::linear);
  if (data) data->first = std::min(data->first, 0.0);
  const Axis axis{chart.value_label};
  const Range r = axis_range(axis, data, true);
  const Mapping m = horizontal(axis, r, x0, w);

  std::string body = title_svg(chart.title, chart.width);
  body += axis_svg(axis, r, m, 'b', x0, y0, w, h);
  body += text(x0 + w / 2, y0 + h + 34, chart.value_label, "text-anchor=\"middle\"");
  std::vector<LegendEntry> entries;
  for (size_t c = 0; c < chart.categories.size(); ++c) {
    const double gy = y0 + c * group + 4;
    body += text(x0 - 6, gy + chart.bars.size() * bar / 2 + 4, chart.categories[c], "text-anchor=\"end\"");
    for (size_t b = 0; b < chart.bars.size(); ++b) {
      if (c >= chart.bars[b].values.size()) continue;
      const double v = chart.bars[b].values[c], a = m(std::min(v, 0.0)), e = m(std::max(v, 0.0));
      body += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>", num(a), num(gy + b * bar),
                          num(e - a), num(bar - 1), chart.bars[b].colour);
      body += text(e + 4, gy + b * bar + 8, fmt::format("{:.3g}", v), "font-size=\"9\"");
    }
  }
  for (const auto& b : chart.bars) entries.push_back({b.name, Style{b.colour, 1, "", b.colour}, Mark::area});
  body += fmt::format("<rect class=\"frame\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>",
                      num(x0), num(y0), num(w), num(h));
  const auto [legend_svg, legend_height] = legend(entries, y0 + h + layout::bottom + 10, chart.width);
  return svg_open(chart.width, y0 + h + layout::bottom + legend_height + 4) + body + legend_svg + "</svg>";
}

}  // namespace hardpoint::report
