#pragma once
// The channel registry: every output channel as a typed id with its name, unit, scope, one-line
// definition, what an axle must have for it to exist and what it reads of a solved step, in one
// table. A sweep's columns are typed (Column); the CSV header is their column_name(), and
// `check`, study validation, the report's axis labels and docs/channels.md (checked by a test)
// read the ids: no unit is guessed from a name and no column name is taken apart.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "kinematics/motion.hpp"

namespace hardpoint {

enum class Scope { Corner, Axle, Vehicle };

// Every channel, in column order within its scope (a sweep writes the corner channels, then the
// axle ones, then the vehicle's; under a load then each corner's member forces, corner by corner).
enum class ChannelId : std::uint8_t {
  camber, camber_body, toe, caster, kpi, scrub_radius, mechanical_trail, spindle_length,
  wheel_centre_x, wheel_centre_y, wheel_centre_z, contact_patch_x, contact_patch_y,
  coilover_length, motion_ratio, wheel_rate_heave, wheel_rate_roll, anti_dive, anti_lift, anti_squat,
  rocker_angle, rocker_angle_rate, rod_length, damper_length, damper_motion_ratio, bar_arm_angle,
  torsion_bar_twist, torsion_bar_twist_rate, wheel_travel,
  roll_centre_y, roll_centre_z, roll_centre_geometric_y, roll_centre_geometric_z, track,
  steer_angle, ackerman, steering_ratio, rack_travel, pitman_arm_angle, bar_twist, bar_motion_ratio, tbar_heave_angle,
  roll_stiffness, third_spring_length, third_spring_travel, third_spring_motion_ratio,
  axle_roll, axle_roll_steer, axle_lateral_shift, pinion_angle, roll_axis_z, axle_anti_squat, link_bind,
  wheelbase_left, wheelbase_right, pitch_centre_x_left, pitch_centre_z_left, pitch_centre_x_right,
  pitch_centre_z_right,
  force_lower_front_leg, force_lower_rear_leg, force_upper_front_leg, force_upper_rear_leg,
  force_lower_front_link, force_lower_rear_link, force_upper_front_link, force_upper_rear_link, force_tie_rod,
  force_toe_link, force_push_rod, force_pull_rod, force_drop_link, force_spring, link_force_max,
  force_lower_link, force_upper_link, force_central_upper_link, force_panhard_rod, force_watt_upper_link,
  force_watt_lower_link,
  // The K&C rig's summary sheet (kc_rig.hpp): a study's K&C evaluation, never a sweep's column.
  kc_bump_steer, kc_bump_camber, kc_wheel_rate, kc_ride_rate, kc_roll_steer, kc_roll_camber, kc_lateral_steer,
  kc_lateral_camber, kc_lateral_stiffness, kc_opposed_lateral_steer, kc_opposed_lateral_camber,
  kc_opposed_lateral_stiffness, kc_braking_steer, kc_braking_recession, kc_traction_steer, kc_traction_recession,
  kc_aligning_steer, kc_roll_stiffness, kc_steering_ratio,
};
inline constexpr std::size_t kChannelCount = std::size_t(ChannelId::kc_steering_ratio) + 1;

// Which of a solved corner's rates (CornerGeometry, channels.hpp) a channel reads: none, the
// wheel carrier's bump velocities, or also the springs', dampers' and bars' (point velocities).
enum class Rates { None, Carrier, All };
// What an axle must have for a channel's columns to exist (Steering: a rack or a Pitman arm; Coil: a coil spring, not a torsion bar;
// Damper: a damper apart from the spring; SteeringAxis: a type with one, not a semi-trailing arm;
// Load: a sweep under a load, and for a member's force that member).
// SolidAxle: a solid axle's own channel (its wheels have those of SolidAxleChannels, solid_axle.hpp).
enum class Needs { Nothing, Steering, Rack, PitmanArm, Rocker, Damper, Bar, UBar, TBar, Rate, Coil, TorsionBar, ThirdSpring, SteeringAxis, Load, SolidAxle };

struct ChannelInfo {
  ChannelId id;
  std::string_view name;        // base name; columns add _fl.._rr (corner) or _front/_rear (axle)
  std::string_view unit;        // mm, deg, %, - (a ratio), deg/mm, N/mm, N*m/deg or N
  Scope scope;
  std::string_view definition;  // one line; docs/channels.md gives the full definition
  Needs needs = Needs::Nothing;
  Rates rates = Rates::None;
  bool front = true, rear = true;  // a corner channel's axles (anti_dive: front only)
  // What a column reads beyond its own corner's geometry and channels (an axle channel: both
  // corners' geometry and the axle's channels; a vehicle channel of a side: that side's two
  // corners' geometry): both corners' channels of its axle (a wheel's rate in roll has the
  // anti-roll bar's share from both; an axle's roll stiffness sums its wheels'), the geometric
  // roll centre's construction, the side-view pitch centre.
  bool both_wheels = false, geometric_centre = false, pitch_centre = false;
  std::optional<Side> side = std::nullopt;  // a vehicle channel of one side
  std::string_view member = {};  // a member force's: its name in CornerStatics (docs/forces.md)
  bool kc = false;  // a gradient of the K&C rig's summary sheet, at the design position
};

std::span<const ChannelInfo> channel_registry();  // indexed by ChannelId
const ChannelInfo& channel_info(ChannelId id);
const ChannelInfo* find_channel(std::string_view name);  // by base name; nullptr if unknown
const ChannelInfo* member_channel(std::string_view member);  // a member's force channel; nullptr: none

// One column of a sweep: the swept input, a channel of a corner, an axle or the vehicle, or one
// coordinate of a point of a corner (a hardpoint, or the wheel centre or contact patch).
struct Column {
  enum class Kind : std::uint8_t { Input, Channel, Position };
  enum class Locus : std::uint8_t { Point, WheelCentre, ContactPatch };
  Kind kind = Kind::Input;
  Motion input{};                 // Input
  ChannelId channel{};            // Channel
  Corner corner{};                // a corner channel's, a position's
  Axle axle{};                    // an axle channel's
  Locus locus = Locus::Point;     // Position
  TypePoint point{};              // Position at a Locus::Point: the layout's entry
  int xyz = 0;                    // Position: 0 x, 1 y, 2 z
  bool operator==(const Column& o) const;  // the fields of its kind (and scope) only
  const ChannelInfo& info() const { return channel_info(channel); }  // Kind::Channel
};

// The CSV header of a column: heave_mm; camber_fl, roll_centre_z_front, wheelbase_left;
// UPRI_LowPnt_fl_x, TIRE_WheelCentre_fl_z. The one place a column's name is made.
std::string column_name(const Column& c);
// The unit of a column: the channel's from the registry, mm for a position, the input's own.
std::string_view column_unit(const Column& c);
// A position's point as the drawings key it: UPRI_LowPnt_fl, TIRE_WheelCentre_fl (its
// column_name() adds _x, _y or _z).
std::string position_key(const Column& c);
// The column a file or a user names ("camber_fl", "UPRI_LowPnt_fl_z", "heave_mm"), by exact
// comparison with the name of every column a sweep can have; nullopt for an unknown name.
std::optional<Column> find_column(std::string_view name);
// Every channel column's name, as a pattern per channel: "camber_fl|fr|rl|rr", ...
std::string channel_column_patterns();

}  // namespace hardpoint
