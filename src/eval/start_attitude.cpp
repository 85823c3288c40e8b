#include "lidar_slam/eval/start_attitude.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// The fixes as the fit sees them: displacements from the start fix, the reference's noise,
/// and the trajectory's own error model, estimate_error_fraction of the path length from the
/// start. That error weights the roll fit (far fixes count less) as if independent from fix to
/// fix, and enters the uncertainty as one drift direction for the whole window, which the fit
/// cannot tell from a rotation.
struct Prepared {
  std::vector<Eigen::Vector3d> dr, de;     ///< reference / estimate displacements
  std::vector<double> s;                   ///< reference path length from the start, m
  std::vector<double> drift;               ///< the trajectory's error model at each fix, m
  std::vector<Eigen::Matrix3d> ref_noise;  ///< reference covariance, m^2
  std::vector<double> w_ref, w_total;      ///< 1 / variance: reference; reference + drift model
};

Prepared prepare(const std::vector<AttitudeFix>& fixes, const StartAttitudeOptions& o) {
  Prepared p;
  double length = 0.0;
  for (std::size_t k = 0; k < fixes.size(); ++k) {
    if (k > 0) length += (fixes[k].reference - fixes[k - 1].reference).norm();
    const double h = fixes[k].sigma_h_m > 0.0 ? fixes[k].sigma_h_m : o.default_sigma_m;
    const double e = o.estimate_error_fraction * length;
    p.dr.push_back(fixes[k].reference - fixes[0].reference);
    p.de.push_back(fixes[k].estimate - fixes[0].estimate);
    p.s.push_back(length);
    p.drift.push_back(e);
    p.ref_noise.push_back(fix_noise(fixes[k].sigma_h_m, o));
    p.w_ref.push_back(1.0 / (h * h));
    p.w_total.push_back(1.0 / (h * h + e * e));
  }
  return p;
}

/// The linearised fit over the first n fixes, restricted to the rotation axes spanned by the
/// columns of `axes`: theta = sum_k gain_k (noise_k - noise_0), from the normal equations of
/// sum_k w_k |d_r_k - exp(theta) R d_e_k|^2. Infinite gains when the geometry is singular.
std::vector<Eigen::Matrix3d> fit_gains(const Prepared& p, std::size_t n,
                                       const Eigen::MatrixXd& axes, const std::vector<double>& w) {
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Vector3d& a = p.dr[k];
    info += w[k] * (a.squaredNorm() * Eigen::Matrix3d::Identity() - a * a.transpose());
  }
  const Eigen::MatrixXd reduced = axes.transpose() * info * axes;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(reduced);
  std::vector<Eigen::Matrix3d> gain(n, Eigen::Matrix3d::Zero());
  // Singular against the whole information (a 1-axis fit has no scale of its own).
  const double scale = info.trace();
  if (!(scale > 0.0) || eig.eigenvalues().minCoeff() <= 1e-12 * scale) {
    for (auto& g : gain) g.setConstant(std::numeric_limits<double>::infinity());
    return gain;
  }
  const Eigen::Matrix3d projector = axes * reduced.inverse() * axes.transpose();
  for (std::size_t k = 1; k < n; ++k) gain[k] = w[k] * projector * skew(p.dr[k]);
  return gain;
}

/// Covariance of theta (ENU, rad^2) from the gains and the fix noises.
Eigen::Matrix3d theta_covariance(const std::vector<Eigen::Matrix3d>& gain,
                                 const std::vector<Eigen::Matrix3d>& noise) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero(), cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 1; k < gain.size(); ++k) {
    cov += gain[k] * noise[k] * gain[k].transpose();
    sum += gain[k];
  }
  return cov + sum * noise[0] * sum.transpose();
}

/// The trajectory drift's effect on theta: theta = slam_gain * xi, xi ~ N(0, I).
Eigen::Matrix3d slam_gain(const std::vector<Eigen::Matrix3d>& gain, const Prepared& p) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t k = 1; k < gain.size(); ++k) m += gain[k] * p.drift[k];
  return m;
}

/// Largest 1-sigma (radians) of the rotation error; infinity when singular.
double worst_sigma(const Eigen::Matrix3d& cov) {
  if (!cov.allFinite()) return std::numeric_limits<double>::infinity();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

/// Weighted Wahba (Kabsch) rotation taking estimate displacements onto reference ones.
Eigen::Matrix3d wahba(const Prepared& p, std::size_t n) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t k = 1; k < n; ++k) h += p.w_ref[k] * p.dr[k] * p.de[k].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

