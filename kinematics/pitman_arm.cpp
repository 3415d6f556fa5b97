#include "kinematics/pitman_arm.hpp"

#include <cmath>

#include "kinematics/rocker.hpp"

namespace hardpoint {

namespace {
using P = PitmanPoint;

// Where `p` goes turned by `angle` about the axis through `pivot`, as a displacement: exactly
// zero at angle zero.
Vec3 turn_by(const Vec3& pivot, const Vec3& axis, double angle, const Vec3& p) {
  const Vec3 r = p - pivot;
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix() * r - r;
}
}  // namespace

Vec3 SteeringLink::moved(const Vec3& p) const { return pose.rotation * p + pose.translation - p; }

std::optional<SteeringLink> solve_pitman_arm(const PitmanArm& p, double angle, double* misfit) {
  const Vec3 &a = p.pitman_axis, &b = p.idler_axis;
  SteeringLink s;
  s.joint = p[P::PITM_LnkPnt] + turn_by(p[P::CHAS_PitAx1], a, angle, p[P::PITM_LnkPnt]);
  Vec3 idler_end = p[P::IDLR_LnkPnt];
  // At the design position the linkage is its static self to the last bit (so that an axle at
  // zero steer mirrors exactly).
  if (angle != 0) {
    const std::optional<double> phi =
        link_angle(p[P::CHAS_IdlAx1], b, p[P::IDLR_LnkPnt], s.joint, p.link_length, 0.0);
    if (!phi) {
      if (misfit) *misfit = link_misfit(p[P::CHAS_IdlAx1], b, p[P::IDLR_LnkPnt], s.joint, p.link_length);
      return std::nullopt;
    }
    s.idler_angle = *phi;
    idler_end += turn_by(p[P::CHAS_IdlAx1], b, *phi, p[P::IDLR_LnkPnt]);
    // The link turned from its static line onto the new one, then about that line by psi until
    // its pin is normal to the arm's again: with c the turned pin and w = d x c, the pin at psi is
    // c cos psi + w sin psi, normal to a where tan psi = -c.a / w.a; of the two roots the one
    // nearest zero (the other flips the joint).
    const Vec3 d0 = (p[P::IDLR_LnkPnt] - p[P::PITM_LnkPnt]).normalized();
    const Vec3 d = (idler_end - s.joint).normalized();
    const Eigen::Quaterniond onto = Eigen::Quaterniond::FromTwoVectors(d0, d);
    const Vec3 c = onto * p.link_pin, w = d.cross(c);
    const double psi = std::atan(-c.dot(a) / w.dot(a));
    s.pose.rotation = (Eigen::Quaterniond(Eigen::AngleAxisd(psi, d)) * onto).normalized();
    s.pose.translation = s.joint - s.pose.rotation * p[P::PITM_LnkPnt];
  }
  // Rates per rad of the arm. The joint moves at a x r; the idler arm turns so that the link's
  // length is kept, D.(idler end's velocity - joint's) = 0 with D the link; the link's angular
  // velocity is the one normal to D that carries its ends, plus the spin lambda about D that
  // keeps the pins normal, d(c.a)/dt = omega.(c x a) = 0 (a does not turn: it is the arm's axis).
  s.joint_rate = a.cross(s.joint - p[P::CHAS_PitAx1]);
  const Vec3 D = idler_end - s.joint, swing = b.cross(idler_end - p[P::CHAS_IdlAx1]);
  const Vec3 idler_rate = (D.dot(s.joint_rate) / D.dot(swing)) * swing;
  const Vec3 normal = D.cross(idler_rate - s.joint_rate) / D.squaredNorm();
  const Vec3 ca = (s.pose.rotation * p.link_pin).cross(a), along = D.normalized();
  s.omega = normal - (normal.dot(ca) / along.dot(ca)) * along;
  return s;
}

}  // namespace hardpoint
