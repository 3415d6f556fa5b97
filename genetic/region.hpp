#pragma once
// Genes, loci and the design-space regions of thesis section 3.6.2 (box and sphere) and its
// future work: cylinders, ellipsoids and exclusions (keep-out solids a gene must stay outside).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "genetic/random.hpp"

namespace genetic {

// One design variable: a point of dimension D (D = 1 for a plain real variable).
template <std::size_t D>
using Gene = std::array<double, D>;

// Hard: a gene leaving the region is returned to its nearest point. Soft: the region only
// seeds the initial population.
enum class Boundary { hard, soft };

// A point on a surface, computed in floating point, may land a few ulps on either side of it:
// "inside an exclusion" means deeper than this, relative to the solid's coordinate magnitude.
inline constexpr double surface_tolerance = 1e-9;

// One convex solid: a box, a sphere, a finite cylinder of any orientation or an axis-aligned
// ellipsoid.
template <std::size_t D>
class Shape {
 public:
  enum class Kind { box, sphere, cylinder, ellipsoid };

  // The region between two diagonal corners, in any order (the thesis prints some reversed).
  static Shape box(const Gene<D>& a, const Gene<D>& b) {
    Shape s(Kind::box);
    for (std::size_t c = 0; c < D; ++c) {
      finite(a[c], "box: corner coordinate", c);
      finite(b[c], "box: corner coordinate", c);
      s.lower_[c] = std::min(a[c], b[c]);
      s.upper_[c] = std::max(a[c], b[c]);
    }
    s.centre_ = midpoint(s.lower_, s.upper_);
    return s.with_scale();
  }

  static Shape sphere(const Gene<D>& centre, double radius) {
    if (!(std::isfinite(radius) && radius >= 0.0))
      throw std::invalid_argument("genetic::Region::sphere: radius must be finite and >= 0, got " +
                                  std::to_string(radius));
    Shape s(Kind::sphere);
    s.centre_ = centre;
    s.radius_ = radius;
    for (std::size_t c = 0; c < D; ++c) {
      finite(centre[c], "sphere: centre coordinate", c);
      s.lower_[c] = centre[c] - radius;
      s.upper_[c] = centre[c] + radius;
    }
    return s.with_scale();
  }

  // The solid cylinder of `radius` around the segment from end a to end b (flat caps at both).
  static Shape cylinder(const Gene<D>& a, const Gene<D>& b, double radius) requires(D >= 2) {
    if (!(std::isfinite(radius) && radius > 0.0))
      throw std::invalid_argument("genetic::Region::cylinder: radius must be finite and > 0, got " +
                                  std::to_string(radius));
    Shape s(Kind::cylinder);
    s.ends_ = {a, b};
    s.radius_ = radius;
    for (std::size_t c = 0; c < D; ++c) {
      finite(a[c], "cylinder: axis end coordinate", c);
      finite(b[c], "cylinder: axis end coordinate", c);
      s.axis_[c] = b[c] - a[c];
    }
    s.length_ = norm(s.axis_);
    if (!(s.length_ > 0.0 && std::isfinite(s.length_)))
      throw std::invalid_argument("genetic::Region::cylinder: the axis end points must differ");
    for (auto& x : s.axis_) x /= s.length_;
    s.centre_ = midpoint(a, b);
    // The cap discs reach radius * sin(angle between axis and coordinate) beyond the ends.
    for (std::size_t c = 0; c < D; ++c) {
      const double reach = radius * std::sqrt(std::max(0.0, 1.0 - s.axis_[c] * s.axis_[c]));
      s.lower_[c] = std::min(a[c], b[c]) - reach;
      s.upper_[c] = std::max(a[c], b[c]) + reach;
    }
    return s.with_scale();
  }

  // Axis-aligned: semi-axis c along coordinate c.
  static Shape ellipsoid(const Gene<D>& centre, const Gene<D>& semi_axes) {
    Shape s(Kind::ellipsoid);
    s.centre_ = centre;
    s.semi_axes_ = semi_axes;
    for (std::size_t c = 0; c < D; ++c) {
      finite(centre[c], "ellipsoid: centre coordinate", c);
      if (!(std::isfinite(semi_axes[c]) && semi_axes[c] > 0.0))
        throw std::invalid_argument("genetic::Region::ellipsoid: semi-axis " + std::to_string(c) +
                                    " must be finite and > 0, got " + std::to_string(semi_axes[c]));
      s.lower_[c] = centre[c] - semi_axes[c];
      s.upper_[c] = centre[c] + semi_axes[c];
    }
    return s.with_scale();
  }

