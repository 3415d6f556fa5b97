#include "kinematics/solid_axle_forces.hpp"

#include <Eigen/LU>
#include <cmath>
#include <fmt/format.h>

#include "kinematics/forces.hpp"

namespace hardpoint {

namespace {

using A = AxlePoint;

// Of the springs' 2 x 2 balance along the wheels' rates: below this relative determinant they
// cannot hold the axle's heave and roll apart (a spring at a dead point).
constexpr double kDeadSprings = 1e-9;

}  // namespace

std::string_view axle_place(Axle a, std::optional<Side> side) {
  return side ? corner_name(corner_of(a, *side)) : axle_name(a);
}

const AxleMemberForce* SolidAxleForces::member(std::string_view name, std::string_view where) const {
  for (const AxleMemberForce& f : members)
    if (f.name == name && f.where == where) return &f;
  return nullptr;
}

SolidAxleForces solid_axle_forces(const SolidAxleModel& m, const CornerInput& in, const Pose& pose,
                                  const BodyPose& body, const std::array<WheelLoad, 2>& loads) {
  SolidAxleForces out;
  const Linkage& l = m.linkage;
  const RigidPose& axle = pose.body[0];
  const Vec3 centre = axle.apply(l.reference[0]);

  // The wheels' loads on the axle as a generalised force (moment about its reference, force).
  VecN q = VecN::Zero(l.unknowns());
  for (Side s : {Side::Left, Side::Right}) {
    const std::size_t i = std::size_t(s);
    q += upright_load(l, pose, wheel_wrench(axle, m.wheel_centre[i], m.spin_axis[i], m.wheel_radius, in, body, loads[i]));
  }

  // The springs: along each wheel's rate the loads' power and the springs', -T times the
  // spring's length rate, add to zero: sum_s g_ks T_s = q . rate_k.
  const std::array<VecN, 2> rate = solid_axle_rates(m, in, pose);
  std::array<Vec3, 2> spring_end, spring_dir;  // the axle end and the direction from the chassis end to it
  Eigen::Matrix2d g;
  Eigen::Vector2d power;
  for (Side s : {Side::Left, Side::Right}) {
    const std::size_t i = std::size_t(s);
    spring_end[i] = axle.apply(m(A::AXLE_SprPnt, s));
    spring_dir[i] = (spring_end[i] - m(A::CHAS_SprPnt, s)).normalized();
  }
  for (std::size_t k = 0; k < 2; ++k) {
    power[Eigen::Index(k)] = q.dot(rate[k]);
    for (std::size_t i = 0; i < 2; ++i) {
      const Vec3 v = rate[k].head<3>().cross(spring_end[i] - centre) + rate[k].segment<3>(3);
      g(Eigen::Index(k), Eigen::Index(i)) = spring_dir[i].dot(v);
    }
  }
  if (!(std::abs(g.determinant()) > kDeadSprings * g.squaredNorm())) {
    out.problem = fmt::format("{} axle: its springs cannot hold the axle's heave and roll (their length rates are "
                              "dependent: a spring at a dead point)", axle_name(m.axle));
    return out;
  }
  const Eigen::Vector2d spring = g.partialPivLu().solve(power);
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 f = -spring[Eigen::Index(i)] * spring_dir[i];  // a tension pulls the axle end to the chassis
    q.head<3>() += (spring_end[i] - centre).cross(f);
    q.segment<3>(3) += f;
  }

  // The links and the Watt's bar's pivot take the rest: J^T lambda = q.
  VecN f;
  MatN j;
  solid_axle_residual(m, in, pose, f, &j);
  out.row = solid_axle_multipliers(m, j, q);
  for (Side s : {Side::Left, Side::Right}) out.unbalanced[std::size_t(s)] = out.row[m.ground_row(s)];

  auto pickup = [&](A p, std::string_view where, const Vec3& force_body) {
    out.pickups.push({p, where, body.rotation * force_body});
  };
  for (std::size_t k = 0; k < m.links.count; ++k) {
    const AxleLink& link = m.links.item[k];
    const Side s = link.side.value_or(Side::Left);
    const bool on_bar = link.axle_end == A::WATT_UppPnt || link.axle_end == A::WATT_LowPnt;
    const Vec3 end = pose.body[on_bar ? 1 : 0].apply(m(link.axle_end, s)), base = m(link.chassis_end, s);
    const Vec3 e = (end - base).normalized();
    const double t = out.row[Eigen::Index(k)];
    const std::string_view where = axle_place(m.axle, link.side);
    out.members.push({link.name, where, link.axle_end, link.chassis_end, t});
    pickup(link.chassis_end, where, t * e);  // a tension pulls the chassis end towards the axle
    // The Watt's bar is held by its two links and its pivot: what the links pull it by, the
    // pivot takes from the axle.
    if (on_bar) out.watt_pivot -= body.rotation * (t * e);
  }
  for (Side s : {Side::Left, Side::Right}) {
    const std::size_t i = std::size_t(s);
    const std::string_view where = axle_place(m.axle, s);
    out.members.push({"spring", where, A::AXLE_SprPnt, A::CHAS_SprPnt, spring[Eigen::Index(i)]});
    pickup(A::CHAS_SprPnt, where, spring[Eigen::Index(i)] * spring_dir[i]);
  }
  return out;
}

SolidAxleForces solid_axle_forces(const Model& model, Axle a, const SolvedCar& car, const std::array<WheelLoad, 4>& loads) {
  return solid_axle_forces(*model.solid_axle(a), ground_input(car.body), car.solid_pose[std::size_t(a)], car.body,
                           {loads[std::size_t(corner_of(a, Side::Left))], loads[std::size_t(corner_of(a, Side::Right))]});
}

}  // namespace hardpoint