/// Angle about `axis` (ENU) taking the pre-rotated estimate displacements onto the reference
/// ones, in the plane normal to the axis.
double fit_about(const Prepared& p, std::size_t n, const Eigen::Matrix3d& pre,
                 const Eigen::Vector3d& axis, const std::vector<double>& w) {
  double dot = 0.0, cross = 0.0;
  const Eigen::Matrix3d plane = Eigen::Matrix3d::Identity() - axis * axis.transpose();
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Vector3d e = plane * (pre * p.de[k]), r = plane * p.dr[k];
    dot += w[k] * e.dot(r);
    cross += w[k] * axis.dot(e.cross(r));
  }
  return (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
}

/// The first fix index past min_window_m, and the last allowed by the caps (exclusive ends).
std::pair<std::size_t, std::size_t> window_bounds(const std::vector<double>& s,
                                                  const StartAttitudeOptions& o) {
  const double cap = std::min(o.max_window_m, o.max_window_fraction * s.back());
  std::size_t lo = 2, hi = 2;
  while (lo < s.size() && s[lo - 1] < o.min_window_m) ++lo;
  while (hi < s.size() && s[hi] <= cap) ++hi;
  return {std::min(lo, hi), hi};
}

/// Grows the window until the rotation about `axes` (a function of the window) is known to
/// `target` radians against the reference's noise alone, or the cap.
template <class Axes>
std::size_t grow_window(const Prepared& p, const StartAttitudeOptions& o, Axes axes_of,
                        double target) {
  const auto [lo, hi] = window_bounds(p.s, o);
  for (std::size_t n = lo; n < hi; ++n) {
    const std::vector<Eigen::Matrix3d> noise(p.ref_noise.begin(), p.ref_noise.begin() + n);
    if (worst_sigma(theta_covariance(fit_gains(p, n, axes_of(n), p.w_ref), noise)) <= target) {
      return n;
    }
  }
  return hi;
}

/// The path cut into segments of at least roll_segment_m, as a Prepared whose entry j (j >= 1)
/// is segment j, so the displacement fit's helpers apply to it unchanged; entry 0 is empty.
/// A segment's error is its reference noise (both ends) and the trajectory's attitude error
/// where it ends, which grows from the start: segments, unlike displacements from the start,
/// do not carry the position error the trajectory has gathered before them.
struct Segmented {
  Prepared p;                           ///< dr/de: segment displacements; s: path at its end
  std::vector<std::size_t> from, to;    ///< the segment's fixes
  std::vector<double> length, sigma_m;  ///< reference length; largest reference 1-sigma, m
  /// The segment's own error beyond the attitude model (a jump at a turn), 1-sigma, m.
  std::vector<double> jitter_m;
};

Segmented segments_of(const Prepared& p, double segment_m) {
  Segmented g;
  auto add = [&](std::size_t a, std::size_t k) {
    const Eigen::Matrix3d noise =
        a == k ? Eigen::Matrix3d::Zero().eval() : Eigen::Matrix3d(p.ref_noise[k] + p.ref_noise[a]);
    g.p.dr.push_back(p.dr[k] - p.dr[a]);
    g.p.de.push_back(p.de[k] - p.de[a]);
    g.p.s.push_back(p.s[k]);
    g.p.ref_noise.push_back(noise);
    g.from.push_back(a);
    g.to.push_back(k);
    g.length.push_back(p.s[k] - p.s[a]);
    g.sigma_m.push_back(std::sqrt(noise.diagonal().maxCoeff()));
    g.jitter_m.push_back(0.0);
  };
  add(0, 0);
  std::size_t a = 0;
  for (std::size_t k = 1; k < p.s.size(); ++k) {
    if (p.s[k] - p.s[a] < segment_m) continue;
    add(a, k);
    a = k;
  }
  return g;
}

/// The rotation vector (rad) taking the segment `e` (rotated into ENU) onto the reference's `r`.
Eigen::Vector3d segment_turn(const Eigen::Vector3d& e, const Eigen::Vector3d& r) {
  const Eigen::Vector3d c = e.cross(r);
  if (!(c.norm() > 0.0)) return Eigen::Vector3d::Zero();
  return c.normalized() * std::atan2(c.norm(), e.dot(r));
}

