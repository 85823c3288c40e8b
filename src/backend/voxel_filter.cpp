#include "lidar_slam/backend/voxel_filter.h"

#include <algorithm>
#include <iterator>

#include "lidar_slam/common/voxel_means.h"

namespace lidar_slam {

// In float, as pcl::VoxelGrid computes (what these clouds went through before, and what the
// drift figures were measured with: in double the KITTI drive drifts 0.601 % instead of 0.581).
std::vector<Eigen::Vector3f> voxel_filter(const std::vector<Eigen::Vector3f>& points, double leaf) {
  if (leaf <= 0.0 || points.empty()) return points;
  const auto position = [](const Eigen::Vector3f& p) -> const Eigen::Vector3f& { return p; };
  const auto place = [](Eigen::Vector3f& p, const Eigen::Vector3f& mean) { p = mean; };
  const auto finite = [](const Eigen::Vector3f& p) { return p.allFinite(); };
  if (std::all_of(points.begin(), points.end(), finite)) {
    return voxel_means<float>(points, leaf, position, place);
  }
  std::vector<Eigen::Vector3f> kept;
  std::copy_if(points.begin(), points.end(), std::back_inserter(kept), finite);
  return voxel_means<float>(kept, leaf, position, place);
}

std::vector<Eigen::Vector3f> positions(const FeatureCloud& cloud) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(cloud.size());
  for (const FeaturePoint& f : cloud) out.push_back(f.p);
  return out;
}

}  // namespace lidar_slam
