#pragma once
#include <Eigen/Geometry>
#include <vector>

namespace lidar_slam {

/// A pose with its time: maps points of the body (LiDAR) frame into the world frame.
struct StampedPose {
  double stamp = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

using Trajectory = std::vector<StampedPose>;

}  // namespace lidar_slam
