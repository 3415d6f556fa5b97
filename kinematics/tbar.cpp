#include "kinematics/tbar.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "kinematics/channels.hpp"

namespace hardpoint {

namespace {

constexpr int kTBarIterations = 30;
constexpr double kTBarMaxStep = 0.2;  // rad per iteration: keeps Newton on the assembled branch
// |det J| below this times the product of its rows' norms: the T is at a dead point.
constexpr double kTBarSingular = 1e-9;

Eigen::Matrix3d rotation(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

// The T-bar's 2x2 Jacobian is regular enough to invert.
bool regular(const Eigen::Matrix2d& j) {
  return std::abs(j.determinant()) > kTBarSingular * j.row(0).norm() * j.row(1).norm();
}

}  // namespace

Vec3 tbar_point(const TBar& t, const TBarPose& pose, const Vec3& p) {
  return t.pivot + rotation(pose.heave, t.axis) * (rotation(pose.twist, t.shaft) * (p - t.pivot));
}

Eigen::Vector2d tbar_residual(const TBar& t, const TBarPose& pose, const std::array<Vec3, 2>& lower,
                              Eigen::Matrix2d* jacobian) {
  const Vec3 shaft = rotation(pose.heave, t.axis) * t.shaft;  // the shaft's axis now, through the pivot
  Eigen::Vector2d f;
  for (int i = 0; i < 2; ++i) {
    const Vec3 x = tbar_point(t, pose, t.end[i]);
    const Vec3 d = x - lower[i];
    f[i] = d.norm() - t.length[i];
    if (!jacobian) continue;
    // The end moves by axis x r per unit heave and by shaft x r per unit twist.
    const Vec3 u = d / d.norm(), r = x - t.pivot;
    (*jacobian)(i, 0) = u.dot(t.axis.cross(r));
    (*jacobian)(i, 1) = u.dot(shaft.cross(r));
  }
  return f;
}

std::optional<TBarPose> solve_tbar(const TBar& t, const std::array<Vec3, 2>& lower, TBarPose pose,
                                   Eigen::Vector2d* misfit) {
  double nearest = HUGE_VAL;
  for (int k = 0; k <= kTBarIterations; ++k) {
    Eigen::Matrix2d j;
    const Eigen::Vector2d f = tbar_residual(t, pose, lower, &j);
    if (!f.allFinite()) return std::nullopt;
    if (misfit && f.cwiseAbs().maxCoeff() < nearest) {
      nearest = f.cwiseAbs().maxCoeff();
      *misfit = -f;
    }
    if (f.cwiseAbs().maxCoeff() < kTBarTolerance) return pose;
    if (k == kTBarIterations || !regular(j)) return std::nullopt;
    Eigen::Vector2d step = -j.inverse() * f;
    if (const double big = step.cwiseAbs().maxCoeff(); big > kTBarMaxStep) step *= kTBarMaxStep / big;
    pose.heave += step[0];
    pose.twist += step[1];
  }
  return std::nullopt;
}

bool solve_axle_tbar(const TBar& t, const BodyPose& body, TBarPose& pose, CornerGeometry& left,
                     CornerGeometry& right, Eigen::Vector2d& misfit) {
  const BodyPose to_body = body.inverse();
  const std::array<CornerGeometry*, 2> side{&left, &right};
  std::array<Vec3, 2> lower;
  for (int i = 0; i < 2; ++i) lower[i] = to_body.to_ground((*side[i])[t.lower]);
  misfit.setZero();
  const std::optional<TBarPose> solved = solve_tbar(t, lower, pose, &misfit);
  if (!solved) return false;
  misfit.setZero();
  // Rates: J d(heave, twist) = (u_i . v_i dz_i), v_i the velocity of side i's lower end per
  // mm of its own bump, u_i its drop link's unit vector.
  Eigen::Matrix2d j;
  tbar_residual(t, *solved, lower, &j);
  if (!regular(j)) return false;  // assembled at a dead point: no rates
  pose = *solved;
  const Eigen::Matrix2d inverse = j.inverse();
  const Vec3 junction = body.to_ground(tbar_point(t, pose, t.junction));
  for (int i = 0; i < 2; ++i) {
    CornerGeometry& g = *side[i];
    const Vec3 end = tbar_point(t, pose, t.end[i]);
    const Vec3 v = body.rotation.transpose() * g.bar_point_rate;
    const double along = (end - lower[i]).normalized().dot(v);
    const double twist_rate = inverse(1, i) * along;
    g.tbar_heave_rate = inverse(0, i) * along;  // a third spring on the T reads it
    // The axle's bar_twist is left minus right bar_angle, the rates likewise.
    g.bar_angle = i == 0 ? pose.twist : 0;
    g.bar_rate = i == 0 ? twist_rate : -twist_rate;
    g.point[std::size_t(Point::TBAR_LnkPnt)] = body.to_ground(end);
    g.point[std::size_t(Point::TBAR_Junc)] = junction;
  }
  return true;
}

}  // namespace hardpoint
