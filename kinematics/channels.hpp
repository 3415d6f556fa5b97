#pragma once
// Output channels: what engineers read off a solved position (docs/channels.md defines each).
// All positions are in the ground frame (ISO 8855, ground z = 0), mm; angles in degrees.
#include <functional>
#include <string>
#include <vector>

#include "kinematics/motion.hpp"
#include "kinematics/registry.hpp"
#include "kinematics/solid_axle.hpp"
#include "kinematics/solver.hpp"

namespace hardpoint {

// One solved corner in the ground frame, with the velocities of its wheel carrier per mm of
// bump (ground rising towards the body, body fixed), from the solve's Jacobian.
struct CornerGeometry {
  std::array<Vec3, kPointCount> point;   // indexed by Point; the corner type's points only
  Vec3 wheel_centre, contact, spin_axis; // spin_axis unit, outward
  Vec3 body_up, body_forward;            // body z and x axes, in the ground frame
  Vec3 contact_rate, centre_rate;        // bump velocities of the carrier at those points
  double coil_rate = 0;                  // d(spring length)/d(bump)
  double damper_rate = 0;                // d(damper length)/d(bump)
  double centre_rise_rate = 0;           // d(wheel centre along body z)/d(bump)
  double rocker_angle = 0, bar_angle = 0;  // rad from static about their axes (rocker.hpp)
  double rocker_rate = 0, bar_rate = 0;  // d(rocker_angle)/d(bump), d(bar_angle)/d(bump)
  // T-bar: bar_angle and bar_rate are set per axle (tbar.hpp), and its points; this is the
  // drop link's lower end's bump velocity, which the T-bar's rates need.
  Vec3 bar_point_rate = Vec3::Zero();
  double tbar_heave_rate = 0;  // T-bar axles: d(the T's heave angle, rad)/d(bump) of this wheel (tbar.hpp)
  Vec3 third_point_rate = Vec3::Zero();  // ROCK_3rdPnt's bump velocity (a third spring's end)
  const Vec3& operator[](Point p) const { return point[std::size_t(p)]; }
};

// Which of CornerGeometry's rates to compute (Rates, registry.hpp; the others are left 0):
// none, the carrier's bump velocities (contact_rate, centre_rate, centre_rise_rate, from the
// report's bump rate), or also the elements' (coil_rate, damper_rate, bar_rate,
// bar_point_rate: point velocities).
// `solved` is the solve's report at `pose` (its Jacobian factors give the rates).
CornerGeometry corner_geometry(const CornerModel& m, const CornerInput& in, const Pose& pose,
                               const BodyPose& body, const SolveReport& solved, Rates rates = Rates::All);

// Toe in the body frame, deg, positive toe-in on both sides (needs only the pose).
double toe_deg(const CornerModel& m, const Pose& pose);
// d(toe_deg)/d(rack travel), deg/mm, at a solved pose (`solved` its report): the upright's
// turn rate -J^-1 d(residual)/d(rack) put through toe_deg's derivative.
double toe_rack_rate(const CornerModel& m, const CornerInput& in, const Pose& pose, const SolveReport& solved);

struct CornerChannels {
  double camber, camber_body, toe, caster, kpi, scrub_radius, mechanical_trail, spindle_length;
  double wheel_centre_x, wheel_centre_y, wheel_centre_z, contact_patch_x, contact_patch_y;
  double coilover_length, motion_ratio;
  double wheel_rate_heave, wheel_rate_roll;  // N/mm, with the axle's spring_rate or torsion_bar_rate
  // Axles with a rocker.
  double rocker_angle, rocker_angle_rate, rod_length, damper_length, damper_motion_ratio;
  double bar_arm_angle;  // an axle with a U-bar
  double torsion_bar_twist, torsion_bar_twist_rate;  // a torsion bar on the rocker axis
  // Front: anti-dive (braking, eq. 9) and anti-lift (driving, eq. 10); rear: anti-lift
  // (braking, eq. 11) and anti-squat (driving, eq. 12). The other is 0.
  double anti_dive, anti_lift, anti_squat;
};
CornerChannels corner_channels(const Model& model, const CornerModel& m, const CornerGeometry& g,
                               double toe);

struct AxleChannels {
  double roll_centre_y, roll_centre_z, roll_centre_geometric_y, roll_centre_geometric_z, track;
  // Steering, for an axle with a rack or a Pitman arm.
  double steer_angle, ackerman, steering_ratio, rack_travel, pitman_arm_angle;
  double roll_stiffness;  // N*m/deg, with the axle's spring_rate (roll_stiffness())
  // An axle with an anti-roll bar.
  double bar_twist, bar_motion_ratio;
  double tbar_heave_angle;  // a T-bar's rotation about its pivot axis, deg
  // A third spring: its length (mm), its travel from static (mm, + shorter) and its travel
  // per mm of both wheels' travel in heave.
  double third_spring_length, third_spring_travel, third_spring_motion_ratio;
};
// Without `geometric` the geometric roll centre (two instant-centre constructions) is left 0.
AxleChannels axle_channels(const AxleLayout& layout, const CornerGeometry& left,
                           const CornerGeometry& right, double toe_left, double toe_right,
                           bool geometric = true);
// Where the lines through the two contact patches normal to their bump velocities (the
// carriers' velocities there) meet, (horizontal, z) in the view whose horizontal axis is u:
// 1, the front view (an axle's kinematic roll centre, y and z); 0, the side view (a side's
// pitch centre, x and z, from its front and rear wheels). Coincident lines give the point
// midway between the patches; parallel ones a point at infinity.
std::pair<double, double> kinematic_centre(const CornerGeometry& a, const CornerGeometry& b, int u);
// An axle's roll stiffness, N*m/deg, from its wheels' rates in roll (N/mm) and its track (mm):
// a small roll angle phi moves each wheel track/2 * phi, so M = (k_l + k_r) (track/2)^2 phi.
double roll_stiffness(double rate_left, double rate_right, double track);
// Adds an anti-roll bar's share (stiffness in N m/deg of twist) to both corners' wheel_rate_roll.
void add_bar_roll_rates(double stiffness, const CornerGeometry& left, const CornerGeometry& right,
                        CornerChannels& l, CornerChannels& r);
// A third spring's length and d(length)/d(wheel travel) of each side's own wheel (a_l, a_r):
// its ends are both corners' ROCK_3rdPnt.
struct ThirdSpringState {
  double length, left, right;
};
ThirdSpringState third_spring_state(const CornerGeometry& left, const CornerGeometry& right);
// Adds a third spring's share (rate k, N/mm) to both corners' wheel rates: it stores
// U = k (a_l z_l + a_r z_r)^2 / 2, so in heave (z_l = z_r) the left wheel's rate gains
// k a_l (a_l + a_r) and in roll (z_r = -z_l) k a_l (a_l - a_r); likewise on the right.
void add_third_spring_rates(double rate, const ThirdSpringState& s, CornerChannels& l, CornerChannels& r);
// The same for a third spring from a T-bar's shaft to the chassis, `ends` its static TBAR_3rdPnt
// and CHAS_3rdPnt (body frame): the shaft's end turns with the T's heave about its pivot axis, at
// the rates per wheel that the axle's T-bar solve has put into both geometries (tbar_heave_rate).
ThirdSpringState tbar_third_spring_state(const TBar& t, double heave, const std::array<Vec3, 2>& ends,
                                         const CornerGeometry& left, const CornerGeometry& right);
// Average road-wheel angle (positive left) and Ackerman (inner minus outer) from the toes.
double average_steer_deg(double toe_left, double toe_right);

// The most members a corner has (forces.hpp CornerStatics): legs, tie rod, rod, drop link,
// spring, damper.
inline constexpr std::size_t kMaxMembers = 10;
// A solid axle's (solid_axle_forces.hpp SolidAxleForces): its links and its two springs.
inline constexpr std::size_t kMaxAxleMembers = 8;

struct StepChannels {
  std::array<CornerChannels, 4> corner;
  std::array<AxleChannels, 2> axle;
  double wheelbase_left, wheelbase_right;
  std::array<std::pair<double, double>, 2> pitch_centre;  // by side: (x, z), kinematic_centre(front, rear, 0)
  // Under a sweep's load: each corner's member forces (N, tension +) in CornerStatics order, and
  // the largest size of a link's (every member but the spring and damper).
  std::array<std::array<double, kMaxMembers>, 4> member_force;
  std::array<double, 4> link_force_max;
  std::array<SolidAxleChannels, 2> solid;  // by axle, a solid axle's
  std::array<std::array<double, kMaxAxleMembers>, 2> solid_force;  // under a load, by axle: its members' (N)
};

// The corners' geometry of one step, by corner; null for a corner no kept column reads.
using StepGeometry = std::array<const CornerGeometry*, 4>;
// Reads one column's value from a step's channels and geometry.
using ColumnValue = std::function<double(const StepChannels&, const StepGeometry&)>;

// The column layout of a sweep: the first column is the swept input, then every channel,
// then (with positions) every point's coordinates. With a selection, only the selected
// columns, and only the corners (and steering ratios' toe rates) they need are computed.
struct ChannelLayout {
  std::vector<Column> ids;          // what each column holds (registry.hpp)
  std::vector<std::string> columns; // their names, column_name(ids[i]): the CSV header
  bool positions = false;
  std::array<bool, 2> present{};   // axles the model has
  std::array<bool, 2> steering{};  // axles whose steering columns exist (a rack or a Pitman arm)
  std::array<bool, 2> pitman_arm{};  // axles steered by a Pitman arm
  std::array<bool, 2> rates{};     // axles whose rate columns exist (a spring_rate or torsion_bar_rate)
  std::array<AxleLayout, 2> axle{};  // per axle: whose points the positions list, rocker, bar
  std::vector<std::string> selection;  // as given to make(); empty: every column
  std::vector<char> kept;              // per column of the full layout (input excluded)
  std::array<bool, 4> corner_needed{};  // corners some kept column reads
  std::array<bool, 2> steering_ratio{}; // axles whose steering_ratio column is kept
  // What the kept columns read beyond the corners' geometry: corner_channels() of a corner (its
  // own corner columns, its axle's roll_stiffness, both wheel_rate_roll of an axle with a bar),
  // an axle's axle_channels() and its geometric roll centre, a side's pitch centre.
  std::array<bool, 4> corner_channels{};
  std::array<bool, 2> axle_channels{}, geometric_centre{}, pitch_centre{};
  std::array<Rates, 4> corner_rates{};  // the rates of each corner's geometry that are read
  // Solid axles (solid_axle.hpp: not corners, so not `present`), and those a kept column reads.
  std::array<bool, 2> solid{}, solid_needed{};
  // With a load (SweepOptions::load): each axle's members with a force channel, in CornerStatics
  // order (a damper, quasi-static, has none), and the axles whose forces a kept column reads
  // (both corners solved).
  struct MemberColumn {
    ChannelId channel;
    std::size_t index;  // into CornerStatics::members and StepChannels::member_force
  };
  bool forces = false;
  std::array<std::vector<MemberColumn>, 2> members;
  // A solid axle's members (SolidAxleForces order): a side's column per wheel, or the axle's.
  struct AxleMemberColumn {
    ChannelId channel;
    std::optional<Side> side;
    std::size_t index;  // into StepChannels::solid_force
  };
  std::array<std::vector<AxleMemberColumn>, 2> solid_members;
  std::array<bool, 2> axle_forces{};
  std::vector<ColumnValue> values;      // per kept column after the input, in order (write_row)
  // The K&C rig's summary (make_kc): the columns are the rig's gradients the model has (their
  // values empty: KcResult::value fills them), after an input column that holds 0.
  bool kc = false;
  // Throws std::invalid_argument for a selected name that is not a column of this layout.
  static ChannelLayout make(const Model& model, Motion swept, bool positions,
                            const std::vector<std::string>& selection = {}, bool forces = false);
  static ChannelLayout make_kc(const Model& model, const std::vector<std::string>& selection = {});
  std::optional<std::size_t> find(std::string_view column) const;
  std::optional<std::size_t> find(const Column& column) const;

 private:
  static ChannelLayout build(const Model& model, Motion swept, bool positions,
                             const std::vector<std::string>& selection, bool forces, bool kc);
};
// Writes one row in the layout's order (values.size() == layout.columns.size()).
void write_row(const ChannelLayout& layout, double input, const StepChannels& ch,
               const StepGeometry& geometry, double* values);

}  // namespace hardpoint
