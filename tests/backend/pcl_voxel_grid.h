#pragma once
// pcl::VoxelGrid's downsampling, what voxel_filter replaced: the reference of its test and of
// its benchmark (tests/backend/test_voxel_filter.cpp, tests/bench/bench_local_map.cpp).
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <vector>

namespace lidar_slam::test {

inline std::vector<Eigen::Vector3f> pcl_voxel_grid(const std::vector<Eigen::Vector3f>& points,
                                                   float leaf) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->points.reserve(points.size());
  for (const Eigen::Vector3f& p : points) cloud->points.emplace_back(p.x(), p.y(), p.z());
  cloud->width = static_cast<std::uint32_t>(cloud->points.size());
  cloud->height = 1;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> filtered;
  grid.filter(filtered);
  std::vector<Eigen::Vector3f> out;
  out.reserve(filtered.size());
  for (const pcl::PointXYZ& p : filtered.points) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace lidar_slam::test
