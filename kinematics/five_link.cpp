// The five-link (multi-link) corner: the upright held by five two-force links from the chassis,
// the fifth the tie rod (on a rack) or toe link, plus the tyre on the ground: 6 rows for the
// upright's 6 unknowns. Its steering axis and instant centres are not points of a drawing but
// the rotations its four other links allow (docs/model.md, "five_link").
#include <Eigen/Eigenvalues>
#include <cmath>

#include "kinematics/suspension.hpp"

namespace hardpoint {

namespace {

using P = Point;

constexpr TypePoint kPoints[] = {
    {P::CHAS_LowFor, kChassis, "CHAS_LowFor"}, {P::UPRI_LowFor, kUpright, "UPRI_LowFor"},
    {P::CHAS_LowAft, kChassis, "CHAS_LowAft"}, {P::UPRI_LowAft, kUpright, "UPRI_LowAft"},
    {P::CHAS_UppFor, kChassis, "CHAS_UppFor"}, {P::UPRI_UppFor, kUpright, "UPRI_UppFor"},
    {P::CHAS_UppAft, kChassis, "CHAS_UppAft"}, {P::UPRI_UppAft, kUpright, "UPRI_UppAft"},
    {P::CHAS_TiePnt, kChassis, "CHAS_TiePnt"}, {P::UPRI_TiePnt, kUpright, "UPRI_TiePnt"},
    {P::NSMA_AttPnt, kUpright, "NSMA_AttPnt"}, {P::CHAS_AttPnt, kChassis, "CHAS_AttPnt"}};
// Each link's ends; the links' upright ends may coincide (two links meeting at a ball joint
// are an A-arm).
constexpr std::pair<P, P> kDistinct[] = {{P::CHAS_LowFor, P::UPRI_LowFor}, {P::CHAS_LowAft, P::UPRI_LowAft},
                                         {P::CHAS_UppFor, P::UPRI_UppFor}, {P::CHAS_UppAft, P::UPRI_UppAft},
                                         {P::CHAS_TiePnt, P::UPRI_TiePnt}, {P::NSMA_AttPnt, P::CHAS_AttPnt}};
constexpr TypeLink kLinks[] = {{P::UPRI_LowFor, P::CHAS_LowFor, "lower_front_link"},
                               {P::UPRI_LowAft, P::CHAS_LowAft, "lower_rear_link"},
                               {P::UPRI_UppFor, P::CHAS_UppFor, "upper_front_link"},
                               {P::UPRI_UppAft, P::CHAS_UppAft, "upper_rear_link"}};
constexpr std::pair<P, P> kDrawn[] = {
    {P::CHAS_LowFor, P::UPRI_LowFor}, {P::CHAS_LowAft, P::UPRI_LowAft}, {P::CHAS_UppFor, P::UPRI_UppFor},
    {P::CHAS_UppAft, P::UPRI_UppAft}, {P::CHAS_TiePnt, P::UPRI_TiePnt}, {P::UPRI_LowFor, P::UPRI_UppFor},
    {P::UPRI_LowAft, P::UPRI_UppAft}, {P::UPRI_LowFor, P::UPRI_LowAft}, {P::UPRI_UppFor, P::UPRI_UppAft},
    {P::UPRI_LowAft, P::UPRI_TiePnt}, {P::NSMA_AttPnt, P::CHAS_AttPnt}};

}  // namespace

// kingpin_* and instant are not read (link_axes).
extern const SuspensionTypeInfo kFiveLinkType{
    SuspensionType::FiveLink, "five_link", kPoints, kDistinct, {}, P::UPRI_LowFor, P::UPRI_UppFor,
    P::NSMA_AttPnt, P::CHAS_AttPnt,
    {InstantPlane{P::CHAS_LowFor, P::CHAS_LowAft, P::UPRI_LowFor}, InstantPlane{P::CHAS_UppFor, P::CHAS_UppAft, P::UPRI_UppFor}},
    kDrawn, true, kLinks, true};

LinkRotations link_rotations(const SuspensionTypeInfo& type, const std::array<Vec3, kPointCount>& p) {
  Vec3 origin = Vec3::Zero();
  for (const TypeLink& l : type.upright_links) origin += p[std::size_t(l.upright)] / 4;
  // A twist (omega, v at origin) keeps a link of direction e through u to first order iff
  // e.(v + omega x (u - origin)) = 0: one row (its line's Plücker coordinates) per link. The
  // twists the four allow are the null space of the 4 x 6 rows, an orthonormal basis of the
  // complement of their span: the rows orthonormalized (Gram-Schmidt, twice for orthogonality
  // to rounding), then of the unit vectors projected off them the two longest, orthonormalized.
  // A QR's Q gives the same plane in another orthonormal basis, at more cost (forming the 6 x 6
  // Q), and the twists below do not depend on the basis.
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  Eigen::Matrix<double, 6, 4> q;
  for (int i = 0; i < 4; ++i) {
    const TypeLink& l = type.upright_links[std::size_t(i)];
    const Vec3 u = p[std::size_t(l.upright)], e = (u - p[std::size_t(l.chassis)]).normalized();
    Vec6 v;
    v << (u - origin).cross(e), e;
    for (int pass = 0; pass < 2; ++pass)
      for (int j = 0; j < i; ++j) v -= q.col(j).dot(v) * q.col(j);
    q.col(i) = v.normalized();
  }
  Eigen::Matrix<double, 6, 6> complement = Eigen::Matrix<double, 6, 6>::Identity();
  complement.noalias() -= q * q.transpose();
  Eigen::Matrix<double, 6, 2> basis;
  for (int k = 0; k < 2; ++k) {
    int longest = 0;
    complement.colwise().squaredNorm().maxCoeff(&longest);
    Vec6 b = complement.col(longest);
    for (int pass = 0; pass < 2; ++pass) {
      b -= q * (q.transpose() * b);
      if (k == 1) b -= basis.col(0).dot(b) * basis.col(0);
    }
    basis.col(k) = b.normalized();
    if (k == 0) complement -= basis.col(0) * (basis.col(0).transpose() * complement);
  }
  // A twist's pitch is omega.v / |omega|^2: zero pitch where the quadratic form
  // x^T P x = omega(x).v(x) vanishes, x the twist's coordinates in the basis.
  Eigen::Matrix2d form;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      form(i, j) = 0.5 * (basis.col(i).head<3>().dot(basis.col(j).tail<3>()) + basis.col(j).head<3>().dot(basis.col(i).tail<3>()));
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
  eig.computeDirect(form);
  const Eigen::Vector2d& lambda = eig.eigenvalues();  // ascending
  const Eigen::Matrix2d& u = eig.eigenvectors();
  LinkRotations out;
  std::array<Eigen::Vector2d, 2> x;
  out.real = lambda[0] <= 0 && lambda[1] >= 0;
  if (out.real) {
    // lambda0 a^2 + lambda1 b^2 = 0 on x = a u0 + b u1.
    const double a = std::sqrt(lambda[1]), b = std::sqrt(-lambda[0]);
    x = {a * u.col(0) + b * u.col(1), a * u.col(0) - b * u.col(1)};
  } else {
    const int least = std::abs(lambda[0]) < std::abs(lambda[1]) ? 0 : 1;
    x = {u.col(least), u.col(least)};
  }
  for (int k = 0; k < 2; ++k) {
    const Eigen::Matrix<double, 6, 1> t = basis * x[std::size_t(k)];
    out.twist[std::size_t(k)] = {t.head<3>(), t.tail<3>(), origin};
  }
  // The nearer vertical first (a pure translation, omega = 0, is never the steering axis).
  const auto vertical = [](const Twist& t) { return t.omega.isZero(0) ? -1.0 : std::abs(t.omega.z()) / t.omega.norm(); };
  if (vertical(out.twist[1]) > vertical(out.twist[0])) std::swap(out.twist[0], out.twist[1]);
  return out;
}

}  // namespace hardpoint
