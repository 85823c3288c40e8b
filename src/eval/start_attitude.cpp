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

/// Covariance of theta from both the reference noise and the trajectory's drift model.
Eigen::Matrix3d total_covariance(const std::vector<Eigen::Matrix3d>& gain, const Prepared& p) {
  const std::vector<Eigen::Matrix3d> noise(p.ref_noise.begin(), p.ref_noise.begin() + gain.size());
  const Eigen::Matrix3d m = slam_gain(gain, p);
  return theta_covariance(gain, noise) + m * m.transpose();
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

/// The window (fix count) whose rotation about `axes` (a function of the window) has the
/// smallest 1-sigma under the weights `w`, reference noise and the trajectory's error taken as
/// independent from fix to fix. Ties go to the shorter window.
template <class Axes>
std::size_t best_window(const Prepared& p, const StartAttitudeOptions& o, Axes axes_of,
                        const std::vector<double>& w) {
  const auto [lo, hi] = window_bounds(p.s, o);
  std::size_t best = hi;
  double best_sigma = std::numeric_limits<double>::infinity();
  for (std::size_t n = lo; n < hi; ++n) {
    const std::vector<Eigen::Matrix3d> g = fit_gains(p, n, axes_of(n), w);
    Eigen::Matrix3d cov = theta_covariance(g, {p.ref_noise.begin(), p.ref_noise.begin() + n});
    for (std::size_t k = 1; k < n; ++k) cov += p.drift[k] * p.drift[k] * g[k] * g[k].transpose();
    const double sigma = worst_sigma(cov);
    if (sigma < best_sigma) {
      best_sigma = sigma;
      best = n;
    }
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

/// Rotates `r` about `axis` (ENU) to the angle that makes the vehicle's roll zero.
Eigen::Matrix3d zero_roll_about(const Eigen::Matrix3d& r, const Eigen::Matrix3d& first,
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
  return Eigen::AngleAxisd(0.5 * (a + b), axis).toRotationMatrix() * r;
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

/// Fills the angles and their sigmas from the rotation and the error model.
void finish(StartAttitude& a, const Eigen::Matrix3d& first, const StartAttitudeOptions& o,
            const Prepared& p) {
  const std::size_t n = std::max<std::size_t>(1, a.gain.size());
  a.gain.resize(n, Eigen::Matrix3d::Zero());
  a.window_frames = n;
  a.window_m = p.s[n - 1];
  a.error_fraction = o.estimate_error_fraction;
  a.noise.assign(p.ref_noise.begin(), p.ref_noise.begin() + n);
  a.drift_gain = slam_gain(a.gain, p);
  Eigen::Matrix3d cov = total_covariance(a.gain, p);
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
  // Roll about the travel direction: needs a turn or a climb, so a longer window, weighted by
  // the trajectory's error model as well, since that error grows along it.
  const Eigen::MatrixXd axis = u;
  const std::size_t n2 = best_window(
      p, o, [&](std::size_t) { return axis; }, p.w_total);
  const std::vector<Eigen::Matrix3d> g2 = fit_gains(p, n2, axis, p.w_total);
  // Use the data unless they say less than the bound assumed for an unseen roll.
  if (worst_sigma(total_covariance(g2, p)) < o.unobservable_bound_deg * kDeg) {
    a.rotation = Eigen::AngleAxisd(fit_about(p, n2, direction, u, p.w_total), u) * direction;
    a.gain = add_gains(g1, g2);
  } else {
    a.rotation = zero_roll_about(direction, first, u);
    a.gain = g1;
    a.constrained_axis = u;
    a.constrained_sigma_rad = o.unobservable_bound_deg * kDeg;
    a.unobservable = vehicle_angle_name(a.rotation * first, u);
    a.constraint = "the rotation about the travel direction is unobservable within the first " +
                   std::to_string(static_cast<int>(p.s[n2 - 1])) +
                   " m: the vehicle's roll is set to 0, with a bound of +-" +
                   deg_text(a.constrained_sigma_rad) + " deg (1-sigma)";
  }
  finish(a, first, o, p);
  char text[160];
  std::snprintf(text, sizeof(text),
                "heading and slope of travel fitted on the first %.1f m, roll about it on the "
                "first %.1f m",
                p.s[n1 - 1], p.s[n2 - 1]);
  a.detail = std::string(text) + (a.unobservable.empty() ? "" : "; " + a.constraint);
  return a;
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
