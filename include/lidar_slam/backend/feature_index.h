#pragma once
// A k-d tree over feature points (pcl::KdTreeFLANN), built once per cloud and queried many
// times. Keeps the cloud so callers can read the rows of the neighbours it returns.
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <vector>

#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

class FeatureIndex {
 public:
  FeatureIndex() = default;
  explicit FeatureIndex(const FeatureCloud& cloud);
  explicit FeatureIndex(const std::vector<Eigen::Vector3f>& points);

  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const Eigen::Vector3f& point(int i) const { return points_[static_cast<std::size_t>(i)]; }
  int row(int i) const { return rows_[static_cast<std::size_t>(i)]; }

  /// Up to k nearest neighbours of q, nearest first (indices and squared distances).
  void nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
               std::vector<float>& sq_dists) const;

 private:
  void build();

  std::vector<Eigen::Vector3f> points_;
  std::vector<int> rows_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

}  // namespace lidar_slam