/// `v` less its part along the unit vector `axis`: of a segment's turn, what an error of the
/// roll about `axis` (the fit's, not the trajectory's) cannot have put there.
Eigen::Vector3d off_axis(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return v - v.dot(axis) * axis;
}

/// Weights of the segments under an attitude error growing at `rate` (rad per m of path about
/// the ENU axes: tilt, tilt, heading); the roll fit sees the tilt.
std::vector<double> segment_weights(const Segmented& g, const Eigen::Vector3d& rate) {
  std::vector<double> w(g.length.size(), 0.0);
  for (std::size_t j = 1; j < w.size(); ++j) {
    const double e = rate.x() * g.p.s[j] * g.length[j];
    w[j] = 1.0 / (g.sigma_m[j] * g.sigma_m[j] + e * e + g.jitter_m[j] * g.jitter_m[j]);
  }
  return w;
}

/// Segment gains as per-fix gains (theta = sum_k G_k (noise_k - noise_0)).
std::vector<Eigen::Matrix3d> per_fix_gains(const Segmented& g,
                                           const std::vector<Eigen::Matrix3d>& gain) {
  std::vector<Eigen::Matrix3d> out(g.to[gain.size() - 1] + 1, Eigen::Matrix3d::Zero());
  for (std::size_t j = 1; j < gain.size(); ++j) {
    out[g.to[j]] += gain[j];
    out[g.from[j]] -= gain[j];
  }
  return out;
}

/// The trajectory's attitude error in theta, as theta += D xi, xi ~ N(0, I) (D is 3 x 6): a
/// segment turned by alpha (1-sigma rate * s per axis) is off by alpha x dr. Both one direction
/// for the whole path (which a fit can partly cancel between segments) and independent from
/// segment to segment (which it cannot), since the trajectory's error is a mix of both.
Eigen::Matrix<double, 3, 6> attitude_gain(const Segmented& g,
                                          const std::vector<Eigen::Matrix3d>& gain,
                                          const Eigen::Vector3d& rate) {
  Eigen::Matrix3d common = Eigen::Matrix3d::Zero(), independent = Eigen::Matrix3d::Zero();
  for (std::size_t j = 1; j < gain.size(); ++j) {
    const Eigen::Matrix3d d = g.p.s[j] * gain[j] * skew(g.p.dr[j]) * rate.asDiagonal();
    common += d;
    independent +=
        d * d.transpose() + g.jitter_m[j] * g.jitter_m[j] * gain[j] * gain[j].transpose();
  }
  Eigen::Matrix<double, 3, 6> out;
  out << common, Eigen::Matrix3d::Zero();
  if (!independent.allFinite()) {
    out.setConstant(std::numeric_limits<double>::infinity());
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(independent);
  out.rightCols<3>() =
      eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  return out;
}

/// The roll fit on the first m segments: its gains, per fix, and its attitude-error gain.
struct RollFit {
  std::vector<Eigen::Matrix3d> gain;  ///< per fix
  Eigen::Matrix<double, 3, 6> drift = Eigen::Matrix<double, 3, 6>::Zero();
  double sigma = std::numeric_limits<double>::infinity();  ///< rad
  std::size_t segments = 0;
  double window_m = 0.0;  ///< reference path length at its last segment's end
};

RollFit roll_fit(const Prepared& p, const Segmented& g, std::size_t m, const Eigen::Vector3d& u,
                 const std::vector<double>& w, const Eigen::Vector3d& rate) {
  RollFit f;
  f.segments = m;
  const std::vector<Eigen::Matrix3d> gain = fit_gains(g.p, m + 1, u, w);
  f.gain = per_fix_gains(g, gain);
  f.drift = attitude_gain(g, gain, rate);
  if (!f.drift.allFinite()) return f;
  const std::vector<Eigen::Matrix3d> noise(p.ref_noise.begin(),
                                           p.ref_noise.begin() + f.gain.size());
  f.sigma = worst_sigma(theta_covariance(f.gain, noise) + f.drift * f.drift.transpose());
  return f;
}

/// The roll window (segment count) with the smallest 1-sigma, up to roll_window_fraction of the
/// path; ties go to the shorter window.
RollFit best_roll_fit(const Prepared& p, const Segmented& g, const Eigen::Vector3d& u,
                      const std::vector<double>& w, const Eigen::Vector3d& rate,
                      const StartAttitudeOptions& o) {
  RollFit best;
  const double cap = o.roll_window_fraction * p.s.back();
  for (std::size_t m = 1; m < g.length.size() && g.p.s[m] <= cap; ++m) {
    RollFit f = roll_fit(p, g, m, u, w, rate);
    if (f.sigma < best.sigma) best = std::move(f);
  }
  return best;
}

/// Two unit vectors normal to `u`, as the columns of a 3x2 matrix.
Eigen::MatrixXd normal_plane(const Eigen::Vector3d& u) {
  Eigen::MatrixXd m(3, 2);
  const Eigen::Vector3d side = u.unitOrthogonal();
  m.col(0) = side;
  m.col(1) = u.cross(side);
  return m;
}

/// The travel direction over the first n fixes: the chord from the start.
Eigen::Vector3d travel_direction(const Prepared& p, std::size_t n) {
  const Eigen::Vector3d chord = p.dr[n - 1];
  return chord.norm() > 0.0 ? Eigen::Vector3d(chord.normalized()) : Eigen::Vector3d::UnitX();
}

/// Euler-angle covariance (rad^2) of exp(theta) * attitude, by central differences.
Eigen::Matrix3d euler_covariance(const Eigen::Matrix3d& attitude, const Eigen::Matrix3d& cov) {
  const double h = 1e-6;
  Eigen::Matrix3d jac;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix3d plus = Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(i)).toRotationMatrix();
    const Eigen::Vector3d d = euler_rpy(plus * attitude) - euler_rpy(plus.transpose() * attitude);
    jac.col(i) = d / (2.0 * h);
  }
  return jac * cov * jac.transpose();
}

