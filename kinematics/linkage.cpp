#include "kinematics/linkage.hpp"

#include <cmath>
#include <stdexcept>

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
  if (c.kind == Constraint::Kind::Ground) {
    ground_row = rows;
    ground = constraints;
  }
  constraint[std::size_t(constraints++)] = c;
  rows += c.rows();
}

namespace {

// A moving body's rotation, translation and the current position of its reference point
// (perturbed() turns it about that point).
struct Frame {
  Eigen::Matrix3d R;
  Vec3 t, centre;
};

// The Ground row: the lowest point of the wheel disc (centre w, spin axis a, radius r) is
// w - r (n projected on the wheel plane, unit), at height n.w - r sqrt(1 - (n.a)^2).
struct GroundRow {
  double f, na, root;
};
GroundRow lowest_point(const CornerInput& in, const Vec3& w, const Vec3& a, double radius) {
  const double na = in.ground_normal.dot(a);
  const double root = std::sqrt(std::max(1.0 - na * na, 1e-300));
  return {in.ground_normal.dot(w) - radius * root - in.ground_offset, na, root};
}

}  // namespace

template <class Vec, class Mat>
void linkage_residual(const Linkage& l, const CornerInput& in, const Pose& pose, Vec& f, Mat* J) {
  std::array<Frame, kMaxBodies> frame;
  for (int i = 0; i < l.bodies; ++i) {
    const RigidPose& p = pose.body[std::size_t(i)];
    Frame& fr = frame[std::size_t(i)];
    fr.R = p.rotation.toRotationMatrix();
    fr.t = p.translation;
    fr.centre = fr.R * l.reference[std::size_t(i)] + fr.t;
  }
  auto world = [&](const BodyPoint& b) -> Vec3 {
    if (b.body == kChassis) return b.p;
    const Frame& fr = frame[std::size_t(b.body)];
    return fr.R * b.p + fr.t;
  };
  auto rotate = [&](int body, const Vec3& v) -> Vec3 {
    return body == kChassis ? v : Vec3(frame[std::size_t(body)].R * v);
  };
  // Row `row` gains the gradient g with respect to the position of the point w carried by
  // `body`: the point moves by omega x (w - centre) + v.
  auto gradient = [&](int row, int body, const Vec3& w, const Vec3& g) {
    if (body == kChassis) return;
    J->template block<1, 3>(row, 6 * body) += (w - frame[std::size_t(body)].centre).cross(g).transpose();
    J->template block<1, 3>(row, 6 * body + 3) += g.transpose();
  };
  f.resize(l.rows);
  if (J) {
    if constexpr (Mat::SizeAtCompileTime == Eigen::Dynamic)
      J->setZero(l.rows, l.unknowns());
    else
      J->setZero();  // unrolled stores: no memset call for a few hundred bytes
  }
  int row = 0;
  for (int k = 0; k < l.constraints; ++k) {
    const Constraint& c = l.constraint[std::size_t(k)];
    const Vec3 wa = world(c.a);
    switch (c.kind) {
      case Constraint::Kind::Distance: {
        const Vec3 wb = c.steered ? Vec3(world(c.b) + in.tie) : world(c.b);
        const Vec3 d = wa - wb;
        const double len = d.norm();
        f[row] = len - c.length;
        if (J) {
          const Vec3 e = d * (1 / len);
          gradient(row, c.a.body, wa, e);
          gradient(row, c.b.body, wb, -e);
        }
        row += 1;
        break;
      }
      case Constraint::Kind::Coincident: {
        const Vec3 wb = world(c.b);
        f.template segment<3>(row) = wa - wb;
        if (J)
          for (int j = 0; j < 3; ++j) {
            gradient(row + j, c.a.body, wa, Vec3::Unit(j));
            gradient(row + j, c.b.body, wb, -Vec3::Unit(j));
          }
        row += 3;
        break;
      }
      case Constraint::Kind::PointOnLine: {
        const Vec3 wb = world(c.b), d = wa - wb;
        const std::array<Vec3, 2> n{rotate(c.b.body, c.normal1), rotate(c.b.body, c.normal2)};
        for (int j = 0; j < 2; ++j) {
          f[row + j] = n[std::size_t(j)].dot(d);
          if (!J) continue;
          gradient(row + j, c.a.body, wa, n[std::size_t(j)]);
          gradient(row + j, c.b.body, wb, -n[std::size_t(j)]);
          // The line turns with its body: d(n.d) = (omega x n).d = omega.(n x d).
          if (c.b.body != kChassis)
            J->template block<1, 3>(row + j, 6 * c.b.body) += n[std::size_t(j)].cross(d).transpose();
        }
        row += 2;
        break;
      }
      case Constraint::Kind::Ground: {
        const Vec3& n = in.ground_normal;
        const Vec3 a = rotate(c.a.body, c.direction);
        const GroundRow g = lowest_point(in, wa, a, c.length);
        f[row] = g.f;
        if (J) {
          gradient(row, c.a.body, wa, n);
          J->template block<1, 3>(row, 6 * c.a.body) += (c.length * g.na / g.root) * a.cross(n).transpose();
        }
        row += 1;
        break;
      }
    }
  }
}