  Kind kind() const { return kind_; }
  // Axis-aligned bounding box: the variable bounds of SBX and polynomial mutation.
  const Gene<D>& lower() const { return lower_; }
  const Gene<D>& upper() const { return upper_; }
  const Gene<D>& centre() const { return centre_; }  // box, sphere, ellipsoid; cylinder: its axis's midpoint
  double radius() const { return radius_; }          // sphere, cylinder
  const std::array<Gene<D>, 2>& ends() const { return ends_; }  // cylinder
  const Gene<D>& semi_axes() const { return semi_axes_; }      // ellipsoid

  // Nearest point of the solid (the point itself when inside).
  Gene<D> nearest(const Gene<D>& p) const {
    Gene<D> q = p;
    switch (kind_) {
      case Kind::box:
        for (std::size_t c = 0; c < D; ++c) q[c] = std::clamp(p[c], lower_[c], upper_[c]);
        return q;
      case Kind::sphere: {
        const double d = distance(p, centre_);
        if (d <= radius_) return q;
        for (std::size_t c = 0; c < D; ++c) q[c] = centre_[c] + (p[c] - centre_[c]) * (radius_ / d);
        return q;
      }
      case Kind::cylinder: {
        // A cylinder is the product of a segment (along the axis) and a disc (across it), in
        // orthogonal subspaces: its nearest point is the product of the two nearest points.
        const auto [t, radial, rho] = axial(p);
        const double along = std::clamp(t, 0.0, length_), shrink = rho > radius_ ? radius_ / rho : 1.0;
        for (std::size_t c = 0; c < D; ++c) q[c] = ends_[0][c] + along * axis_[c] + shrink * radial[c];
        return q;
      }
      case Kind::ellipsoid:
        return ellipsoid_nearest(p);
    }
    return q;
  }

  // Within the solid, up to surface_tolerance.
  bool contains(const Gene<D>& p) const { return distance(nearest(p), p) <= tolerance_; }

  // Uniform over the solid's volume.
  Gene<D> sample(Random& random) const {
    Gene<D> p{};
    switch (kind_) {
      case Kind::box:
        for (std::size_t c = 0; c < D; ++c) p[c] = random.uniform(lower_[c], upper_[c]);
        return p;
      case Kind::sphere: {
        const Gene<D> u = in_ball(random, radius_);
        for (std::size_t c = 0; c < D; ++c) p[c] = centre_[c] + u[c];
        return p;
      }
      case Kind::ellipsoid: {  // the image of the unit ball under a linear map: still uniform
        const Gene<D> u = in_ball(random, 1.0);
        for (std::size_t c = 0; c < D; ++c) p[c] = centre_[c] + u[c] * semi_axes_[c];
        return p;
      }
      case Kind::cylinder: {
        // Uniform along the axis times uniform in the (D-1)-ball across it.
        const double t = random.uniform(0.0, length_);
        Gene<D> n{};
        for (auto& x : n) x = random.normal();
        const double along = dot(n, axis_);
        for (std::size_t c = 0; c < D; ++c) n[c] -= along * axis_[c];
        const double len = norm(n), r = radius_ * std::pow(random.uniform(), 1.0 / static_cast<double>(D - 1));
        for (std::size_t c = 0; c < D; ++c) p[c] = ends_[0][c] + t * axis_[c] + (len > 0.0 ? n[c] * (r / len) : 0.0);
        return p;
      }
    }
    return p;
  }

  // How far inside the solid p lies: its distance to the surface when inside (> 0), <= 0 when
  // outside. Exact for the shapes an exclusion may take (box, sphere, cylinder).
  double depth(const Gene<D>& p) const {
    switch (kind_) {
      case Kind::box: {
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < D; ++c) d = std::min({d, p[c] - lower_[c], upper_[c] - p[c]});
        return d;
      }
      case Kind::sphere:
        return radius_ - distance(p, centre_);
      case Kind::cylinder: {
        const auto [t, radial, rho] = axial(p);
        return std::min({t, length_ - t, radius_ - rho});
      }
      case Kind::ellipsoid:
        break;
    }
    throw std::logic_error("genetic::Shape::depth: not defined for an ellipsoid");
  }
  bool interior(const Gene<D>& p) const { return depth(p) > tolerance_; }