/// The angle about `axis` (ENU) that, applied on the left of `r`, makes the vehicle's roll zero.
double zero_roll_angle(const Eigen::Matrix3d& r, const Eigen::Matrix3d& first,
                       const Eigen::Vector3d& axis) {
  auto roll_at = [&](double phi) {
    return euler_rpy(Eigen::AngleAxisd(phi, axis).toRotationMatrix() * r * first).x();
  };
  double best = 0.0;
  for (int i = -360; i <= 360; ++i) {
    const double phi = i * M_PI / 360.0;
    if (std::abs(roll_at(phi)) < std::abs(roll_at(best))) best = phi;
  }
  double a = best - M_PI / 360.0, b = best + M_PI / 360.0;
  for (int i = 0; i < 60; ++i) {  // golden-section on |roll|
    const double c = b - 0.618034 * (b - a), d = a + 0.618034 * (b - a);
    if (std::abs(roll_at(c)) < std::abs(roll_at(d))) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

std::string deg_text(double rad) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", rad / kDeg);
  return b;
}

/// gain_a + gain_b, padded to the longer window.
std::vector<Eigen::Matrix3d> add_gains(std::vector<Eigen::Matrix3d> a,
                                       const std::vector<Eigen::Matrix3d>& b) {
  if (a.size() < b.size()) a.resize(b.size(), Eigen::Matrix3d::Zero());
  for (std::size_t k = 0; k < b.size(); ++k) a[k] += b[k];
  return a;
}

/// Fills the angles and their sigmas from the rotation and the error model (a.gain,
/// a.drift_gain, the constrained angle).
void finish(StartAttitude& a, const Eigen::Matrix3d& first, const StartAttitudeOptions& o,
            const Prepared& p) {
  const std::size_t n = std::max<std::size_t>(1, a.gain.size());
  a.gain.resize(n, Eigen::Matrix3d::Zero());
  a.window_frames = n;
  a.window_m = p.s[n - 1];
  a.error_fraction = o.estimate_error_fraction;
  a.noise.assign(p.ref_noise.begin(), p.ref_noise.begin() + n);
  Eigen::Matrix3d cov = theta_covariance(a.gain, a.noise) + a.drift_gain * a.drift_gain.transpose();
  cov += a.constrained_sigma_rad * a.constrained_sigma_rad * a.constrained_axis *
         a.constrained_axis.transpose();
  const Eigen::Matrix3d attitude = a.rotation * first;
  const Eigen::Vector3d rpy = euler_rpy(attitude);
  const Eigen::Matrix3d ecov = euler_covariance(attitude, cov);
  AttitudeAngle* angles[3] = {&a.roll, &a.pitch, &a.yaw};
  for (int i = 0; i < 3; ++i) {
    angles[i]->deg = rpy(i) / kDeg;
    angles[i]->sigma_deg = std::sqrt(std::max(0.0, ecov(i, i))) / kDeg;
    angles[i]->observable = angles[i]->sigma_deg <= o.observable_sigma_deg;
  }
}

std::string window_text(const StartAttitude& a) {
  char b[96];
  std::snprintf(b, sizeof(b), "on the first %.1f m (%zu fixes)", a.window_m, a.window_frames);
  return b;
}

/// Name of the vehicle axis closest to the ENU axis `u` at the start.
std::string vehicle_angle_name(const Eigen::Matrix3d& attitude, const Eigen::Vector3d& u) {
  Eigen::Vector3d v = (attitude.transpose() * u).cwiseAbs();
  Eigen::Index i = 0;
  v.maxCoeff(&i);
  return i == 0 ? "roll" : (i == 1 ? "pitch" : "yaw");
}

/// The roll about `u` (left of `direction`) that the path's segments say, with its fit (an
/// infinite sigma when no window resolves it). Each segment's own error under a first fit (a
/// jump at a turn is not an attitude error that grows from the start) is taken as its error
/// too, and the roll refitted.
std::pair<RollFit, double> path_roll(const Prepared& p, const Eigen::Matrix3d& direction,
                                     const Eigen::Vector3d& u, const StartAttitudeOptions& o) {
  const Eigen::Vector3d rate =
      kDeg * Eigen::Vector3d(o.attitude_error_deg_per_m, o.attitude_error_deg_per_m,
                             o.heading_error_deg_per_m);
  Segmented g = segments_of(p, o.roll_segment_m);
  std::vector<double> w = segment_weights(g, rate);
  RollFit f = best_roll_fit(p, g, u, w, rate, o);
  if (!std::isfinite(f.sigma)) return {f, 0.0};
  const Eigen::Matrix3d first_fit =
      Eigen::AngleAxisd(fit_about(g.p, f.segments + 1, direction, u, w), u) * direction;
  for (std::size_t j = 1; j < g.length.size(); ++j) {
    const double seen = off_axis(segment_turn(first_fit * g.p.de[j], g.p.dr[j]), u).norm();
    g.jitter_m[j] = std::max(0.0, seen * g.length[j] - 2.0 * g.sigma_m[j]);  // beyond noise
  }
  w = segment_weights(g, rate);
  f = best_roll_fit(p, g, u, w, rate, o);
  if (!std::isfinite(f.sigma)) return {f, 0.0};
  f.window_m = g.p.s[f.segments];
  return {f, fit_about(g.p, f.segments + 1, direction, u, w)};
}

/// The roll's sentence for reports, and the unobservable flag when the prior weighs more.
void describe_roll(StartAttitude& a, const RollFit& f, double k, const Eigen::Matrix3d& first,
                   const StartAttitudeOptions& o) {
  char text[320];
  if (k > 0.0) {
    std::snprintf(text, sizeof(text),
                  "roll about it on %.0f m segments of the first %.1f m (1-sigma %.2f deg, the "
                  "trajectory's tilt error taken as %.4f deg per m) fused with the prior of a "
                  "level vehicle (roll 0 +- %.1f deg): %.0f %% the path's",
                  o.roll_segment_m, f.window_m, f.sigma / kDeg, o.attitude_error_deg_per_m,
                  o.unobservable_bound_deg, 100.0 * k);
  } else {
    std::snprintf(text, sizeof(text),
                  "the path never turns enough to show the roll about it: the vehicle's roll "
                  "is the prior's, 0 +- %.1f deg (1-sigma)",
                  o.unobservable_bound_deg);
  }
  a.detail = text;
  if (k >= 0.5) return;  // the path says more than the prior
  a.unobservable = vehicle_angle_name(a.rotation * first, a.constrained_axis);
  a.constraint = "the rotation about the travel direction is mostly the prior's (" +
                 std::to_string(static_cast<int>(std::lround(100.0 * (1.0 - k)))) +
                 " %): the vehicle's roll 0 with a bound of +-" +
                 deg_text(o.unobservable_bound_deg * kDeg) + " deg (1-sigma)";
}

/// Roll about the travel direction `u`: the path's segments say it once the path turns (a
/// straight stretch never does); the prior says the vehicle's roll is 0 +-
/// unobservable_bound_deg. The two are fused by their information (MAP), so a roll the path
/// barely sees stays near the prior with the prior's bound, and one it sees well is the
/// path's. Sets rotation, gain (per fix), drift_gain, the constrained angle (the prior's
/// share), roll_window_m and the roll's part of detail.
void fuse_roll(StartAttitude& a, const Prepared& p, const Eigen::Matrix3d& direction,
               const Eigen::Matrix3d& first, const Eigen::Vector3d& u,
               const StartAttitudeOptions& o) {
  const auto [f, data] = path_roll(p, direction, u, o);
  const double prior = o.unobservable_bound_deg * kDeg;
  const double zero = zero_roll_angle(direction, first, u);
  // Weight of the path's estimate; 0 when no window resolves the roll at all.
  const double k =
      std::isfinite(f.sigma) ? prior * prior / (prior * prior + f.sigma * f.sigma) : 0.0;
  double phi = zero;
  a.drift_gain = Eigen::Matrix<double, 3, 6>::Zero();
  if (k > 0.0) {
    phi += k * std::remainder(data - zero, 2.0 * M_PI);
    a.gain = f.gain;
    for (auto& gk : a.gain) gk *= k;
    a.drift_gain = k * f.drift;
    a.roll_window_m = f.window_m;
  }
  a.rotation = Eigen::AngleAxisd(phi, u) * direction;
  a.attitude_error_deg_per_m = o.attitude_error_deg_per_m;
  a.constrained_axis = u;
  a.constrained_sigma_rad = (1.0 - k) * prior;
  describe_roll(a, f, k, first, o);
}

}  // namespace

