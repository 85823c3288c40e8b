#pragma once
// Voxel-grid downsampling of map and scan clouds: one centroid per occupied voxel
// (voxel_means.h; pcl::VoxelGrid's result, faster: bench_local_map BM_VoxelFilter*).
#include <Eigen/Core>
#include <vector>

#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// leaf <= 0 returns the points unchanged; non-finite points are dropped.
std::vector<Eigen::Vector3f> voxel_filter(const std::vector<Eigen::Vector3f>& points, double leaf);
std::vector<Eigen::Vector3f> positions(const FeatureCloud& cloud);

}  // namespace lidar_slam
