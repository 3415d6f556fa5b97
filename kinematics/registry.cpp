#include "kinematics/registry.hpp"

#include <array>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <vector>

namespace hardpoint {

namespace {
constexpr ChannelInfo kRegistry[] = {
    {.id = ChannelId::camber, .name = "camber", .unit = "deg", .scope = Scope::Corner,
     .definition = "-asin(a . z), ground frame; + top of the wheel leans outward"},
    {.id = ChannelId::camber_body, .name = "camber_body", .unit = "deg", .scope = Scope::Corner,
     .definition = "-asin(a . z_body); + top leans outward, relative to the body"},
    {.id = ChannelId::toe, .name = "toe", .unit = "deg", .scope = Scope::Corner,
     .definition = "atan2(a_x, s a_y), body frame; + toe-in"},
    {.id = ChannelId::caster, .name = "caster", .unit = "deg", .scope = Scope::Corner,
     .definition = "atan2(-k_x, k_z), side view; + top of the steering axis behind its bottom", .needs = Needs::SteeringAxis},
    {.id = ChannelId::kpi, .name = "kpi", .unit = "deg", .scope = Scope::Corner,
     .definition = "atan2(-s k_y, k_z), front view; + top of the steering axis inboard", .needs = Needs::SteeringAxis},
    {.id = ChannelId::scrub_radius, .name = "scrub_radius", .unit = "mm", .scope = Scope::Corner,
     .definition = "(CP - G) . l, G where the steering axis meets the ground; + G inboard", .needs = Needs::SteeringAxis},
    {.id = ChannelId::mechanical_trail, .name = "mechanical_trail", .unit = "mm", .scope = Scope::Corner,
     .definition = "(G - CP) . h; + G ahead of the contact patch", .needs = Needs::SteeringAxis},
    {.id = ChannelId::spindle_length, .name = "spindle_length", .unit = "mm", .scope = Scope::Corner,
     .definition = "(WC - K) . l, K the steering axis at wheel-centre height", .needs = Needs::SteeringAxis},
    {.id = ChannelId::wheel_centre_x, .name = "wheel_centre_x", .unit = "mm", .scope = Scope::Corner,
     .definition = "wheel centre x, ground frame"},
    {.id = ChannelId::wheel_centre_y, .name = "wheel_centre_y", .unit = "mm", .scope = Scope::Corner,
     .definition = "wheel centre y, ground frame"},
    {.id = ChannelId::wheel_centre_z, .name = "wheel_centre_z", .unit = "mm", .scope = Scope::Corner,
     .definition = "wheel centre z, ground frame"},
    {.id = ChannelId::contact_patch_x, .name = "contact_patch_x", .unit = "mm", .scope = Scope::Corner,
     .definition = "contact patch x, ground frame"},
    {.id = ChannelId::contact_patch_y, .name = "contact_patch_y", .unit = "mm", .scope = Scope::Corner,
     .definition = "contact patch y, ground frame"},
    {.id = ChannelId::coilover_length, .name = "coilover_length", .unit = "mm", .scope = Scope::Corner,
     .definition = "length of the spring element (coil-over; a MacPherson strut; with a rocker ROCK_SprPnt-CHAS_SprPnt; spring_on: its point-CHAS_SprPnt)", .needs = Needs::Coil},
    {.id = ChannelId::motion_ratio, .name = "motion_ratio", .unit = "-", .scope = Scope::Corner,
     .definition = "spring travel over wheel travel in bump; + the spring shortens in bump", .needs = Needs::Coil, .rates = Rates::All},
    {.id = ChannelId::wheel_rate_heave, .name = "wheel_rate_heave", .unit = "N/mm", .scope = Scope::Corner,
     .definition = "axles with spring_rate: k MR^2, the spring's rate at the wheel in heave (torsion bar: 1000 k_t (pi/180) torsion_bar_twist_rate^2), plus a third spring's share", .needs = Needs::Rate, .rates = Rates::All},
    {.id = ChannelId::wheel_rate_roll, .name = "wheel_rate_roll", .unit = "N/mm", .scope = Scope::Corner,
     .definition = "axles with spring_rate or torsion_bar_rate: the wheel rate in roll, spring (k MR^2) plus anti-roll bar", .needs = Needs::Rate, .rates = Rates::All, .both_wheels = true},
    {.id = ChannelId::anti_dive, .name = "anti_dive", .unit = "%", .scope = Scope::Corner,
     .definition = "front: eq. 9, braking, from the contact patch's side-view path", .rates = Rates::Carrier, .rear = false},
    {.id = ChannelId::anti_lift, .name = "anti_lift", .unit = "%", .scope = Scope::Corner,
     .definition = "front: eq. 10 (driving, wheel-centre path); rear: eq. 11 (braking, contact-patch path)", .rates = Rates::Carrier},
    {.id = ChannelId::anti_squat, .name = "anti_squat", .unit = "%", .scope = Scope::Corner,
     .definition = "rear: eq. 12, driving, from the wheel centre's side-view path", .rates = Rates::Carrier, .front = false},
    {.id = ChannelId::rocker_angle, .name = "rocker_angle", .unit = "deg", .scope = Scope::Corner,
     .definition = "rocker axles: rocker angle from static; + right-handed about CHAS_RocAx1->CHAS_RocAx2 (left; mirrored on the right)", .needs = Needs::Rocker},
    {.id = ChannelId::rocker_angle_rate, .name = "rocker_angle_rate", .unit = "deg/mm", .scope = Scope::Corner,
     .definition = "rocker axles: d(rocker_angle) / d(wheel travel) in bump, signed as rocker_angle", .needs = Needs::Rocker, .rates = Rates::All},
    {.id = ChannelId::rod_length, .name = "rod_length", .unit = "mm", .scope = Scope::Corner,
     .definition = "rocker axles: push/pull rod length, its outer end to ROCK_RodPnt (constant: a check)", .needs = Needs::Rocker},
    {.id = ChannelId::damper_length, .name = "damper_length", .unit = "mm", .scope = Scope::Corner,
     .definition = "rocker axles: ROCK_DmpPnt-CHAS_DmpPnt, or the spring's if no separate damper; a direct spring_on axle: the type's element", .needs = Needs::Damper},
    {.id = ChannelId::damper_motion_ratio, .name = "damper_motion_ratio", .unit = "-", .scope = Scope::Corner,
     .definition = "rocker or spring_on axles: damper travel over wheel travel in bump; + the damper shortens in bump", .needs = Needs::Damper, .rates = Rates::All},
    {.id = ChannelId::bar_arm_angle, .name = "bar_arm_angle", .unit = "deg", .scope = Scope::Corner,
     .definition = "U-bar axles: this side's bar-arm angle from static about the bar axis (towards the left bearing), both sides", .needs = Needs::UBar},
    {.id = ChannelId::torsion_bar_twist, .name = "torsion_bar_twist", .unit = "deg", .scope = Scope::Corner,
     .definition = "torsion-bar rockers: the bar's twist from static, the rocker angle (signed as rocker_angle)", .needs = Needs::TorsionBar},
    {.id = ChannelId::torsion_bar_twist_rate, .name = "torsion_bar_twist_rate", .unit = "deg/mm", .scope = Scope::Corner,
     .definition = "torsion-bar rockers: d(torsion_bar_twist) / d(wheel travel) in bump; the wheel rate is 1000 k_t (pi/180) times its square", .needs = Needs::TorsionBar, .rates = Rates::All},
    {.id = ChannelId::wheel_travel, .name = "wheel_travel", .unit = "mm", .scope = Scope::Corner,
     .definition = "solid axles: the wheel centre's rise against the body from static, along body z; + bump", .needs = Needs::SolidAxle},
    {.id = ChannelId::roll_centre_y, .name = "roll_centre_y", .unit = "mm", .scope = Scope::Axle,
     .definition = "kinematic roll centre y (from the contact patches' velocities), ground frame", .rates = Rates::Carrier},
    {.id = ChannelId::roll_centre_z, .name = "roll_centre_z", .unit = "mm", .scope = Scope::Axle,
     .definition = "kinematic roll centre z, ground frame", .rates = Rates::Carrier},
    {.id = ChannelId::roll_centre_geometric_y, .name = "roll_centre_geometric_y", .unit = "mm", .scope = Scope::Axle,
     .definition = "roll centre y by the instant-centre construction", .geometric_centre = true},
    {.id = ChannelId::roll_centre_geometric_z, .name = "roll_centre_geometric_z", .unit = "mm", .scope = Scope::Axle,
     .definition = "roll centre z by the instant-centre construction", .geometric_centre = true},
    {.id = ChannelId::track, .name = "track", .unit = "mm", .scope = Scope::Axle,
     .definition = "CP_left.y - CP_right.y"},
    {.id = ChannelId::steer_angle, .name = "steer_angle", .unit = "deg", .scope = Scope::Axle,
     .definition = "steered axles: average road-wheel angle; + left", .needs = Needs::Steering},
    {.id = ChannelId::ackerman, .name = "ackerman", .unit = "deg", .scope = Scope::Axle,
     .definition = "steered axles: inner minus outer road-wheel angle; + pro-Ackerman", .needs = Needs::Steering},
    {.id = ChannelId::steering_ratio, .name = "steering_ratio", .unit = "-", .scope = Scope::Axle,
     .definition = "steered axles: d(steering-wheel angle) / d(average road-wheel angle), eq. 47-48 as a derivative", .needs = Needs::Steering},
    {.id = ChannelId::rack_travel, .name = "rack_travel", .unit = "mm", .scope = Scope::Axle,
     .definition = "racked axles: c-factor x steer / 360, signed like the steering input", .needs = Needs::Rack},
    {.id = ChannelId::pitman_arm_angle, .name = "pitman_arm_angle", .unit = "deg", .scope = Scope::Axle,
     .definition = "Pitman-arm axles: the arm's turn, steer / box_ratio, right-handed about CHAS_PitAx1 -> CHAS_PitAx2", .needs = Needs::PitmanArm},
    {.id = ChannelId::bar_twist, .name = "bar_twist", .unit = "deg", .scope = Scope::Axle,
     .definition = "anti-roll-bar axles: U-bar, left minus right arm angle about the bar axis (towards the left bearing); T-bar, the lever's twist about CHAS_TbrPiv->TBAR_Junc; 0 in heave", .needs = Needs::Bar},
    {.id = ChannelId::bar_motion_ratio, .name = "bar_motion_ratio", .unit = "deg/mm", .scope = Scope::Axle,
     .definition = "anti-roll-bar axles: deg of twist per mm of wheel travel, left against right (z_left - z_right)", .needs = Needs::Bar, .rates = Rates::All},
    {.id = ChannelId::tbar_heave_angle, .name = "tbar_heave_angle", .unit = "deg", .scope = Scope::Axle,
     .definition = "T-bar axles: the T's rotation from static about its pivot axis; + right-handed about CHAS_TbrPiv->CHAS_TbrAxs", .needs = Needs::TBar},
    {.id = ChannelId::roll_stiffness, .name = "roll_stiffness", .unit = "N*m/deg", .scope = Scope::Axle,
     .definition = "axles with spring_rate or torsion_bar_rate: (k_roll_l + k_roll_r) track^2 / 4, rigid tyres", .needs = Needs::Rate, .rates = Rates::All, .both_wheels = true},
    {.id = ChannelId::third_spring_length, .name = "third_spring_length", .unit = "mm", .scope = Scope::Axle,
     .definition = "third-spring axles: ROCK_3rdPnt left to ROCK_3rdPnt right", .needs = Needs::ThirdSpring},
    {.id = ChannelId::third_spring_travel, .name = "third_spring_travel", .unit = "mm", .scope = Scope::Axle,
     .definition = "third-spring axles: static length minus third_spring_length; + the spring shortens", .needs = Needs::ThirdSpring},
    {.id = ChannelId::third_spring_motion_ratio, .name = "third_spring_motion_ratio", .unit = "-", .scope = Scope::Axle,
     .definition = "third-spring axles: its shortening per mm of both wheels' travel in heave, -(a_l + a_r), a = dL/dz of each side's own wheel", .needs = Needs::ThirdSpring, .rates = Rates::All},
    {.id = ChannelId::axle_roll, .name = "axle_roll", .unit = "deg", .scope = Scope::Axle,
     .definition = "solid axles: the axle's roll against the body from static; + its left end up", .needs = Needs::SolidAxle},
    {.id = ChannelId::axle_roll_steer, .name = "axle_roll_steer", .unit = "deg/deg", .scope = Scope::Axle,
     .definition = "solid axles: its yaw over its roll against the body as the wheels move oppositely; + turns left as the left end rises", .needs = Needs::SolidAxle, .rates = Rates::All},
    {.id = ChannelId::axle_lateral_shift, .name = "axle_lateral_shift", .unit = "mm", .scope = Scope::Axle,
     .definition = "solid axles: the axle centre's y against the body from static (the Panhard rod's or Watt's linkage's sideways movement); + left", .needs = Needs::SolidAxle},
    {.id = ChannelId::pinion_angle, .name = "pinion_angle", .unit = "deg", .scope = Scope::Axle,
     .definition = "solid axles: the axle's pitch against the body from static; + its front (the pinion) rises", .needs = Needs::SolidAxle},
    {.id = ChannelId::roll_axis_z, .name = "roll_axis_z", .unit = "mm", .scope = Scope::Axle,
     .definition = "solid axles: height where the axle's roll axis against the body (wheels moving oppositely) crosses the axle centre's y-z plane", .needs = Needs::SolidAxle, .rates = Rates::All},
    {.id = ChannelId::axle_anti_squat, .name = "axle_anti_squat", .unit = "%", .scope = Scope::Axle,
     .definition = "solid axles: eq. 12 with the contact patch's side-view path in heave (the axle takes the drive torque); front: anti-lift under drive", .needs = Needs::SolidAxle, .rates = Rates::All},
    {.id = ChannelId::link_bind, .name = "link_bind", .unit = "mm", .scope = Scope::Axle,
     .definition = "solid axles: the largest link-length error of the least-squares pose (redundant links; 0 otherwise)", .needs = Needs::SolidAxle},
    {.id = ChannelId::wheelbase_left, .name = "wheelbase_left", .unit = "mm", .scope = Scope::Vehicle,
     .definition = "front minus rear contact patch x, left side", .side = Side::Left},
    {.id = ChannelId::wheelbase_right, .name = "wheelbase_right", .unit = "mm", .scope = Scope::Vehicle,
     .definition = "front minus rear contact patch x, right side", .side = Side::Right},
    {.id = ChannelId::pitch_centre_x_left, .name = "pitch_centre_x_left", .unit = "mm", .scope = Scope::Vehicle,
     .definition = "side-view pitch centre x, left side: where the front and rear contact patches' side-view lines meet", .rates = Rates::Carrier, .pitch_centre = true, .side = Side::Left},
    {.id = ChannelId::pitch_centre_z_left, .name = "pitch_centre_z_left", .unit = "mm", .scope = Scope::Vehicle,
     .definition = "side-view pitch centre z, left side", .rates = Rates::Carrier, .pitch_centre = true, .side = Side::Left},
    {.id = ChannelId::pitch_centre_x_right, .name = "pitch_centre_x_right", .unit = "mm", .scope = Scope::Vehicle,
     .definition = "side-view pitch centre x, right side", .rates = Rates::Carrier, .pitch_centre = true, .side = Side::Right},
    {.id = ChannelId::pitch_centre_z_right, .name = "pitch_centre_z_right", .unit = "mm", .scope = Scope::Vehicle,
     .definition = "side-view pitch centre z, right side", .rates = Rates::Carrier, .pitch_centre = true, .side = Side::Right},
    // Under a sweep's load (docs/forces.md), per corner after the vehicle's: each member of the
    // corner (forces.hpp CornerStatics, in its order) then the largest link force.
    {.id = ChannelId::force_lower_front_leg, .name = "force_lower_front_leg", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load: the lower A-arm's front leg UPRI_LowPnt-CHAS_LowFor, tension +", .needs = Needs::Load, .member = "lower_front_leg"},
    {.id = ChannelId::force_lower_rear_leg, .name = "force_lower_rear_leg", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load: the lower A-arm's rear leg UPRI_LowPnt-CHAS_LowAft, tension +", .needs = Needs::Load, .member = "lower_rear_leg"},
    {.id = ChannelId::force_upper_front_leg, .name = "force_upper_front_leg", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, double A-arm: the upper front leg UPRI_UppPnt-CHAS_UppFor, tension +", .needs = Needs::Load, .member = "upper_front_leg"},
    {.id = ChannelId::force_upper_rear_leg, .name = "force_upper_rear_leg", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, double A-arm: the upper rear leg UPRI_UppPnt-CHAS_UppAft, tension +", .needs = Needs::Load, .member = "upper_rear_leg"},
    {.id = ChannelId::force_lower_front_link, .name = "force_lower_front_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, five-link: the link UPRI_LowFor-CHAS_LowFor, tension +", .needs = Needs::Load, .member = "lower_front_link"},
    {.id = ChannelId::force_lower_rear_link, .name = "force_lower_rear_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, five-link: the link UPRI_LowAft-CHAS_LowAft, tension +", .needs = Needs::Load, .member = "lower_rear_link"},
    {.id = ChannelId::force_upper_front_link, .name = "force_upper_front_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, five-link: the link UPRI_UppFor-CHAS_UppFor, tension +", .needs = Needs::Load, .member = "upper_front_link"},
    {.id = ChannelId::force_upper_rear_link, .name = "force_upper_rear_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, five-link: the link UPRI_UppAft-CHAS_UppAft, tension +", .needs = Needs::Load, .member = "upper_rear_link"},
    {.id = ChannelId::force_tie_rod, .name = "force_tie_rod", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, racked axles: the tie rod UPRI_TiePnt-CHAS_TiePnt, tension +", .needs = Needs::Load, .member = "tie_rod"},
    {.id = ChannelId::force_toe_link, .name = "force_toe_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, fixed steering: the toe link UPRI_TiePnt-CHAS_TiePnt, tension +", .needs = Needs::Load, .member = "toe_link"},
    {.id = ChannelId::force_push_rod, .name = "force_push_rod", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, push-rod axles: the rod to ROCK_RodPnt, tension +", .needs = Needs::Load, .member = "push_rod"},
    {.id = ChannelId::force_pull_rod, .name = "force_pull_rod", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, pull-rod axles: the rod to ROCK_RodPnt, tension +", .needs = Needs::Load, .member = "pull_rod"},
    {.id = ChannelId::force_drop_link, .name = "force_drop_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, anti-roll-bar axles: the drop link, tension +", .needs = Needs::Load, .member = "drop_link"},
    {.id = ChannelId::force_spring, .name = "force_spring", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load: the spring element, tension + (carrying the car: negative)", .needs = Needs::Load, .member = "spring"},
    {.id = ChannelId::link_force_max, .name = "link_force_max", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load: the largest |force| of the corner's links (every member but spring and damper)", .needs = Needs::Load},
    // A solid axle's members under a load (solid_axle_forces.hpp): a side's per wheel, one across
    // the car per axle; its springs are force_spring and link_force_max a wheel's side's and the
    // central links.
    {.id = ChannelId::force_lower_link, .name = "force_lower_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, solid axles: the lower link AXLE_LowLnk-CHAS_LowLnk, tension +", .needs = Needs::Load, .member = "lower_link"},
    {.id = ChannelId::force_upper_link, .name = "force_upper_link", .unit = "N", .scope = Scope::Corner,
     .definition = "with a load, four-link solid axles: the upper link AXLE_UppLnk-CHAS_UppLnk, tension +", .needs = Needs::Load, .member = "upper_link"},
    {.id = ChannelId::force_central_upper_link, .name = "force_central_upper_link", .unit = "N", .scope = Scope::Axle,
     .definition = "with a load, three-link solid axles: the upper link AXLE_UppLnk-CHAS_UppLnk, tension +", .needs = Needs::Load},
    {.id = ChannelId::force_panhard_rod, .name = "force_panhard_rod", .unit = "N", .scope = Scope::Axle,
     .definition = "with a load, solid axles: the Panhard rod AXLE_PanPnt-CHAS_PanPnt, tension +", .needs = Needs::Load, .member = "panhard_rod"},
    {.id = ChannelId::force_watt_upper_link, .name = "force_watt_upper_link", .unit = "N", .scope = Scope::Axle,
     .definition = "with a load, solid axles: the Watt's linkage's upper link WATT_UppPnt-CHAS_WatUpp, tension +", .needs = Needs::Load, .member = "watt_upper_link"},
    {.id = ChannelId::force_watt_lower_link, .name = "force_watt_lower_link", .unit = "N", .scope = Scope::Axle,
     .definition = "with a load, solid axles: the Watt's linkage's lower link WATT_LowPnt-CHAS_WatLow, tension +", .needs = Needs::Load, .member = "watt_lower_link"},
    // The K&C rig's summary sheet (kc_rig.hpp, docs/forces.md): central differences over the
    // first steps either side of the design position, the compliant car on the rig's pads.
    {.id = ChannelId::kc_bump_steer, .name = "kc_bump_steer", .unit = "deg/mm", .scope = Scope::Corner,
     .definition = "toe change per mm of wheel travel (wheel centre z) in bump", .kc = true},
    {.id = ChannelId::kc_bump_camber, .name = "kc_bump_camber", .unit = "deg/mm", .scope = Scope::Corner,
     .definition = "camber change per mm of wheel travel in bump", .kc = true},
    {.id = ChannelId::kc_wheel_rate, .name = "kc_wheel_rate", .unit = "N/mm", .scope = Scope::Corner,
     .definition = "pad force per mm of wheel travel in bump (the spring through the linkage)", .kc = true},
    {.id = ChannelId::kc_ride_rate, .name = "kc_ride_rate", .unit = "N/mm", .scope = Scope::Corner,
     .definition = "pad force per mm of pad travel in bump (the wheel rate and the tyre in series)", .kc = true},
    {.id = ChannelId::kc_roll_steer, .name = "kc_roll_steer", .unit = "deg/deg", .scope = Scope::Corner,
     .definition = "toe change per deg of body roll", .kc = true},
    {.id = ChannelId::kc_roll_camber, .name = "kc_roll_camber", .unit = "deg/deg", .scope = Scope::Corner,
     .definition = "camber (to the ground) change per deg of body roll", .kc = true},
    {.id = ChannelId::kc_lateral_steer, .name = "kc_lateral_steer", .unit = "deg/kN", .scope = Scope::Corner,
     .definition = "toe change per kN of lateral force at the contact patch toward the centre line, in phase", .kc = true},
    {.id = ChannelId::kc_lateral_camber, .name = "kc_lateral_camber", .unit = "deg/kN", .scope = Scope::Corner,
     .definition = "camber change per kN of lateral force toward the centre line, in phase", .kc = true},
    {.id = ChannelId::kc_lateral_stiffness, .name = "kc_lateral_stiffness", .unit = "N/mm", .scope = Scope::Corner,
     .definition = "lateral force per mm of the contact patch's lateral move (with the tyre's give), in phase", .kc = true},
    {.id = ChannelId::kc_opposed_lateral_steer, .name = "kc_opposed_lateral_steer", .unit = "deg/kN", .scope = Scope::Corner,
     .definition = "toe change per kN of lateral force toward the centre line, the two sides in opposition", .kc = true},
    {.id = ChannelId::kc_opposed_lateral_camber, .name = "kc_opposed_lateral_camber", .unit = "deg/kN", .scope = Scope::Corner,
     .definition = "camber change per kN of lateral force toward the centre line, in opposition", .kc = true},
    {.id = ChannelId::kc_opposed_lateral_stiffness, .name = "kc_opposed_lateral_stiffness", .unit = "N/mm", .scope = Scope::Corner,
     .definition = "lateral stiffness at the contact patch (with the tyre), in opposition", .kc = true},
    {.id = ChannelId::kc_braking_steer, .name = "kc_braking_steer", .unit = "deg/kN", .scope = Scope::Corner,
     .definition = "toe change per kN of Fx at the contact patch (negative Fx: braking)", .kc = true},
    {.id = ChannelId::kc_braking_recession, .name = "kc_braking_recession", .unit = "mm/kN", .scope = Scope::Corner,
     .definition = "wheel centre x move per kN of Fx at the contact patch", .kc = true},
    {.id = ChannelId::kc_traction_steer, .name = "kc_traction_steer", .unit = "deg/kN", .scope = Scope::Corner,
     .definition = "toe change per kN of Fx at the wheel centre", .kc = true},
    {.id = ChannelId::kc_traction_recession, .name = "kc_traction_recession", .unit = "mm/kN", .scope = Scope::Corner,
     .definition = "wheel centre x move per kN of Fx at the wheel centre", .kc = true},
    {.id = ChannelId::kc_aligning_steer, .name = "kc_aligning_steer", .unit = "deg/(100 N*m)", .scope = Scope::Corner,
     .definition = "toe change per 100 N m of aligning moment Mz", .kc = true},
    {.id = ChannelId::kc_roll_stiffness, .name = "kc_roll_stiffness", .unit = "N*m/deg", .scope = Scope::Axle,
     .definition = "roll moment of the pads' forces per deg of roll, with the tyres", .kc = true},
    {.id = ChannelId::kc_steering_ratio, .name = "kc_steering_ratio", .unit = "-", .scope = Scope::Axle,
     .definition = "racked axles: steering-wheel deg per deg of the average road-wheel angle at centre", .needs = Needs::Rack, .kc = true},
};
constexpr bool indexed_by_id() {
  for (std::size_t i = 0; i < std::size(kRegistry); ++i)
    if (std::size_t(kRegistry[i].id) != i) return false;
  return std::size(kRegistry) == kChannelCount;
}
static_assert(indexed_by_id(), "kRegistry lists every ChannelId once, in the enum's order");

constexpr std::array<std::string_view, 3> kXyz{"x", "y", "z"};

// The columns a channel has: per corner, per axle, or the vehicle's one.
template <class F>
void for_each_channel_column(const ChannelInfo& c, F&& f) {
  Column col{Column::Kind::Channel};
  col.channel = c.id;
  if (c.scope == Scope::Corner)
    for (Corner k : kCorners) {
      col.corner = k;
      f(col);
    }
  else if (c.scope == Scope::Axle)
    for (Axle a : kAxles) {
      col.axle = a;
      f(col);
    }
  else
    f(col);
}
}  // namespace

std::span<const ChannelInfo> channel_registry() { return kRegistry; }

const ChannelInfo& channel_info(ChannelId id) { return kRegistry[std::size_t(id)]; }

const ChannelInfo* find_channel(std::string_view name) {
  for (const ChannelInfo& c : kRegistry)
    if (c.name == name) return &c;
  return nullptr;
}

const ChannelInfo* member_channel(std::string_view member) {
  for (const ChannelInfo& c : kRegistry)
    if (!c.member.empty() && c.member == member) return &c;
  return nullptr;
}

bool Column::operator==(const Column& o) const {
  if (kind != o.kind) return false;
  switch (kind) {
    case Kind::Input: return input == o.input;
    case Kind::Channel:
      return channel == o.channel && (info().scope != Scope::Corner || corner == o.corner) &&
             (info().scope != Scope::Axle || axle == o.axle);
    case Kind::Position:
      return corner == o.corner && locus == o.locus && (locus != Locus::Point || point.name == o.point.name) && xyz == o.xyz;
  }
  return false;
}

std::string position_key(const Column& c) {
  constexpr std::array<std::string_view, 3> loci{"", "TIRE_WheelCentre", "TIRE_ContactPatch"};
  const std::string_view point = c.locus == Column::Locus::Point ? c.point.name : loci[std::size_t(c.locus)];
  return fmt::format("{}_{}", point, corner_name(c.corner));
}

std::string column_name(const Column& c) {
  switch (c.kind) {
    case Column::Kind::Input: return std::string(motion_column(c.input));
    case Column::Kind::Channel: {
      const ChannelInfo& info = c.info();
      if (info.scope == Scope::Corner) return fmt::format("{}_{}", info.name, corner_name(c.corner));
      if (info.scope == Scope::Axle) return fmt::format("{}_{}", info.name, axle_name(c.axle));
      return std::string(info.name);
    }
    case Column::Kind::Position: return fmt::format("{}_{}", position_key(c), kXyz[std::size_t(c.xyz)]);
  }
  return {};
}

std::string_view column_unit(const Column& c) {
  switch (c.kind) {
    case Column::Kind::Input: return c.input == Motion::Heave ? "mm" : "deg";
    case Column::Kind::Channel: return c.info().unit;
    case Column::Kind::Position: return "mm";
  }
  return "";
}

std::optional<Column> find_column(std::string_view name) {
  std::optional<Column> found;
  auto match = [&](const Column& col) {
    if (!found && column_name(col) == name) found = col;
  };
  for (Motion m : kMotions) match({Column::Kind::Input, m});
  for (const ChannelInfo& c : kRegistry) for_each_channel_column(c, match);
  Column p{Column::Kind::Position};
  for (p.corner = Corner::FL; !found && int(p.corner) < 4; p.corner = Corner(int(p.corner) + 1))
    for (p.xyz = 0; p.xyz < 3; ++p.xyz) {
      p.locus = Column::Locus::Point;
      for (const TypePoint& t : template_points()) {
        p.point = t;
        match(p);
      }
      p.point = {};
      for (Column::Locus l : {Column::Locus::WheelCentre, Column::Locus::ContactPatch}) {
        p.locus = l;
        match(p);
      }
    }
  return found;
}

std::string channel_column_patterns() {
  std::vector<std::string> known;
  for (const ChannelInfo& c : kRegistry)
    known.push_back(fmt::format("{}{}", c.name, c.scope == Scope::Corner ? "_fl|fr|rl|rr" : c.scope == Scope::Axle ? "_front|rear" : ""));
  return fmt::format("{}", fmt::join(known, ", "));
}

}  // namespace hardpoint