template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecN&, MatN*);
template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecB<1>&, MatB<1>*);
template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecB<2>&, MatB<2>*);
template void linkage_residual(const Linkage&, const CornerInput&, const Pose&, VecB<3>&, MatB<3>*);

double ground_residual(const Linkage& l, const CornerInput& in, const Pose& pose) {
  if (l.ground < 0) throw std::logic_error("ground_residual: the linkage has no Ground constraint");
  const Constraint& c = l.constraint[std::size_t(l.ground)];
  // As linkage_residual places the wheel (through the rotation matrix), to the last bit.
  const RigidPose& p = pose.body[std::size_t(c.a.body)];
  const Eigen::Matrix3d R = p.rotation.toRotationMatrix();
  return lowest_point(in, Vec3(R * c.a.p + p.translation), Vec3(R * c.direction), c.length).f;
}

VecN rack_derivative(const Linkage& l, const CornerInput& in, const Pose& pose) {
  VecN d = VecN::Zero(l.rows);
  int row = 0;
  for (int k = 0; k < l.constraints; ++k) {
    const Constraint& c = l.constraint[std::size_t(k)];
    if (c.kind == Constraint::Kind::Distance && c.steered) {
      // f = |a - b - tie| - length: df/drack = -e.tie_rate, e the unit vector from b to a.
      const Vec3 e = (pose.apply(c.a) - pose.apply(c.b) - in.tie).normalized();
      d[row] = -e.dot(in.tie_rate);
    }
    row += c.rows();
  }
  return d;
}

template <class Vec>
void perturb(const Linkage& l, Pose& pose, const Vec& delta) {
  for (int i = 0; i < l.bodies; ++i) {
    // The turn of the quaternion (1, omega / 2), normalized: 2 atan(|omega| / 2) about omega,
    // which is omega to first order as the Jacobian assumes, without the exponential's
    // trigonometry. Normalizing the product normalizes that factor too.
    const Vec3 half = 0.5 * delta.template segment<3>(6 * i);
    RigidPose& p = pose.body[std::size_t(i)];
    const Vec3& reference = l.reference[std::size_t(i)];
    // The reference point moves by v: t' = R p_ref + t + v - R' p_ref.
    const Vec3 moved = p.apply(reference) + delta.template segment<3>(6 * i + 3);
    p.rotation = (Eigen::Quaterniond(1, half.x(), half.y(), half.z()) * p.rotation).normalized();
    p.translation = moved - p.rotation * reference;
  }
}

Pose perturbed(const Linkage& l, const Pose& pose, const VecN& delta) {
  Pose out = pose;
  perturb(l, out, delta);
  return out;
}

template void perturb(const Linkage&, Pose&, const VecN&);
template void perturb(const Linkage&, Pose&, const VecB<1>&);
template void perturb(const Linkage&, Pose&, const VecB<2>&);
template void perturb(const Linkage&, Pose&, const VecB<3>&);

Vec3 point_velocity(const Linkage& l, const Pose& pose, const VecN& rate, const BodyPoint& p) {
  if (p.body == kChassis) return Vec3::Zero();
  const RigidPose& b = pose.body[std::size_t(p.body)];
  const Vec3 centre = b.apply(l.reference[std::size_t(p.body)]);
  return rate.segment<3>(6 * p.body).cross(b.apply(p.p) - centre) + rate.segment<3>(6 * p.body + 3);
}

}  // namespace hardpoint
