#pragma once
// The solid axle: one rigid body carrying both wheels, located on the chassis by two-force links
// (a four-link: two lower trailing links and two upper links; a three-link: two lower links and
// one upper link), across the car by a Panhard rod or a Watt's linkage (or by the links
// themselves when they are angled in plan view). The unit solved is the axle, not a corner: its
// 6 degrees of freedom (and a Watt's centre bar's turn on it) from the links' lengths and both
// wheels on the ground, by Gauss-Newton on fixed-size matrices (no heap). docs/model.md,
// "solid_axle", says how redundant links are taken.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "kinematics/linkage.hpp"
#include "kinematics/model.hpp"
#include "kinematics/motion.hpp"
#include "kinematics/registry.hpp"
#include "kinematics/solver.hpp"

namespace hardpoint {

enum class AxleLinks { FourLink, ThreeLink };
enum class LateralLocator { None, Panhard, Watt };
std::string_view axle_links_name(AxleLinks l);            // "four_link", "three_link"
std::string_view lateral_locator_name(LateralLocator l);  // "none", "panhard", "watt"
std::optional<AxleLinks> find_axle_links(std::string_view name);
std::optional<LateralLocator> find_lateral_locator(std::string_view name);

// The solid axle's points, named as the thesis names a corner's: CHAS_ on the chassis, AXLE_ on
// the axle tube, WATT_ on the Watt's linkage's centre bar (which turns on the axle about a
// longitudinal axis through AXLE_WatPiv). The links' and the spring's points are given for the
// left side and mirrored; a three-link's upper link, the Panhard rod (CHAS_PanPnt on one side,
// AXLE_PanPnt on the other) and the Watt's linkage (CHAS_WatUpp-WATT_UppPnt to one side,
// WATT_LowPnt-CHAS_WatLow to the other) are given once, where they are.
enum class AxlePoint : std::uint8_t {
  CHAS_LowLnk, AXLE_LowLnk, CHAS_UppLnk, AXLE_UppLnk, CHAS_SprPnt, AXLE_SprPnt,
  CHAS_PanPnt, AXLE_PanPnt,
  AXLE_WatPiv, WATT_UppPnt, WATT_LowPnt, CHAS_WatUpp, CHAS_WatLow,
};
inline constexpr std::size_t kAxlePointCount = 13;
std::string_view axle_point_name(AxlePoint p);
std::optional<AxlePoint> find_axle_point(std::string_view name);

struct SolidAxleSpec {
  AxleLinks links = AxleLinks::FourLink;
  LateralLocator lateral = LateralLocator::Panhard;
  // Hardpoint coordinates (mm, as the corners' points: the static contact patch at the wheel's
  // vertical_offset); per-side points the left side's.
  std::array<std::optional<Vec3>, kAxlePointCount> point{};
  WheelSpec wheel;  // the left wheel; the right one mirrors it
  std::optional<double> spring_rate;  // N/mm along AXLE_SprPnt-CHAS_SprPnt: wheel_rate_heave
  Vec3& set(AxlePoint p, const Vec3& v) { return *(point[std::size_t(p)] = v); }
};
// The points a layout has, in AxlePoint order, and whether one is given per side.
FixedList<AxlePoint, kAxlePointCount> axle_points(AxleLinks links, LateralLocator lateral);
bool per_side(AxlePoint p, AxleLinks links);
std::string axle_layout_name(AxleLinks links, LateralLocator lateral);  // "four_link solid axle with a panhard rod"

// What the solver tolerates of redundant links (docs/model.md) and how it iterates.
struct SolidAxleOptions {
  double tolerance = 1e-10;       // mm: the wheels on the ground, the Watt's bar on its pivot
  int max_iterations = 30;
  double max_rotation_step = 0.2; // rad per iteration and body
  // mm: redundant links that bind by more than this (the largest link-length error of the
  // least-squares pose) fail the step; the rubber bushings of a truck's links take less.
  double max_bind = 1;
  void validate() const;  // throws std::invalid_argument naming the bad field
};

// One link of the axle, axle (or Watt's bar) end first: a Distance row of the linkage.
struct AxleLink {
  AxlePoint axle_end, chassis_end;
  std::optional<Side> side;  // per-side links; none for a central one
  std::string_view name;     // "lower_link", "upper_link", "panhard_rod", "watt_upper_link", ...
  std::string label() const; // "left lower_link AXLE_LowLnk-CHAS_LowLnk"
};

// The axle ready for the solver; coordinates with the ground at z = 0, the body frame at static.
struct SolidAxleModel {
  Axle axle = Axle::Rear;
  SolidAxleSpec spec;
  std::array<std::array<Vec3, kAxlePointCount>, 2> point{};  // by side; a central point is the same on both
  std::array<Vec3, 2> wheel_centre, spin_axis;  // by side, at static
  double wheel_radius = 0;
  Vec3 centre = Vec3::Zero();  // the middle of the wheel centres: the axle's reference point
  // Body 0 the axle, body 1 a Watt's centre bar (on its pivot, turning about the axle's x axis).
  // Rows: the links (in `links` order), then the Watt's bar's pivot rows, then the two wheels
  // on the ground (left, right).
  Linkage linkage;
  FixedList<AxleLink, 6> links;
  int joint_rows = 0;        // the Watt's bar's pivot rows, after the links' rows
  int redundant = 0;         // rows beyond the unknowns: links that can bind (least squares)
  const Vec3& operator()(AxlePoint p, Side s) const { return point[std::size_t(s)][std::size_t(p)]; }
  int link_rows() const { return int(links.count); }
  int ground_row(Side s) const { return link_rows() + joint_rows + int(s); }
};

// Checks and derives; throws ModelError naming the axle and the point or link: a point missing
// or not of the layout, coincident link ends, links that leave the axle other than the two
// degrees of freedom of heave and roll (naming what binds or what is free).
SolidAxleModel build_solid_axle(const SolidAxleSpec& spec, Axle axle);

struct SolidAxleReport {
  SolveStatus status = SolveStatus::NotConverged;
  int iterations = 0;
  double residual = 0;  // mm: the largest error of the wheels on the ground and the Watt's pivot
  double bind = 0;      // mm: the largest link-length error (redundant links; 0 otherwise)
  int bind_link = -1;   // its index in SolidAxleModel::links
  bool ok() const { return status == SolveStatus::Converged; }
};

// The axle's pose in the body frame (Pose::body[0], a Watt's bar body[1]) for the ground the body
// sees (`in`, as a corner's: motion.hpp and sweep.cpp's corner_input), solved in place from the
// pose given (the previous step's). Converged with bind <= max_bind; NotConverged (pose left at
// the last iterate) names the link binding most in bind_link when the links bind more.
SolidAxleReport solve_solid_axle(const SolidAxleModel& m, const CornerInput& in, Pose& pose,
                                 const SolidAxleOptions& opt = {});
Pose solid_axle_static_pose(const SolidAxleModel& m);

// The rows of the axle's linkage and their Jacobian at `pose` (linkage_residual's).
void solid_axle_residual(const SolidAxleModel& m, const CornerInput& in, const Pose& pose, VecN& f, MatN* jacobian);

// The axle's velocity (6 per body, as perturb()'s delta) per mm of each wheel's rise against the
// body (the ground under it rising, the other held), by side: the least-squares pose's
// derivative.
std::array<VecN, 2> solid_axle_rates(const SolidAxleModel& m, const CornerInput& in, const Pose& pose);

// What a solved axle reads (docs/channels.md): per wheel, by side, and the axle's own. Positions
// in the ground frame (`body` the vehicle body's pose), mm and deg.
struct SolidAxleWheel {
  double camber, toe, wheel_centre_x, wheel_centre_y, wheel_centre_z, contact_patch_x, contact_patch_y;
  double wheel_travel;     // the wheel centre's rise against the body from static, along body z
  double coilover_length;  // AXLE_SprPnt-CHAS_SprPnt
  double motion_ratio;     // spring travel over wheel travel in heave (+ the spring shortens)
  double wheel_rate_heave; // spring_rate MR^2, with a spring_rate
};
struct SolidAxleChannels {
  std::array<SolidAxleWheel, 2> wheel;
  double track;
  double axle_roll;          // the axle's roll against the body, deg (+ right-handed about x: left side up)
  double axle_roll_steer;    // its yaw per its roll against the body when the wheels move oppositely, deg/deg
  double axle_lateral_shift; // the axle centre's y against the body from static, mm (+ left)
  double pinion_angle;       // the axle's pitch against the body from static, deg (+ its front rises)
  double roll_axis_z;        // where the axle's roll axis crosses the vertical plane through its centre, mm
  double anti_squat;         // %, from the contact patches' side-view path in heave (the axle takes the drive torque)
  double link_bind;          // mm, the largest link-length error (redundant links)
};
// `vehicle` and `wheelbase` for the anti-squat (cg height, drive split).
// The columns a solid axle has (docs/channels.md), in column order: a channel per wheel
// (corner scope; left, then right) or of the axle, and where SolidAxleChannels keeps it.
struct SolidAxleColumn {
  ChannelId id;
  double SolidAxleWheel::*wheel = nullptr;
  double SolidAxleChannels::*axle = nullptr;
  bool needs_rate = false;  // with a spring_rate only
};
std::span<const SolidAxleColumn> solid_axle_columns();

// Why a step failed, without the step: "the links bind by 0.31 mm (...) ..." (sweep messages).
std::string solid_axle_problem(const SolidAxleModel& m, const SolidAxleReport& r, const SolidAxleOptions& opt);

SolidAxleChannels solid_axle_channels(const SolidAxleModel& m, const CornerInput& in, const Pose& pose,
                                      const BodyPose& body, const SolidAxleReport& report, double wheelbase,
                                      const VehicleSpec& vehicle);

}  // namespace hardpoint
