#pragma once
// Error figures of an aligned trajectory against its reference, frame by frame.
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace lidar_slam {

/// One matched frame after alignment: the points compared and the path length so far.
struct AlignedFrame {
  std::size_t frame = 0;
  double stamp = 0.0;
  Eigen::Isometry3d estimate = Eigen::Isometry3d::Identity();   ///< aligned
  Eigen::Isometry3d reference = Eigen::Isometry3d::Identity();  ///< at the same body point
  double distance_m = 0.0;  ///< reference path length from the first matched frame
  double reference_accuracy_m = -1.0;
};

/// Cumulative 3-D path length of `positions` (first entry 0).
std::vector<double> cumulative_distance(const std::vector<Eigen::Vector3d>& positions);

struct DriftMetrics {
  double distance_m = 0.0;  ///< reference path length over the matched frames
  double final_drift_m = 0.0;
  double horizontal_drift_m = 0.0;
  double vertical_drift_m = 0.0;  ///< absolute
  double drift_pct = 0.0;         ///< final_drift_m / distance_m * 100 (0 when distance is 0)
};

struct AteMetrics {
  double rmse_m = 0.0, mean_m = 0.0, median_m = 0.0, max_m = 0.0;
};

struct RpeMetrics {
  double delta_m = 0.0;  ///< segment length
  std::size_t pairs = 0;
  double rmse_m = 0.0, mean_m = 0.0, max_m = 0.0;
  bool has_rotation = false;  ///< rotation error needs a reference orientation
  double rotation_rmse_deg = 0.0;
};

DriftMetrics final_drift(const std::vector<AlignedFrame>& frames);
AteMetrics absolute_trajectory_error(const std::vector<AlignedFrame>& frames);
/// The frame pairs (i, j) the RPE compares: every matched frame i starts one, ending at the
/// first frame j at least delta_m farther along the reference's path (j - i frames, never
/// shorter than delta_m); frames too near the end to have one start none. evo_rpe differs:
/// it measures the path on the estimate, and with --all_pairs takes the j nearest delta_m
/// within +-10 % (shorter pairs too), without it only back-to-back segments (docs/EVALUATION.md).
std::vector<std::pair<std::size_t, std::size_t>> rpe_pairs(const std::vector<AlignedFrame>& frames,
                                                           double delta_m);
/// Over rpe_pairs. With orientation: relative poses compared in the body frame (translation of
/// inv(inv(E_i) E_j) (inv(R_i) R_j)); without: world-frame displacements after alignment.
RpeMetrics relative_pose_error(const std::vector<AlignedFrame>& frames, double delta_m,
                               bool with_orientation);

}  // namespace lidar_slam