  // For p inside: the nearest point of each face of the surface (box: each of its 2D faces,
  // cylinder: the lateral surface and both caps, sphere: the one radial point). The nearest
  // of them is the nearest point of the surface. On a sphere's centre or a cylinder's axis the
  // radial direction is taken along the first coordinate (the one least aligned with the axis).
  template <class F>
  void for_each_exit(const Gene<D>& p, F&& f) const {
    switch (kind_) {
      case Kind::box:
        for (std::size_t c = 0; c < D; ++c)
          for (double face : {lower_[c], upper_[c]}) {
            Gene<D> q = p;
            q[c] = face;
            f(q);
          }
        return;
      case Kind::sphere: {
        Gene<D> dir{};
        for (std::size_t c = 0; c < D; ++c) dir[c] = p[c] - centre_[c];
        const double rho = norm(dir);
        if (rho > 0.0) dir = scaled(dir, 1.0 / rho);
        else dir[0] = 1.0;
        f(add(centre_, scaled(dir, radius_)));
        return;
      }
      case Kind::cylinder: {
        const auto [t, radial, rho] = axial(p);
        const Gene<D> dir = rho > 0.0 ? scaled(radial, 1.0 / rho) : across_axis();
        f(add(add(p, scaled(radial, -1.0)), scaled(dir, radius_)));
        f(add(p, scaled(axis_, -t)));
        f(add(p, scaled(axis_, length_ - t)));
        return;
      }
      case Kind::ellipsoid:
        break;
    }
    throw std::logic_error("genetic::Shape::for_each_exit: not defined for an ellipsoid");
  }

 private:
  explicit Shape(Kind kind) : kind_(kind) {}

