#pragma once
// Names and small value types shared by the whole kinematics core.
#include <Eigen/Core>
#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <optional>
#include <string_view>

namespace hardpoint {

using Vec3 = Eigen::Vector3d;

enum class Axle { Front = 0, Rear = 1 };
enum class Side { Left = 0, Right = 1 };
enum class Corner { FL = 0, FR = 1, RL = 2, RR = 3 };
inline constexpr std::array<Corner, 4> kCorners{Corner::FL, Corner::FR, Corner::RL, Corner::RR};
inline constexpr std::array<Axle, 2> kAxles{Axle::Front, Axle::Rear};

constexpr Corner corner_of(Axle a, Side s) { return Corner(2 * int(a) + int(s)); }
constexpr Axle axle_of(Corner c) { return Axle(int(c) / 2); }
constexpr Side side_of(Corner c) { return Side(int(c) % 2); }
// +1 on the left (y > 0), -1 on the right: the factor that mirrors left-side data.
constexpr double side_sign(Side s) { return s == Side::Left ? 1.0 : -1.0; }
constexpr std::string_view corner_name(Corner c) {
  constexpr std::array<std::string_view, 4> names{"fl", "fr", "rl", "rr"};
  return names[int(c)];
}
constexpr std::string_view axle_name(Axle a) { return a == Axle::Front ? "front" : "rear"; }

// The index of a hardpoint in a corner's arrays. It names nothing: each template declares its
// points (name, body) in its own table (suspension.hpp, five_link.cpp), and a name becomes a
// Point only through an axle's layout (AxleLayout::find; its name() the other way).
// The identifiers follow the thesis (Figure 37 / Appendix C) with the body prefix: CHAS_
// chassis, UPRI_ upright, NSMA_ non-suspended mass, LOWA_/UPPA_ lower/upper A-arm, ROCK_
// rocker, BARA_ anti-roll-bar arm, TBAR_ T-bar.
enum class Point {
  CHAS_LowFor, CHAS_LowAft, CHAS_UppFor, CHAS_UppAft,
  UPRI_LowPnt, UPRI_UppPnt, CHAS_TiePnt, UPRI_TiePnt,
  NSMA_AttPnt, CHAS_AttPnt,
  CHAS_StrPnt, UPRI_StrPnt,
  CHAS_RocAx1, CHAS_RocAx2, ROCK_RodPnt, LOWA_RodPnt, UPPA_RodPnt, UPRI_RodPnt,
  ROCK_SprPnt, CHAS_SprPnt, ROCK_DmpPnt, CHAS_DmpPnt,
  CHAS_BarPnt, BARA_LnkPnt, ROCK_BarPnt, LOWA_BarPnt, UPPA_BarPnt, UPRI_BarPnt,
  CHAS_TbrPiv, CHAS_TbrAxs, TBAR_Junc, TBAR_LnkPnt,
  ROCK_3rdPnt,
  LOWA_SprPnt, UPPA_SprPnt, UPRI_SprPnt,
  UPRI_LowFor, UPRI_LowAft, UPRI_UppFor, UPRI_UppAft,
};
inline constexpr std::size_t kPointCount = 40;

// One side's hardpoints as the engineer gives them (ModelSpec): each by the name its template
// gives it. build_model takes the axle layout's points from here, by name.
using Hardpoints = std::map<std::string, Vec3, std::less<>>;
inline Vec3& at(Hardpoints& h, std::string_view name) { return h[std::string(name)]; }  // adds it if new
inline const Vec3& at(const Hardpoints& h, std::string_view name) {
  const auto i = h.find(name);
  if (i == h.end()) throw std::out_of_range(std::string("no hardpoint ") + std::string(name));
  return i->second;
}

// A corner's points indexed by Point (its layout's only; the others stay zero).
struct CornerPoints : std::array<Vec3, kPointCount> {
  CornerPoints() { fill(Vec3::Zero()); }
};
inline Vec3& at(CornerPoints& h, Point p) { return h[std::size_t(p)]; }
inline const Vec3& at(const CornerPoints& h, Point p) { return h[std::size_t(p)]; }

// A line: a point on it and its unit direction.
struct Axis {
  Vec3 point;
  Vec3 direction;
};

// Mirror image in the vehicle's x-z plane (y -> -y): left-side data to the right side.
inline Vec3 mirror(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }
Hardpoints mirror(const Hardpoints& h);

constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double rad) { return rad * 180.0 / kPi; }
constexpr double rad(double degrees) { return degrees * kPi / 180.0; }

}  // namespace hardpoint
