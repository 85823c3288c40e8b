#pragma once
// Points on objects that move with the vehicle, found against the last scan (MovingOptions).
#include <Eigen/Geometry>
#include <vector>

#include "lidar_slam/backend/kd_tree3.h"
#include "lidar_slam/config/backend_options.h"
#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// The non-ground feature points of the last scan, in its vehicle frame.
class MovingPointFilter {
 public:
  explicit MovingPointFilter(const MovingOptions& options) : options_(options) {}

  /// Removes from `features` the non-ground points that lie on the last scan unmoved but not
  /// where `motion` (the predicted pose of this scan in the last one's frame) puts them.
  /// Returns the share of the non-ground points removed (0 with no last scan).
  double remove_moving(Features& features, const Eigen::Isometry3d& motion) const;
  /// Keeps `features` (unfiltered) as the last scan.
  void keep_as_reference(const Features& features);

 private:
  /// Whether `p` moved with the vehicle: on the last scan as it is, off it at `motion`.
  bool moved_with_vehicle(const Eigen::Vector3f& p, const Eigen::Isometry3f& motion) const;

  MovingOptions options_;
  KdTree3 last_;
  bool has_last_ = false;
};

}  // namespace lidar_slam
