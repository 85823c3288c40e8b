#include "lidar_slam/backend/symmetric_eigen3.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace lidar_slam {
namespace {

/// a = q I + p B with B traceless and tr(B^2) = 6: B's eigenvalues t solve t^3 - 3t = 2r,
/// r = det(B) / 2, and all lie in [-2, 2] (the smallest in [-2, -1], the largest in [1, 2]).
struct NormalisedCubic {
  double q = 0.0;  ///< mean eigenvalue
  double p = 0.0;  ///< spread: eigenvalues are q + p t
  Eigen::Matrix3d b;
  double r = 0.0;
};

std::optional<NormalisedCubic> normalise(const Eigen::Matrix3d& a) {
  NormalisedCubic c;
  c.q = (a(0, 0) + a(1, 1) + a(2, 2)) * (1.0 / 3.0);
  const double d0 = a(0, 0) - c.q, d1 = a(1, 1) - c.q, d2 = a(2, 2) - c.q;
  const double o10 = a(1, 0), o20 = a(2, 0), o21 = a(2, 1);
  const double p2 =
      (d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * (o10 * o10 + o20 * o20 + o21 * o21)) * (1.0 / 6.0);
  // Zero: a multiple of the identity, every direction an eigenvector. NaN fails too.
  if (!(p2 > 0.0) || !std::isfinite(p2) || !std::isfinite(c.q)) return std::nullopt;
  c.p = std::sqrt(p2);
  const double s = 1.0 / c.p;
  c.b << d0 * s, o10 * s, o20 * s,  //
      o10 * s, d1 * s, o21 * s,     //
      o20 * s, o21 * s, d2 * s;
  const Eigen::Matrix3d& b = c.b;
  const double det = b(0, 0) * (b(1, 1) * b(2, 2) - b(2, 1) * b(2, 1)) -
                     b(1, 0) * (b(1, 0) * b(2, 2) - b(2, 1) * b(2, 0)) +
                     b(2, 0) * (b(1, 0) * b(2, 1) - b(1, 1) * b(2, 0));
  c.r = std::clamp(0.5 * det, -1.0, 1.0);
  return c;
}

/// The smallest (`smallest`) or the largest root of t^3 - 3t - 2r. Writing it as -(1 + e) or
/// 1 + e, 3e^2 + e^3 = w with w = 2 (1 -+ r), so e <= sqrt(w / 3): a start beyond the root.
/// From there Newton's iterates approach it monotonically (on [-2, -1] the cubic increases
/// and is concave, on [1, 2] it increases and is convex), in two to four steps. Convergence
/// is quadratic: after a move m the error is about m^2 t / (t^2 - 1), so they stop once a
/// move is under 1e-9 (under 1e-16 left, unless within 1e-2 of a double root, where the
/// cubic fixes the root no better anyway), or when rounding ends the progress.
double extreme_root(bool smallest, double r) {
  const double sign = smallest ? -1.0 : 1.0;
  const double w = 2.0 * (1.0 + sign * r);
  double t = sign * std::min(1.0 + std::sqrt(w * (1.0 / 3.0)), 2.0);
  for (int i = 0; i < 64; ++i) {
    const double t2 = t * t;
    const double slope = 3.0 * (t2 - 1.0);
    const double move = -(t * (t2 - 3.0) - 2.0 * r) / slope;
    if (!(sign * move < 0.0)) break;  // toward +-1, or NaN at a double root: no progress
    t += move;
    if (std::abs(move) <= 1e-9) break;
  }
  return smallest ? std::clamp(t, -2.0, -1.0) : std::clamp(t, 1.0, 2.0);
}

/// Unit vector orthogonal to the rows of m, a rank-2 symmetric matrix (B - t I): the longest
/// cross product of two of its rows.
Eigen::Vector3d null_vector(const Eigen::Matrix3d& m) {
  const Eigen::Vector3d r0 = m.col(0), r1 = m.col(1), r2 = m.col(2);
  const Eigen::Vector3d c[3] = {r0.cross(r1), r0.cross(r2), r1.cross(r2)};
  const double n[3] = {c[0].squaredNorm(), c[1].squaredNorm(), c[2].squaredNorm()};
  const int best = n[0] >= n[1] ? (n[0] >= n[2] ? 0 : 2) : (n[1] >= n[2] ? 1 : 2);
  return c[best] / std::sqrt(n[best]);
}

/// The least distance to the next eigenvalue, in units of the spread p, at which the
/// eigenvector is taken as determined. The cubic's root moves by about the rounding of r
/// over the gap, and the vector by that over the gap again: at 1e-4, by under 1e-8 rad.
constexpr double kMinGap = 1e-4;

std::optional<ExtremeEigenpair> extreme_eigenpair(const Eigen::Matrix3d& a, bool smallest) {
  const std::optional<NormalisedCubic> c = normalise(a);
  if (!c) return std::nullopt;
  const double t = extreme_root(smallest, c->r);
  // The other two roots, of the quadratic (t^3 - 3t - 2r) / (x - t). When they nearly
  // coincide, the discriminant cancels: they come to within 1e-7 of p, enough for the ratio
  // tests of the fits (a third, a tenth), where an exact split would cost a 2x2 solve.
  const double disc = std::sqrt(std::max(0.0, 12.0 - 3.0 * t * t));
  const double lo = 0.5 * (-t - disc), hi = 0.5 * (-t + disc);
  const double gap = smallest ? lo - t : t - hi;
  if (!(gap > kMinGap)) return std::nullopt;
  ExtremeEigenpair out;
  out.vector = null_vector(c->b - t * Eigen::Matrix3d::Identity());
  if (!out.vector.allFinite()) return std::nullopt;
  const Eigen::Vector3d roots = smallest ? Eigen::Vector3d(t, lo, hi) : Eigen::Vector3d(lo, hi, t);
  out.values = Eigen::Vector3d::Constant(c->q) + c->p * roots;
  return out;
}

}  // namespace

std::optional<ExtremeEigenpair> smallest_eigenpair(const Eigen::Matrix3d& a) {
  return extreme_eigenpair(a, true);
}

std::optional<ExtremeEigenpair> largest_eigenpair(const Eigen::Matrix3d& a) {
  return extreme_eigenpair(a, false);
}

}  // namespace lidar_slam
