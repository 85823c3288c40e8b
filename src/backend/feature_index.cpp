#include "lidar_slam/backend/feature_index.h"

namespace lidar_slam {

FeatureIndex::FeatureIndex(const FeatureCloud& cloud) {
  points_.reserve(cloud.size());
  rows_.reserve(cloud.size());
  for (const FeaturePoint& f : cloud) {
    // FLANN asserts on NaN coordinates (LeGO-LOAM issue #202), so they never enter the tree.
    if (!f.p.allFinite()) continue;
    points_.push_back(f.p);
    rows_.push_back(f.row);
  }
  build();
}

FeatureIndex::FeatureIndex(const std::vector<Eigen::Vector3f>& points) {
  points_.reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    if (p.allFinite()) points_.push_back(p);
  }
  rows_.assign(points_.size(), 0);
  build();
}

void FeatureIndex::build() {
  if (points_.empty()) return;  // PCL refuses (and prints about) an empty cloud
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->points.reserve(points_.size());
  for (const Eigen::Vector3f& p : points_) cloud->points.emplace_back(p.x(), p.y(), p.z());
  cloud->width = static_cast<std::uint32_t>(cloud->points.size());
  cloud->height = 1;
  tree_.setInputCloud(cloud);
}

void FeatureIndex::nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
                           std::vector<float>& sq_dists) const {
  indices.clear();
  sq_dists.clear();
  if (points_.empty() || !q.allFinite() || k <= 0) return;
  const pcl::PointXYZ query(q.x(), q.y(), q.z());
  tree_.nearestKSearch(query, k, indices, sq_dists);
}

}  // namespace lidar_slam