  static void finite(double x, const char* what, std::size_t c) {
    if (!std::isfinite(x))
      throw std::invalid_argument(std::string("genetic::Region::") + what + " " + std::to_string(c) + " is not finite");
  }
  static double dot(const Gene<D>& a, const Gene<D>& b) {
    double s = 0.0;
    for (std::size_t c = 0; c < D; ++c) s += a[c] * b[c];
    return s;
  }
  static double norm(const Gene<D>& a) { return std::sqrt(dot(a, a)); }
  static double distance(const Gene<D>& a, const Gene<D>& b) {
    double s = 0.0;
    for (std::size_t c = 0; c < D; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return std::sqrt(s);
  }
  static Gene<D> add(Gene<D> a, const Gene<D>& b) {
    for (std::size_t c = 0; c < D; ++c) a[c] += b[c];
    return a;
  }
  static Gene<D> scaled(Gene<D> a, double s) {
    for (auto& x : a) x *= s;
    return a;
  }
  static Gene<D> midpoint(const Gene<D>& a, const Gene<D>& b) { return scaled(add(a, b), 0.5); }

  // Uniform in the ball of `radius` about the origin: an isotropic direction from normals,
  // radius * u^(1/D) from the centre for a uniform volume density.
  static Gene<D> in_ball(Random& random, double radius) {
    Gene<D> p;
    double len = 0.0;
    for (auto& x : p) {
      x = random.normal();
      len += x * x;
    }
    len = std::sqrt(len);
    const double r = radius * std::pow(random.uniform(), 1.0 / static_cast<double>(D));
    for (auto& x : p) x = len > 0.0 ? x * (r / len) : 0.0;
    return p;
  }

  // Cylinder coordinates of p: distance along the axis from end a, the offset across the
  // axis, and its length.
  std::tuple<double, Gene<D>, double> axial(const Gene<D>& p) const {
    Gene<D> w;
    for (std::size_t c = 0; c < D; ++c) w[c] = p[c] - ends_[0][c];
    const double t = dot(w, axis_);
    for (std::size_t c = 0; c < D; ++c) w[c] -= t * axis_[c];
    return {t, w, norm(w)};
  }

  // A unit vector across the cylinder's axis: the coordinate axis least aligned with it, made
  // orthogonal to it.
  Gene<D> across_axis() const {
    std::size_t k = 0;
    for (std::size_t c = 1; c < D; ++c)
      if (std::fabs(axis_[c]) < std::fabs(axis_[k])) k = c;
    Gene<D> e{};
    e[k] = 1.0;
    const double along = axis_[k];
    for (std::size_t c = 0; c < D; ++c) e[c] -= along * axis_[c];
    return scaled(e, 1.0 / norm(e));
  }

  // Exact closest point of the ellipsoid to an outside point (Eberly, "Distance from a point
  // to an ellipse, an ellipsoid, or a hyperellipsoid"): q_c = e_c^2 y_c / (e_c^2 + t) with t > 0
  // the root of F(t) = sum (e_c y_c / (t + e_c^2))^2 - 1, strictly decreasing on t >= 0, with
  // F(0) > 0 outside and F(max e * |y|) <= 0. Bisection to adjacent doubles (at most
  // `bisections` halvings); the upper end of the bracket is kept, so q is never outside.
  Gene<D> ellipsoid_nearest(const Gene<D>& p) const {
    Gene<D> y;
    double outside = 0.0, biggest = 0.0;
    for (std::size_t c = 0; c < D; ++c) {
      y[c] = std::fabs(p[c] - centre_[c]);
      outside += (y[c] / semi_axes_[c]) * (y[c] / semi_axes_[c]);
      biggest = std::max(biggest, semi_axes_[c]);
    }
    if (outside <= 1.0) return p;
    const auto excess = [&](double t) {
      double s = -1.0;
      for (std::size_t c = 0; c < D; ++c) {
        const double r = semi_axes_[c] * y[c] / (t + semi_axes_[c] * semi_axes_[c]);
        s += r * r;
      }
      return s;
    };
    double lo = 0.0, hi = biggest * norm(y);
    constexpr int bisections = 256;
    for (int i = 0; i < bisections; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (excess(mid) > 0.0 ? lo : hi) = mid;
    }
    Gene<D> q;
    for (std::size_t c = 0; c < D; ++c) {
      const double e2 = semi_axes_[c] * semi_axes_[c];
      q[c] = centre_[c] + std::copysign(e2 * y[c] / (e2 + hi), p[c] - centre_[c]);
    }
    return q;
  }

  Shape with_scale() {
    double scale = 1.0;
    for (std::size_t c = 0; c < D; ++c) scale = std::max({scale, std::fabs(lower_[c]), std::fabs(upper_[c])});
    tolerance_ = surface_tolerance * scale;
    return *this;
  }

  Kind kind_;
  Gene<D> lower_{}, upper_{}, centre_{}, axis_{}, semi_axes_{};  // axis_: unit, from end a to end b
  std::array<Gene<D>, 2> ends_{};
  double radius_ = 0.0, length_ = 0.0, tolerance_ = surface_tolerance;
};

// A design variable's region: one shape, less any exclusions (keep-out solids: box, sphere or
// cylinder), with its boundary.
//
// Hard, nearest(p): q = the shape's nearest point to p. If q lies inside no exclusion, that is
// the answer (exact). Otherwise the candidates are, for each exclusion holding q, the nearest
// point of each of its faces (Shape::for_each_exit), each returned to the shape's nearest
// point; the answer is the candidate nearest to p that lies inside no exclusion. When p lies
// in the shape and the nearest point of some exclusion's surface is such a candidate, this is
// the exact nearest allowed point (any allowed point lies outside every exclusion holding p,
// so at least as far as that exclusion's surface). When no candidate is allowed (a face point
// that leaves the shape and comes back inside another exclusion), the answer is the nearest
// of the anchors: up to `anchor_count` allowed points drawn once when the exclusions are set.
// So the answer is always allowed, though then not always the nearest allowed point.
//
// sample() draws from the shape and rejects points inside an exclusion (at most `sample_tries`
// draws). excluding() refuses exclusions that leave less than `min_allowed_fraction` of the
// shape allowed, judged on `probe_samples` uniform points from a fixed seed.
template <std::size_t D>
class Region {
 public:
  static constexpr std::size_t probe_samples = 2000, anchor_count = 64, sample_tries = 10000;
  static constexpr double min_allowed_fraction = 0.01;

