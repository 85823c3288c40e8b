#include "lidar_slam/backend/voxel_filter.h"

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

namespace lidar_slam {

std::vector<Eigen::Vector3f> voxel_filter(const std::vector<Eigen::Vector3f>& points, double leaf) {
  if (leaf <= 0.0 || points.empty()) return points;
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->points.reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    if (p.allFinite()) cloud->points.emplace_back(p.x(), p.y(), p.z());
  }
  cloud->width = static_cast<std::uint32_t>(cloud->points.size());
  cloud->height = 1;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  const auto l = static_cast<float>(leaf);
  grid.setLeafSize(l, l, l);
  grid.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> filtered;
  grid.filter(filtered);
  std::vector<Eigen::Vector3f> out;
  out.reserve(filtered.size());
  for (const pcl::PointXYZ& p : filtered.points) out.emplace_back(p.x, p.y, p.z);
  return out;
}

std::vector<Eigen::Vector3f> positions(const FeatureCloud& cloud) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const FeaturePoint& f : cloud) out.push_back(f.p);
  return out;
}

}  // namespace lidar_slam
