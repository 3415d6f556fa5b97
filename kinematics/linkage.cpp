#include "kinematics/linkage.hpp"

#include <cmath>

namespace hardpoint {

int Constraint::rows() const {
  switch (kind) {
    case Kind::Coincident: return 3;
    case Kind::PointOnLine: return 2;
    default: return 1;
  }
}

Constraint distance(BodyPoint a, BodyPoint b) {
  Constraint c{Constraint::Kind::Distance, a, b};
  c.length = (a.p - b.p).norm();
  return c;
}

Constraint point_on_line(BodyPoint a, BodyPoint b, const Vec3& direction) {
  Constraint c{Constraint::Kind::PointOnLine, a, b};
  c.direction = direction.normalized();
  // Any two unit normals of the line: start from the axis least aligned with it.
  Vec3 other = Vec3::Zero();
  int k = 0;
  c.direction.cwiseAbs().minCoeff(&k);
  other[k] = 1;
  c.normal1 = c.direction.cross(other).normalized();
  c.normal2 = c.direction.cross(c.normal1);
  return c;
}

std::array<Constraint, 2> rotation_about_axis(int body, const Vec3& p1, const Vec3& p2) {
  return {Constraint{Constraint::Kind::Coincident, {body, p1}, {kChassis, p1}},
          point_on_line({body, p2}, {kChassis, p1}, p2 - p1)};
}

void Linkage::add(const Constraint& c) {
  if (c.kind == Constraint::Kind::Ground) ground_row = rows;
  constraint[std::size_t(constraints++)] = c;
  rows += c.rows();
}

namespace {

struct Frame {
  Eigen::Matrix3d R;
  Vec3 centre;  // current position of the body's reference point
};

// Accumulates the gradient g of row `row` with respect to the position of a point w carried
// by `body`: a point moves by omega x (w - centre) + v.
template <class Mat>
void add_gradient(Mat& J, int row, int body, const std::array<Frame, kMaxBodies>& f,
                  const Vec3& w, const Vec3& g) {
  if (body == kChassis) return;
  J.template block<1, 3>(row, 6 * body) += (w - f[std::size_t(body)].centre).cross(g).transpose();
  J.template block<1, 3>(row, 6 * body + 3) += g.transpose();
}

}  // namespace

template <class Vec, class Mat>
void linkage_residual(const Linkage& l, const CornerInput& in, const Pose& pose, Vec& f, Mat* J) {
  std::array<Frame, kMaxBodies> frame;
  for (int i = 0; i < l.bodies; ++i) {
    const RigidPose& p = pose.body[std::size_t(i)];
    frame[std::size_t(i)].R = p.rotation.toRotationMatrix();
    frame[std::size_t(i)].centre = frame[std::size_t(i)].R * l.reference[std::size_t(i)] + p.translation;
  }
  auto world = [&](const BodyPoint& b) -> Vec3 {
    if (b.body == kChassis) return b.p;
    const Frame& f = frame[std::size_t(b.body)];
    return f.R * b.p + pose.body[std::size_t(b.body)].translation;
  };
  auto rotate = [&](int body, const Vec3& v) -> Vec3 {
    return body == kChassis ? v : Vec3(frame[std::size_t(body)].R * v);
  };
  f.resize(l.rows);
  if (J) J->setZero(l.rows, l.unknowns());
  int row = 0;
  for (int k = 0; k < l.constraints; ++k) {
    const Constraint& c = l.constraint[std::size_t(k)];
    const Vec3 wa = world(c.a);
    switch (c.kind) {
      case Constraint::Kind::Distance: {
        const Vec3 wb = world(c.b) + in.rack * c.direction;
        const Vec3 d = wa - wb;
        const double len = d.norm();
        f[row] = len - c.length;
        if (J) {
          const Vec3 e = d / len;
          add_gradient(*J, row, c.a.body, frame, wa, e);
          add_gradient(*J, row, c.b.body, frame, wb, -e);
        }
        break;
      }
      case Constraint::Kind::Coincident: {
        const Vec3 wb = world(c.b);
        f.template segment<3>(row) = wa - wb;
        if (J)
          for (int j = 0; j < 3; ++j) {
            add_gradient(*J, row + j, c.a.body, frame, wa, Vec3::Unit(j));
            add_gradient(*J, row + j, c.b.body, frame, wb, -Vec3::Unit(j));
          }
        break;
      }
      case Constraint::Kind::PointOnLine: {
        const Vec3 wb = world(c.b), d = wa - wb;
        const std::array<Vec3, 2> n{rotate(c.b.body, c.normal1), rotate(c.b.body, c.normal2)};
        for (int j = 0; j < 2; ++j) {
          f[row + j] = n[std::size_t(j)].dot(d);
          if (!J) continue;
          add_gradient(*J, row + j, c.a.body, frame, wa, n[std::size_t(j)]);
          add_gradient(*J, row + j, c.b.body, frame, wb, -n[std::size_t(j)]);
          // The line turns with its body: d(n.d) = (omega x n).d = omega.(n x d).
          if (c.b.body != kChassis)
            J->template block<1, 3>(row + j, 6 * c.b.body) += n[std::size_t(j)].cross(d).transpose();
        }
        break;
      }
      case Constraint::Kind::Ground: {
        // Lowest point of the wheel disc: centre - r * (n projected on the wheel plane, unit);
        // its height is n.centre - r sqrt(1 - (n.a)^2).
        const Vec3& n = in.ground_normal;
        const Vec3 a = rotate(c.a.body, c.direction);
        const double na = n.dot(a);
        const double root = std::sqrt(std::max(1.0 - na * na, 1e-300));
        f[row] = n.dot(wa) - c.length * root - in.ground_offset;
        if (J) {
          add_gradient(*J, row, c.a.body, frame, wa, n);
          J->template block<1, 3>(row, 6 * c.a.body) += (c.length * na / root) * a.cross(n).transpose();
        }
        break;
      }
    }
    row += c.rows();
  }
}

template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecN&, MatN*);
template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecB<1>&, MatB<1>*);
template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecB<2>&, MatB<2>*);
template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecB<3>&, MatB<3>*);