Eigen::Vector3d euler_rpy(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
          std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d fix_noise(double sigma_h_m, const StartAttitudeOptions& o) {
  const double h = sigma_h_m > 0.0 ? sigma_h_m : o.default_sigma_m;
  const double v = o.vertical_factor * h;
  return Eigen::Vector3d(h * h, h * h, v * v).asDiagonal();
}

GivenAttitude parse_given_attitude(const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v)) {
      throw_usage_error("--start-attitude '" + text +
                        "': expected roll,pitch[,yaw] in degrees, e.g. 8,-6 or 8,-6,90");
    }
    values.push_back(v);
  }
  if (values.size() < 2 || values.size() > 3) {
    throw_usage_error("--start-attitude '" + text + "': expected 2 or 3 angles (roll,pitch[,yaw])");
  }
  GivenAttitude g{values[0], values[1], std::nullopt};
  if (values.size() == 3) g.yaw_deg = values[2];
  return g;
}

StartAttitude estimate_start_attitude(const std::vector<AttitudeFix>& fixes,
                                      const Eigen::Matrix3d& first, const StartAttitudeOptions& o) {
  if (fixes.size() < 2) {
    throw Error(ErrorKind::kInput, "the start attitude needs at least 2 matched fixes");
  }
  const Prepared p = prepare(fixes, o);
  // Heading and slope of travel: the shortest window that fixes them against the reference's
  // noise (the trajectory's own error over it is then small).
  const auto plane_of = [&](std::size_t n) { return normal_plane(travel_direction(p, n)); };
  const std::size_t n1 = grow_window(p, o, plane_of, o.target_sigma_deg * kDeg);
  const Eigen::Vector3d u = travel_direction(p, n1);
  StartAttitude a;
  a.source = "estimated";
  const Eigen::Matrix3d direction = wahba(p, n1);
  const std::vector<Eigen::Matrix3d> g1 = fit_gains(p, n1, normal_plane(u), p.w_ref);
  a.heading_window_m = p.s[n1 - 1];
  fuse_roll(a, p, direction, first, u, o);
  a.gain = add_gains(g1, a.gain);
  Eigen::Matrix<double, 3, Eigen::Dynamic> drift(3, 3 + a.drift_gain.cols());
  drift << slam_gain(g1, p), a.drift_gain;
  a.drift_gain = drift;
  finish(a, first, o, p);
  char text[160];
  std::snprintf(text, sizeof(text), "heading and slope of travel fitted on the first %.1f m, ",
                a.heading_window_m);
  a.detail = std::string(text) + a.detail;
  return a;
}

