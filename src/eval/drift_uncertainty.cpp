#include "lidar_slam/eval/drift_uncertainty.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lidar_slam {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

/// 1-sigma of |drift| from the covariance of the drift vector: along the drift's direction,
/// or the largest axis when the drift is too small to have one.
double along_drift(const Eigen::Matrix3d& cov, const Eigen::Vector3d& drift) {
  if (drift.norm() > 1e-9) {
    const Eigen::Vector3d u = drift.normalized();
    return std::sqrt(std::max(0.0, u.dot(cov * u)));
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

/// 1-sigma of |horizontal drift|, as along_drift in the horizontal plane.
double along_horizontal(const Eigen::Matrix3d& cov, const Eigen::Vector3d& drift) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  h.topLeftCorner<2, 2>() = cov.topLeftCorner<2, 2>();
  return along_drift(h, Eigen::Vector3d(drift.x(), drift.y(), 0.0));
}

DriftUncertainty make(const Eigen::Matrix3d& cov, const Eigen::Vector3d& drift, double distance_m,
                      const std::string& note) {
  const double sigma_m = along_drift(cov, drift);
  DriftUncertainty u;
  u.sigma_m = sigma_m;
  u.horizontal_sigma_m = along_horizontal(cov, drift);
  u.vertical_sigma_m = std::sqrt(std::max(0.0, cov(2, 2)));
  u.sigma_pct = distance_m > 0.0 ? 100.0 * sigma_m / distance_m : 0.0;
  u.note = note;
  return u;
}

}  // namespace

DriftUncertainty drift_uncertainty(const StartAttitude& a, const Eigen::Vector3d& start_to_end,
                                   const Eigen::Vector3d& drift, const Eigen::Matrix3d& end_noise,
                                   double distance_m) {
  // drift error = n_0 - n_end - [b]x theta, theta = sum_k G_k (n_k - n_0) + alpha * axis.
  const Eigen::Matrix3d bx = skew(start_to_end);
  Eigen::Matrix3d gain_sum = Eigen::Matrix3d::Zero(), cov = end_noise;
  for (std::size_t k = 1; k < a.gain.size(); ++k) {
    const Eigen::Matrix3d c = -bx * a.gain[k];
    cov += c * a.noise[k] * c.transpose();
    gain_sum += a.gain[k];
  }
  const Eigen::Matrix3d c0 = Eigen::Matrix3d::Identity() + bx * gain_sum;
  cov += c0 * a.noise.front() * c0.transpose();
  const Eigen::Matrix<double, 3, Eigen::Dynamic> leak = bx * a.drift_gain;
  cov += leak * leak.transpose();
  const Eigen::Vector3d free = bx * a.constrained_axis;
  cov += a.constrained_sigma_rad * a.constrained_sigma_rad * free * free.transpose();
  std::string note =
      "reference noise at the start fix, the " + std::to_string(a.gain.size()) +
      " fixes of the start-attitude window and the end fix, and the trajectory's assumed drift "
      "over the window, propagated to first order";
  if (a.constrained_sigma_rad > 0.0)
    note += ", with the bound on the unobservable " + a.unobservable;
  return make(cov, drift, distance_m, note);
}

DriftUncertainty drift_uncertainty_fixed(const Eigen::Matrix3d& start_noise,
                                         const Eigen::Matrix3d& end_noise,
                                         const Eigen::Vector3d& drift, double distance_m) {
  const Eigen::Matrix3d cov = start_noise + end_noise;
  return make(cov, drift, distance_m,
              cov.isZero() ? "exact reference: no stated uncertainty"
                           : "reference noise at the start and end fixes");
}

}  // namespace lidar_slam
