#include "kinematics/registry.hpp"

#include <array>

#include "kinematics/motion.hpp"

namespace hardpoint {

namespace {
constexpr ChannelInfo kRegistry[] = {
    {"camber", "deg", Scope::Corner, "-asin(a . z), ground frame; + top of the wheel leans outward"},
    {"camber_body", "deg", Scope::Corner, "-asin(a . z_body); + top leans outward, relative to the body"},
    {"toe", "deg", Scope::Corner, "atan2(a_x, s a_y), body frame; + toe-in"},
    {"caster", "deg", Scope::Corner, "atan2(-k_x, k_z), side view; + top of the steering axis behind its bottom"},
    {"kpi", "deg", Scope::Corner, "atan2(-s k_y, k_z), front view; + top of the steering axis inboard"},
    {"scrub_radius", "mm", Scope::Corner, "(CP - G) . l, G where the steering axis meets the ground; + G inboard"},
    {"mechanical_trail", "mm", Scope::Corner, "(G - CP) . h; + G ahead of the contact patch"},
    {"spindle_length", "mm", Scope::Corner, "(WC - K) . l, K the steering axis at wheel-centre height"},
    {"wheel_centre_x", "mm", Scope::Corner, "wheel centre x, ground frame"},
    {"wheel_centre_y", "mm", Scope::Corner, "wheel centre y, ground frame"},
    {"wheel_centre_z", "mm", Scope::Corner, "wheel centre z, ground frame"},
    {"contact_patch_x", "mm", Scope::Corner, "contact patch x, ground frame"},
    {"contact_patch_y", "mm", Scope::Corner, "contact patch y, ground frame"},
    {"coilover_length", "mm", Scope::Corner, "length of the spring element (coil-over; a MacPherson strut; with a rocker ROCK_SprPnt-CHAS_SprPnt)"},
    {"motion_ratio", "-", Scope::Corner, "spring travel over wheel travel in bump; + the spring shortens in bump"},
    {"wheel_rate_heave", "N/mm", Scope::Corner, "axles with spring_rate: k MR^2, the spring's rate at the wheel in heave (torsion bar: 1000 k_t (pi/180) torsion_bar_twist_rate^2)"},
    {"wheel_rate_roll", "N/mm", Scope::Corner, "axles with spring_rate or torsion_bar_rate: the wheel rate in roll, spring (k MR^2) plus anti-roll bar"},
    {"anti_dive", "%", Scope::Corner, "front: eq. 9, braking, from the contact patch's side-view path"},
    {"anti_lift", "%", Scope::Corner, "front: eq. 10 (driving, wheel-centre path); rear: eq. 11 (braking, contact-patch path)"},
    {"anti_squat", "%", Scope::Corner, "rear: eq. 12, driving, from the wheel centre's side-view path"},
    {"roll_centre_y", "mm", Scope::Axle, "kinematic roll centre y (from the contact patches' velocities), ground frame"},
    {"roll_centre_z", "mm", Scope::Axle, "kinematic roll centre z, ground frame"},
    {"roll_centre_geometric_y", "mm", Scope::Axle, "roll centre y by the instant-centre construction"},
    {"roll_centre_geometric_z", "mm", Scope::Axle, "roll centre z by the instant-centre construction"},
    {"track", "mm", Scope::Axle, "CP_left.y - CP_right.y"},
    {"steer_angle", "deg", Scope::Axle, "racked axles: average road-wheel angle; + left"},
    {"ackerman", "deg", Scope::Axle, "racked axles: inner minus outer road-wheel angle; + pro-Ackerman"},
    {"steering_ratio", "-", Scope::Axle, "racked axles: d(steering-wheel angle) / d(average road-wheel angle), eq. 47-48 as a derivative"},
    {"rack_travel", "mm", Scope::Axle, "racked axles: c-factor x steer / 360, signed like the steering input"},
    {"roll_stiffness", "N*m/deg", Scope::Axle, "axles with spring_rate or torsion_bar_rate: (k_roll_l + k_roll_r) track^2 / 4, rigid tyres"},
    {"wheelbase_left", "mm", Scope::Vehicle, "front minus rear contact patch x, left side"},
    {"wheelbase_right", "mm", Scope::Vehicle, "front minus rear contact patch x, right side"},
    {"pitch_centre_x_left", "mm", Scope::Vehicle, "side-view pitch centre x, left side: where the front and rear contact patches' side-view lines meet"},
    {"pitch_centre_z_left", "mm", Scope::Vehicle, "side-view pitch centre z, left side"},
    {"pitch_centre_x_right", "mm", Scope::Vehicle, "side-view pitch centre x, right side"},
    {"pitch_centre_z_right", "mm", Scope::Vehicle, "side-view pitch centre z, right side"},
    {"rocker_angle", "deg", Scope::Corner, "rocker axles: rocker angle from static; + right-handed about CHAS_RocAx1->CHAS_RocAx2 (left; mirrored on the right)"},
    {"rocker_angle_rate", "deg/mm", Scope::Corner, "rocker axles: d(rocker_angle) / d(wheel travel) in bump, signed as rocker_angle"},
    {"rod_length", "mm", Scope::Corner, "rocker axles: push/pull rod length, its outer end to ROCK_RodPnt (constant: a check)"},
    {"damper_length", "mm", Scope::Corner, "rocker axles: ROCK_DmpPnt-CHAS_DmpPnt, or the spring's if no separate damper"},
    {"damper_motion_ratio", "-", Scope::Corner, "rocker axles: damper travel over wheel travel in bump; + the damper shortens in bump"},
    {"bar_arm_angle", "deg", Scope::Corner, "U-bar axles: this side's bar-arm angle from static about the bar axis (towards the left bearing), both sides"},
    {"torsion_bar_twist", "deg", Scope::Corner, "torsion-bar rockers: the bar's twist from static, the rocker angle (signed as rocker_angle)"},
    {"torsion_bar_twist_rate", "deg/mm", Scope::Corner, "torsion-bar rockers: d(torsion_bar_twist) / d(wheel travel) in bump; the wheel rate is 1000 k_t (pi/180) times its square"},
    {"bar_twist", "deg", Scope::Axle, "anti-roll-bar axles: U-bar, left minus right arm angle about the bar axis (towards the left bearing); T-bar, the lever's twist about CHAS_TbrPiv->TBAR_Junc; 0 in heave"},
    {"bar_motion_ratio", "deg/mm", Scope::Axle, "anti-roll-bar axles: deg of twist per mm of wheel travel, left against right (z_left - z_right)"},
    {"tbar_heave_angle", "deg", Scope::Axle, "T-bar axles: the T's rotation from static about its pivot axis; + right-handed about CHAS_TbrPiv->CHAS_TbrAxs"},
    // Under a sweep's load (docs/forces.md): tension positive.
    {"force_lower_front_leg", "N", Scope::Corner, "with a load: the lower A-arm's front leg UPRI_LowPnt-CHAS_LowFor, tension +"},
    {"force_lower_rear_leg", "N", Scope::Corner, "with a load: the lower A-arm's rear leg UPRI_LowPnt-CHAS_LowAft, tension +"},
    {"force_upper_front_leg", "N", Scope::Corner, "with a load, double A-arm: the upper front leg UPRI_UppPnt-CHAS_UppFor, tension +"},
    {"force_upper_rear_leg", "N", Scope::Corner, "with a load, double A-arm: the upper rear leg UPRI_UppPnt-CHAS_UppAft, tension +"},
    {"force_lower_front_link", "N", Scope::Corner, "with a load, five-link: the link UPRI_LowFor-CHAS_LowFor, tension +"},
    {"force_lower_rear_link", "N", Scope::Corner, "with a load, five-link: the link UPRI_LowAft-CHAS_LowAft, tension +"},
    {"force_upper_front_link", "N", Scope::Corner, "with a load, five-link: the link UPRI_UppFor-CHAS_UppFor, tension +"},
    {"force_upper_rear_link", "N", Scope::Corner, "with a load, five-link: the link UPRI_UppAft-CHAS_UppAft, tension +"},
    {"force_tie_rod", "N", Scope::Corner, "with a load, racked axles: the tie rod UPRI_TiePnt-CHAS_TiePnt, tension +"},
    {"force_toe_link", "N", Scope::Corner, "with a load, fixed steering: the toe link UPRI_TiePnt-CHAS_TiePnt, tension +"},
    {"force_push_rod", "N", Scope::Corner, "with a load, push-rod axles: the rod to ROCK_RodPnt, tension +"},
    {"force_pull_rod", "N", Scope::Corner, "with a load, pull-rod axles: the rod to ROCK_RodPnt, tension +"},
    {"force_drop_link", "N", Scope::Corner, "with a load, anti-roll-bar axles: the drop link, tension +"},
    {"force_spring", "N", Scope::Corner, "with a load: the spring element, tension + (carrying the car: negative)"},
    {"link_force_max", "N", Scope::Corner, "with a load: the largest |force| of the corner's links (every member but spring and damper)"},
};

constexpr std::array<std::string_view, 4> kCornerSuffix{"_fl", "_fr", "_rl", "_rr"};
constexpr std::array<std::string_view, 2> kAxleSuffix{"_front", "_rear"};

bool is_position(std::string_view column) {
  // <POINT>_<corner>_x|y|z with POINT upper-case (CHAS_..., UPRI_..., TIRE_...).
  if (column.size() < 6 || column.empty() || !(column[0] >= 'A' && column[0] <= 'Z')) return false;
  const std::string_view axis = column.substr(column.size() - 2);
  if (axis != "_x" && axis != "_y" && axis != "_z") return false;
  const std::string_view rest = column.substr(0, column.size() - 2);
  for (std::string_view s : kCornerSuffix)
    if (rest.ends_with(s)) return true;
  return false;
}
}  // namespace

std::span<const ChannelInfo> channel_registry() { return kRegistry; }

const ChannelInfo* find_channel(std::string_view name) {
  for (const ChannelInfo& c : kRegistry)
    if (c.name == name) return &c;
  return nullptr;
}

const ChannelInfo* channel_of_column(std::string_view column) {
  for (const ChannelInfo& c : kRegistry) {
    if (!column.starts_with(c.name)) continue;
    const std::string_view suffix = column.substr(c.name.size());
    switch (c.scope) {
      case Scope::Vehicle:
        if (suffix.empty()) return &c;
        break;
      case Scope::Corner:
        for (std::string_view s : kCornerSuffix)
          if (suffix == s) return &c;
        break;
      case Scope::Axle:
        for (std::string_view s : kAxleSuffix)
          if (suffix == s) return &c;
        break;
    }
  }
  return nullptr;
}

std::string_view channel_unit(std::string_view column) {
  if (const ChannelInfo* c = channel_of_column(column)) return c->unit;
  if (is_position(column)) return "mm";
  for (Motion m : kMotions)
    if (column == motion_column(m)) return m == Motion::Heave ? "mm" : "deg";
  return "";
}

}  // namespace hardpoint