Eigen::Vector2d measured_attitude_rate(const std::vector<AttitudeFix>& fixes,
                                       const StartAttitude& a, const StartAttitudeOptions& o) {
  if (fixes.size() < 2) return Eigen::Vector2d::Zero();
  const Segmented g = segments_of(prepare(fixes, o), o.roll_segment_m);
  // Tilt about the horizontal axis normal to the roll axis, and heading.
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), side = z.cross(a.constrained_axis);
  const Eigen::Vector3d tilt_axis =
      side.norm() > 0.0 ? Eigen::Vector3d(side.normalized()) : Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector2d> angle(g.length.size(), Eigen::Vector2d::Zero());
  for (std::size_t j = 1; j < g.length.size(); ++j) {
    const Eigen::Vector3d t = segment_turn(a.rotation * g.p.de[j], g.p.dr[j]);
    // Less the reference noise (1-sigma, in quadrature): vertical for the tilt, horizontal for
    // the heading.
    const Eigen::Matrix3d& n = g.p.ref_noise[j];
    const Eigen::Vector2d seen(t.dot(tilt_axis), t.dot(z));
    const Eigen::Vector2d noise = Eigen::Vector2d(n(2, 2), n(0, 0)) / (g.length[j] * g.length[j]);
    angle[j] = (seen.array().square() - noise.array()).max(0.0).sqrt().matrix();
  }
  // An attitude error persists from segment to segment; a jump at a turn does not, and is the
  // segment's own error (fuse_roll's jitter): the median of each run of kRun segments.
  constexpr std::size_t kRun = 5;
  Eigen::Vector2d rate = Eigen::Vector2d::Zero();
  for (std::size_t j = 1; j + kRun <= angle.size(); ++j) {
    if (g.p.s[j] - g.length[j] < a.heading_window_m) continue;
    for (int axis = 0; axis < 2; ++axis) {
      std::vector<double> run;
      for (std::size_t i = j; i < j + kRun; ++i) run.push_back(angle[i](axis));
      std::nth_element(run.begin(), run.begin() + kRun / 2, run.end());
      rate(axis) = std::max(rate(axis), run[kRun / 2] / g.p.s[j + kRun - 1]);
    }
  }
  // A heading drift is about the trajectory's own vertical, tilted like the start: in ENU it
  // is a tilt error too, by the tangent of that tilt.
  const double start_tilt = std::acos(std::clamp(a.rotation.col(2).z(), -1.0, 1.0));
  rate.x() = std::max(rate.x(), rate.y() * std::tan(std::min(start_tilt, 0.25 * M_PI)));
  return rate / kDeg;
}