  static Region box(const Gene<D>& a, const Gene<D>& b, Boundary boundary = Boundary::hard) {
    return Region(Shape<D>::box(a, b), boundary);
  }
  static Region sphere(const Gene<D>& centre, double radius, Boundary boundary = Boundary::hard) {
    return Region(Shape<D>::sphere(centre, radius), boundary);
  }
  static Region cylinder(const Gene<D>& a, const Gene<D>& b, double radius, Boundary boundary = Boundary::hard) {
    return Region(Shape<D>::cylinder(a, b, radius), boundary);
  }
  static Region ellipsoid(const Gene<D>& centre, const Gene<D>& semi_axes, Boundary boundary = Boundary::hard) {
    return Region(Shape<D>::ellipsoid(centre, semi_axes), boundary);
  }
  Region(const Shape<D>& shape, Boundary boundary) : shape_(shape), boundary_(boundary) {}

  // This region less the keep-out solids; std::invalid_argument for an ellipsoid exclusion or
  // too little allowed volume.
  Region excluding(std::vector<Shape<D>> exclusions) const {
    for (const auto& e : exclusions)
      if (e.kind() == Shape<D>::Kind::ellipsoid)
        throw std::invalid_argument("genetic::Region::excluding: an exclusion is a box, sphere or cylinder");
    Region r = *this;
    r.exclusions_.insert(r.exclusions_.end(), exclusions.begin(), exclusions.end());
    r.anchors_.clear();
    Random probe(0, 0, 0, Stream::initialization);
    std::size_t allowed = 0;
    for (std::size_t i = 0; i < probe_samples; ++i) {
      const Gene<D> p = r.shape_.sample(probe);
      if (!r.excluded(p)) {
        ++allowed;
        if (r.anchors_.size() < anchor_count) r.anchors_.push_back(p);
      }
    }
    if (allowed < min_allowed_fraction * static_cast<double>(probe_samples))
      throw std::invalid_argument("the exclusions leave " +
                                  (allowed == 0 ? std::string("none") : std::to_string(allowed)) + " of " +
                                  std::to_string(probe_samples) +
                                  " uniform points of the region allowed; at least 1% of its volume must lie "
                                  "outside every exclusion");
    return r;
  }

  bool hard() const { return boundary_ == Boundary::hard; }
  const Shape<D>& shape() const { return shape_; }
  const std::vector<Shape<D>>& exclusions() const { return exclusions_; }
  // Axis-aligned bounding box of the shape: the variable bounds of SBX and polynomial mutation.
  const Gene<D>& lower() const { return shape_.lower(); }
  const Gene<D>& upper() const { return shape_.upper(); }

  // Inside the shape (up to surface_tolerance) and inside no exclusion.
  bool allowed(const Gene<D>& p) const { return shape_.contains(p) && !excluded(p); }

  // The nearest allowed point (the point itself when allowed); the rule above.
  Gene<D> nearest(const Gene<D>& p) const {
    const Gene<D> q = shape_.nearest(p);
    if (!excluded(q)) return q;
    Gene<D> best = q;
    double best_distance = std::numeric_limits<double>::infinity();
    const auto consider = [&](const Gene<D>& c) {
      const double d = distance2(c, p);
      if (d < best_distance && !excluded(c)) best = c, best_distance = d;
    };
    for (const auto& e : exclusions_)
      if (e.interior(q)) e.for_each_exit(q, [&](const Gene<D>& x) { consider(shape_.nearest(x)); });
    if (best_distance == std::numeric_limits<double>::infinity())
      for (const auto& a : anchors_) consider(a);
    return best;
  }

  // Uniform over the allowed volume.
  Gene<D> sample(Random& random) const {
    for (std::size_t i = 0; i < sample_tries; ++i) {
      const Gene<D> p = shape_.sample(random);
      if (!excluded(p)) return p;
    }
    throw std::invalid_argument("genetic::Region::sample: no allowed point in " + std::to_string(sample_tries) +
                             " draws; the exclusions leave too little of the region");
  }

 private:
  bool excluded(const Gene<D>& p) const {
    return std::ranges::any_of(exclusions_, [&](const Shape<D>& e) { return e.interior(p); });
  }
  static double distance2(const Gene<D>& a, const Gene<D>& b) {
    double s = 0.0;
    for (std::size_t c = 0; c < D; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return s;
  }

  Shape<D> shape_;
  Boundary boundary_;
  std::vector<Shape<D>> exclusions_;
  std::vector<Gene<D>> anchors_;  // allowed points, the last resort of nearest()
};

// One position of the genome: its key (a pickup point's name, a variable's name) and region.
template <std::size_t D>
struct Locus {
  std::string key;
  Region<D> region;
};

}  // namespace genetic
