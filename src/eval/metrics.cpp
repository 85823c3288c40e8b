#include "lidar_slam/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

double rad_to_deg(double rad) { return rad * 180.0 / M_PI; }

/// Index of the first frame at least delta_m farther along the path than frame i, or size().
std::size_t frame_after(const std::vector<AlignedFrame>& frames, std::size_t i, double delta_m) {
  const double target = frames[i].distance_m + delta_m;
  auto it = std::lower_bound(frames.begin() + static_cast<std::ptrdiff_t>(i), frames.end(), target,
                             [](const AlignedFrame& f, double d) { return f.distance_m < d; });
  return static_cast<std::size_t>(it - frames.begin());
}

}  // namespace

std::vector<double> cumulative_distance(const std::vector<Eigen::Vector3d>& positions) {
  std::vector<double> out(positions.size(), 0.0);
  for (std::size_t i = 1; i < positions.size(); ++i) {
    out[i] = out[i - 1] + (positions[i] - positions[i - 1]).norm();
  }
  return out;
}

DriftMetrics final_drift(const std::vector<AlignedFrame>& frames) {
  DriftMetrics m;
  if (frames.empty()) return m;
  const AlignedFrame& last = frames.back();
  const Eigen::Vector3d e = last.estimate.translation() - last.reference.translation();
  m.distance_m = last.distance_m;
  m.final_drift_m = e.norm();
  m.horizontal_drift_m = e.head<2>().norm();
  m.vertical_drift_m = std::abs(e.z());
  // A NaN distance or drift would otherwise leave as "0.000 %" (NaN > 0 is false): no figure
  // may be printed from it. Readers reject non-finite input, so reaching this is a bug.
  if (!std::isfinite(m.distance_m) || !std::isfinite(m.final_drift_m)) {
    throw Error(ErrorKind::kInternal, "final drift is not finite (distance " +
                                          std::to_string(m.distance_m) + " m, drift " +
                                          std::to_string(m.final_drift_m) + " m)");
  }
  m.drift_pct = m.distance_m > 0.0 ? 100.0 * m.final_drift_m / m.distance_m : 0.0;
  return m;
}

AteMetrics absolute_trajectory_error(const std::vector<AlignedFrame>& frames) {
  AteMetrics m;
  if (frames.empty()) return m;
  std::vector<double> errors;
  errors.reserve(frames.size());
  double sum = 0.0, sum_sq = 0.0;
  for (const AlignedFrame& f : frames) {
    const double e = (f.estimate.translation() - f.reference.translation()).norm();
    errors.push_back(e);
    sum += e;
    sum_sq += e * e;
  }
  const double n = static_cast<double>(errors.size());
  m.rmse_m = std::sqrt(sum_sq / n);
  m.mean_m = sum / n;
  m.max_m = *std::max_element(errors.begin(), errors.end());
  std::sort(errors.begin(), errors.end());
  const std::size_t mid = errors.size() / 2;
  m.median_m = errors.size() % 2 ? errors[mid] : 0.5 * (errors[mid - 1] + errors[mid]);
  return m;
}

std::vector<std::pair<std::size_t, std::size_t>> rpe_pairs(const std::vector<AlignedFrame>& frames,
                                                           double delta_m) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::size_t j = frame_after(frames, i, delta_m);
    if (j >= frames.size() || j == i) break;  // later starts only get shorter
    pairs.emplace_back(i, j);
  }
  return pairs;
}

RpeMetrics relative_pose_error(const std::vector<AlignedFrame>& frames, double delta_m,
                               bool with_orientation) {
  RpeMetrics m;
  m.delta_m = delta_m;
  m.has_rotation = with_orientation;
  double sum = 0.0, sum_sq = 0.0, rot_sq = 0.0;
  for (const auto& [i, j] : rpe_pairs(frames, delta_m)) {
    double e = 0.0;
    if (with_orientation) {
      const Eigen::Isometry3d de = frames[i].estimate.inverse() * frames[j].estimate;
      const Eigen::Isometry3d dr = frames[i].reference.inverse() * frames[j].reference;
      const Eigen::Isometry3d err = dr.inverse() * de;
      e = err.translation().norm();
      const double angle = Eigen::AngleAxisd(err.rotation()).angle();
      rot_sq += rad_to_deg(angle) * rad_to_deg(angle);
    } else {
      const Eigen::Vector3d de =
          frames[j].estimate.translation() - frames[i].estimate.translation();
      const Eigen::Vector3d dr =
          frames[j].reference.translation() - frames[i].reference.translation();
      e = (de - dr).norm();
    }
    ++m.pairs;
    sum += e;
    sum_sq += e * e;
    m.max_m = std::max(m.max_m, e);
  }
  if (m.pairs > 0) {
    const double n = static_cast<double>(m.pairs);
    m.rmse_m = std::sqrt(sum_sq / n);
    m.mean_m = sum / n;
    m.rotation_rmse_deg = with_orientation ? std::sqrt(rot_sq / n) : 0.0;
  }
  return m;
}

}  // namespace lidar_slam