StartAttitude given_start_attitude(const GivenAttitude& g, const std::vector<AttitudeFix>& fixes,
                                   const Eigen::Matrix3d& first, const StartAttitudeOptions& o) {
  if (fixes.empty()) throw Error(ErrorKind::kInput, "the start attitude needs a matched fix");
  const Prepared p = prepare(fixes, o);
  StartAttitude a;
  const Eigen::Matrix3d tilt = rotation_rpy(g.roll_deg * kDeg, g.pitch_deg * kDeg, 0.0);
  if (g.yaw_deg) {
    a.source = "given";
    a.rotation =
        rotation_rpy(g.roll_deg * kDeg, g.pitch_deg * kDeg, *g.yaw_deg * kDeg) * first.transpose();
    finish(a, first, o, p);
    a.detail = "start attitude given (--start-attitude): nothing estimated";
    return a;
  }
  const Eigen::MatrixXd z = Eigen::Vector3d::UnitZ();
  const std::size_t n = grow_window(
      p, o, [&](std::size_t) { return z; }, o.target_sigma_deg * kDeg);
  a.source = "given roll/pitch, estimated yaw";
  const Eigen::Matrix3d pre = tilt * first.transpose();
  a.rotation = Eigen::AngleAxisd(fit_about(p, n, pre, Eigen::Vector3d::UnitZ(), p.w_ref),
                                 Eigen::Vector3d::UnitZ()) *
               pre;
  a.gain = fit_gains(p, n, z, p.w_ref);
  a.drift_gain = slam_gain(a.gain, p);
  finish(a, first, o, p);
  a.detail = "roll and pitch given (--start-attitude), yaw fitted " + window_text(a);
  return a;
}

StartAttitude reference_start_attitude(const Eigen::Matrix3d& reference_first,
                                       const std::string& kind) {
  StartAttitude a;
  a.source = "reference";
  const Eigen::Vector3d rpy = euler_rpy(reference_first);
  a.roll.deg = rpy.x() / kDeg;
  a.pitch.deg = rpy.y() / kDeg;
  a.yaw.deg = rpy.z() / kDeg;
  a.rotation = reference_first;
  a.detail =
      "start attitude from the reference's own orientation (" + kind + "): nothing estimated";
  return a;
}

}  // namespace lidar_slam
