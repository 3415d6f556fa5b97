#pragma once
// Membership of the region solids, written out here from their definitions (not through
// genetic/region.hpp), so the region tests check the library against independent formulas.
// `slack` > 0 widens a solid by that much (a point on the surface computed in floating
// point); < 0 shrinks it (strictly inside, as an exclusion counts a point).
#include <array>
#include <cmath>

namespace solids {

using P = std::array<double, 3>;

inline P minus(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const P& a, const P& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double distance(const P& a, const P& b) { return std::sqrt(dot(minus(a, b), minus(a, b))); }

inline bool in_box(const P& p, const P& lo, const P& hi, double slack) {
  for (int c = 0; c < 3; ++c)
    if (p[c] < lo[c] - slack || p[c] > hi[c] + slack) return false;
  return true;
}
inline bool in_sphere(const P& p, const P& centre, double r, double slack) { return distance(p, centre) <= r + slack; }
// The solid cylinder of radius r around the segment ab.
inline bool in_cylinder(const P& p, const P& a, const P& b, double r, double slack) {
  const P ab = minus(b, a), ap = minus(p, a);
  const double length = std::sqrt(dot(ab, ab)), along = dot(ap, ab) / length;
  const double across = std::sqrt(std::max(0.0, dot(ap, ap) - along * along));
  return along >= -slack && along <= length + slack && across <= r + slack;
}
// Axis-aligned: sum ((p - c) / e)^2 <= 1, loosened by slack relative to the smallest semi-axis.
inline bool in_ellipsoid(const P& p, const P& centre, const P& e, double slack) {
  double s = 0;
  for (int c = 0; c < 3; ++c) s += std::pow((p[c] - centre[c]) / e[c], 2);
  return std::sqrt(s) <= 1 + slack / std::min({e[0], e[1], e[2]});
}

}  // namespace solids
