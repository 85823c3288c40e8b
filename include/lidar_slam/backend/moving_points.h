#pragma once
// Points on objects that move with the vehicle, found against the last scans (MovingOptions).
#include <Eigen/Geometry>
#include <deque>
#include <vector>

#include "lidar_slam/backend/kd_tree3.h"
#include "lidar_slam/config/backend_options.h"
#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// The non-ground feature points of the last `MovingOptions::window` scans, each in its own
/// vehicle frame with its pose.
class MovingPointFilter {
 public:
  explicit MovingPointFilter(const MovingOptions& options) : options_(options) {}

  /// Removes from `features` the non-ground points that lie on a recent scan unmoved but not
  /// where `predicted` (this scan's predicted pose, world frame) puts them. The scan compared
  /// is the newest kept one from which the prediction moves the sensor at least
  /// min_shift_ratio * match_distance. Returns the share of the non-ground points removed
  /// (0 with no such scan).
  double remove_moving(Features& features, const Eigen::Isometry3d& predicted) const;
  /// Keeps `features` (unfiltered), seen at `pose` (world frame), as the newest scan.
  void keep_as_reference(const Features& features, const Eigen::Isometry3d& pose);

 private:
  struct Reference {
    KdTree3 points;  ///< non-ground feature points, vehicle frame
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  };
  /// The newest kept scan far enough from `predicted` to tell the hypotheses apart, or null.
  const Reference* reference_for(const Eigen::Isometry3d& predicted) const;
  /// Whether `p` moved with the vehicle: on `last` as it is, off it at `motion`.
  bool moved_with_vehicle(const KdTree3& last, const Eigen::Vector3f& p,
                          const Eigen::Isometry3f& motion) const;

  MovingOptions options_;
  std::deque<Reference> kept_;  ///< oldest first
};

}  // namespace lidar_slam
