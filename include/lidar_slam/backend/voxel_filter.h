#pragma once
// Voxel-grid downsampling through pcl::VoxelGrid (one centroid per occupied voxel).
#include <Eigen/Core>
#include <vector>

#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// leaf <= 0 returns the points unchanged.
std::vector<Eigen::Vector3f> voxel_filter(const std::vector<Eigen::Vector3f>& points, double leaf);
std::vector<Eigen::Vector3f> positions(const FeatureCloud& cloud);

}  // namespace lidar_slam
