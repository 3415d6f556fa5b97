#include "kinematics/packaging.hpp"

#include "kinematics/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace hardpoint {

double segment_distance(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  // The closest points a0 + s (a1 - a0) and b0 + t (b1 - b0), s and t in [0, 1]: the
  // unconstrained minimum of the squared distance, clamped to one segment and the other's
  // parameter then solved again (Ericson, Real-Time Collision Detection, 5.1.9).
  const Vec3 u = a1 - a0, v = b1 - b0, w = a0 - b0;
  const double uu = u.squaredNorm(), vv = v.squaredNorm(), uv = u.dot(v), uw = u.dot(w), vw = v.dot(w);
  const auto clamp = [](double x) { return std::clamp(x, 0.0, 1.0); };
  double s = 0, t = 0;
  if (uu == 0 && vv == 0) return w.norm();
  if (uu == 0) {
    t = clamp(vw / vv);
  } else if (vv == 0) {
    s = clamp(-uw / uu);
  } else {
    const double denominator = uu * vv - uv * uv;  // 0 for parallel segments: any s, take 0
    s = denominator > 1e-12 * uu * vv ? clamp((uv * vw - uw * vv) / denominator) : 0.0;
    t = (uv * s + vw) / vv;
    if (t < 0) t = 0, s = clamp(-uw / uu);
    else if (t > 1) t = 1, s = clamp((uv - uw) / uu);
  }
  return (w + s * u - t * v).norm();
}

double rim_excess(const Rim& rim, double clearance, const Vec3& p0, const Vec3& p1) {
  const Vec3 d0 = p0 - rim.centre, d1 = p1 - rim.centre;
  const double a0 = d0.dot(rim.axis), a1 = d1.dot(rim.axis), edge = rim.inner - clearance;
  double excess = std::max(a0, a1) - (rim.face - clearance);
  if (a0 < edge && a1 < edge) return excess;  // inboard of the rim altogether
  // The part of the segment axially inside the rim, t in [lo, hi]; the distance from the axis
  // is convex along a segment, so its largest value there is at lo or hi.
  double lo = 0, hi = 1;
  if (a0 < edge) lo = (edge - a0) / (a1 - a0);
  else if (a1 < edge) hi = (edge - a0) / (a1 - a0);
  const auto radius = [&](double t) {
    const Vec3 d = d0 + t * (d1 - d0);
    return (d - d.dot(rim.axis) * rim.axis).norm();
  };
  return std::max({excess, radius(lo) - (rim.radius - clearance), radius(hi) - (rim.radius - clearance)});
}

namespace {

constexpr std::array<char, 3> kXyz{'x', 'y', 'z'};

std::string column(const AxleLayout& l, Point p, Corner c, int k) {
  return fmt::format("{}_{}_{}", l.name(p), corner_name(c), kXyz[k]);
}

// The orthonormal frame of three points (columns: along a-b, then b-c's part normal to it, then
// their cross product).
Eigen::Matrix3d frame(const Vec3& a, const Vec3& b, const Vec3& c) {
  Eigen::Matrix3d f;
  f.col(0) = (b - a).normalized();
  f.col(1) = ((c - a) - (c - a).dot(f.col(0)) * f.col(0)).normalized();
  f.col(2) = f.col(0).cross(f.col(1));
  return f;
}

std::string link_name(const AxleLayout& l, Point a, Point b) { return fmt::format("{}-{}", l.name(a), l.name(b)); }

}  // namespace

Packaging::Packaging(const Model& model) : spec_(model.spec.packaging) {
  if (!spec_.present) return;
  for (Corner c : kCorners) {
    if (!model.has(axle_of(c))) continue;
    const CornerModel& m = model.corner(c);
    CornerChecks k{c, {}, {}, {}, {}, columns_.size() / 3};
    for (const TypePoint& t : m.layout.points)
      if (t.body == kUpright) k.upright.push_back(t.point);
    // Three upright points off one line span the frame that carries the wheel.
    for (std::size_t i = 0; i < k.upright.size() && k.read.empty(); ++i)
      for (std::size_t j = i + 1; j < k.upright.size() && k.read.empty(); ++j)
        for (std::size_t l = j + 1; l < k.upright.size() && k.read.empty(); ++l) {
          const Vec3 &a = m[k.upright[i]], &b = m[k.upright[j]], &d = m[k.upright[l]];
          if ((b - a).cross(d - a).norm() > 1e-3 * (b - a).norm() * (d - a).norm())
            k.read = {k.upright[i], k.upright[j], k.upright[l]};
        }
    if (k.read.empty()) continue;  // no upright that build_model accepts
    for (const auto& [a, b] : m.layout.links)
      if (m.layout.body(a) != m.layout.body(b)) k.links.push_back({a, b});
    for (std::size_t i = 0; i < k.links.size(); ++i)
      for (std::size_t j = i + 1; j < k.links.size(); ++j) {
        const Link &p = k.links[i], &q = k.links[j];
        if (p.a != q.a && p.a != q.b && p.b != q.a && p.b != q.b) k.pairs.emplace_back(i, j);
      }
    for (const Link& l : k.links)
      for (Point p : {l.a, l.b})
        if (std::find(k.read.begin(), k.read.end(), p) == k.read.end()) k.read.push_back(p);
    for (Point p : k.read)
      for (int x = 0; x < 3; ++x) columns_.push_back(column(m.layout, p, c, x));
    corners_.push_back(std::move(k));
  }
}

