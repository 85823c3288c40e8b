#include "lidar_slam/backend/feature_index.h"

#include <algorithm>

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
  if (points_.empty()) return;
  coordinates_.resize(points_.size() * 3);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    coordinates_[3 * i] = points_[i].x();
    coordinates_[3 * i + 1] = points_[i].y();
    coordinates_[3 * i + 2] = points_[i].z();
  }
  const flann::Matrix<float> data(coordinates_.data(), points_.size(), 3);
  tree_ = std::make_unique<flann::Index<flann::L2_Simple<float>>>(
      data, flann::KDTreeSingleIndexParams(15));
  tree_->buildIndex();
}

void FeatureIndex::nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
                           std::vector<float>& sq_dists) const {
  indices.clear();
  sq_dists.clear();
  if (!tree_ || !q.allFinite() || k <= 0) return;
  const auto n =
      static_cast<std::size_t>(std::min<std::size_t>(static_cast<std::size_t>(k), points_.size()));
  indices.resize(n);
  sq_dists.resize(n);
  float query[3] = {q.x(), q.y(), q.z()};
  const flann::Matrix<float> queries(query, 1, 3);
  flann::Matrix<int> index_out(indices.data(), 1, n);
  flann::Matrix<float> dist_out(sq_dists.data(), 1, n);
  tree_->knnSearch(queries, index_out, dist_out, n, flann::SearchParams(-1, 0.0F, true));
}

}  // namespace lidar_slam