template <class Vec>
Pose perturbed(const Linkage& l, const Pose& pose, const Vec& delta) {
  Pose out = pose;
  for (int i = 0; i < l.bodies; ++i) {
    const Vec3 omega = delta.template segment<3>(6 * i);
    const double angle = omega.norm();
    const Eigen::Quaterniond dq = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / angle))
                                            : Eigen::Quaterniond::Identity();
    const RigidPose& p = pose.body[std::size_t(i)];
    const Vec3 centre = p.apply(l.reference[std::size_t(i)]);
    RigidPose& q = out.body[std::size_t(i)];
    q.rotation = (dq * p.rotation).normalized();
    q.translation = centre + dq * (p.translation - centre) + delta.template segment<3>(6 * i + 3);
  }
  return out;
}

template Pose perturbed(const Linkage&, const Pose&, const VecN&);
template Pose perturbed(const Linkage&, const Pose&, const VecB<1>&);
template Pose perturbed(const Linkage&, const Pose&, const VecB<2>&);
template Pose perturbed(const Linkage&, const Pose&, const VecB<3>&);

Vec3 point_velocity(const Linkage& l, const Pose& pose, const VecN& rate, const BodyPoint& p) {
  if (p.body == kChassis) return Vec3::Zero();
  const RigidPose& b = pose.body[std::size_t(p.body)];
  const Vec3 centre = b.apply(l.reference[std::size_t(p.body)]);
  return rate.segment<3>(6 * p.body).cross(b.apply(p.p) - centre) + rate.segment<3>(6 * p.body + 3);
}

}  // namespace hardpoint