std::vector<std::size_t> Packaging::locate(const ChannelLayout& layout) const {
  std::vector<std::size_t> at;
  for (const std::string& name : columns_) {
    const auto i = layout.find(name);
    if (!i) throw std::invalid_argument(fmt::format("packaging: the sweep has no column {}", name));
    at.push_back(*i);
  }
  return at;
}

template <class F>
void Packaging::each(const Model& model, const SweepResult& r, std::span<const std::size_t> at, F&& f) const {
  std::array<Vec3, kPointCount> position;
  for (const CornerChecks& k : corners_) {
    const CornerModel& m = model.corner(k.corner);
    const WheelSpec& wheel = model.spec.axle(axle_of(k.corner)).wheel(side_of(k.corner));
    const Rim rim{m.wheel_centre, m.spin_axis, m.rim_diameter / 2, -wheel.rim_width / 2, wheel.rim_offset};
    for (std::size_t i = 0; i < k.upright.size(); ++i)  // carried with the wheel: the same at every step
      f(0, k, i, rim_excess(rim, spec_.rim_clearance, m[k.upright[i]], m[k.upright[i]]), std::optional<std::size_t>());
    // A corner that mirrors its axle's other one passes through the mirror images of its
    // positions, so its checks would repeat the other's.
    if (side_of(k.corner) == Side::Right && r.mirrored[int(axle_of(k.corner))]) continue;
    const Eigen::Matrix3d back = frame(m[k.read[0]], m[k.read[1]], m[k.read[2]]).transpose();
    for (std::size_t row = 0; row < r.rows; ++row) {
      for (std::size_t i = 0; i < k.read.size(); ++i) {
        const std::size_t* c = &at[3 * (k.first_column + i)];
        position[std::size_t(k.read[i])] = {r.at(row, c[0]), r.at(row, c[1]), r.at(row, c[2])};
      }
      const auto& p = [&](Point q) -> const Vec3& { return position[std::size_t(q)]; };
      // The rim moves with the upright: its static pose turned by the upright's rotation.
      const Eigen::Matrix3d turn = frame(p(k.read[0]), p(k.read[1]), p(k.read[2])) * back;
      const Rim moved{p(k.read[0]) + turn * (rim.centre - m[k.read[0]]), turn * rim.axis, rim.radius, rim.inner,
                      rim.face};
      for (std::size_t i = 0; i < k.links.size(); ++i)
        f(1, k, i, rim_excess(moved, spec_.rim_clearance, p(k.links[i].a), p(k.links[i].b)), std::optional(row));
      if (!checks_links()) continue;
      for (std::size_t i = 0; i < k.pairs.size(); ++i) {
        const Link &a = k.links[k.pairs[i].first], &b = k.links[k.pairs[i].second];
        f(2, k, i, spec_.link_distance - segment_distance(p(a.a), p(a.b), p(b.a), p(b.b)), std::optional(row));
      }
    }
  }
}

Packaging::Excess Packaging::excess(const Model& model, const SweepResult& r, std::span<const std::size_t> at) const {
  Excess e;
  each(model, r, at, [&](int kind, const CornerChecks&, std::size_t, double excess, std::optional<std::size_t>) {
    double& worst = kind == 2 ? e.links : e.rim;
    worst = std::max(worst, excess);
  });
  return e;
}

std::vector<PackagingViolation> Packaging::violations(const Model& model, const SweepResult& r) const {
  std::vector<PackagingViolation> out;
  std::vector<std::tuple<Corner, int, std::size_t>> keys;  // of out's entries: the worst step of each part or pair
  each(model, r, locate(r.layout), [&](int kind, const CornerChecks& k, std::size_t i, double excess,
                                       std::optional<std::size_t> step) {
    if (!(excess > 0)) return;
    const auto key = std::tuple{k.corner, kind, i};
    if (const auto it = std::find(keys.begin(), keys.end(), key); it != keys.end()) {
      PackagingViolation& v = out[std::size_t(it - keys.begin())];
      if (excess > v.by) v.by = excess, v.step = step;
      return;
    }
    keys.push_back(key);
    const AxleLayout& l = model.corner(k.corner).layout;
    std::string parts;
    if (kind == 0) {
      parts = fmt::format("{} and the rim", l.name(k.upright[i]));
    } else if (kind == 1) {
      parts = fmt::format("{} and the rim", link_name(l, k.links[i].a, k.links[i].b));
    } else {
      const Link &a = k.links[k.pairs[i].first], &b = k.links[k.pairs[i].second];
      parts = fmt::format("{} and {}", link_name(l, a.a, a.b), link_name(l, b.a, b.b));
    }
    out.push_back({k.corner, parts, step, excess});
  });
  return out;
}

}  // namespace hardpoint
