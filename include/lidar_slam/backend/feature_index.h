#pragma once
// A k-d tree over feature points (FLANN's single k-d tree, exact search), built once per cloud
// and queried many times. Keeps the cloud so callers can read the rows of the neighbours.
//
// FLANN is used directly rather than through pcl::KdTreeFLANN: Debian's libpcl_kdtree is
// built with OpenMP, and its per-query parallel region cost about a third of the back end's
// time on a loaded machine (perf: libgomp + futex wake-ups); FLANN's header-only code compiled
// here runs the same search serially.
#include <flann/flann.hpp>

#include <Eigen/Core>
#include <memory>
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
  std::vector<float> coordinates_;  // n x 3, row-major, what FLANN indexes
  std::unique_ptr<flann::Index<flann::L2_Simple<float>>> tree_;
};

}  // namespace lidar_slam
