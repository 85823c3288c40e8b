#include "lidar_slam/backend/feature_index.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lidar_slam/backend/nearest_ranking.h"

namespace lidar_slam {

FeatureIndex::FeatureIndex(const FeatureCloud& cloud) {
  points_.reserve(cloud.size());
  rows_.reserve(cloud.size());
  for (const FeaturePoint& f : cloud) {
    // A NaN coordinate would poison the tree's splits (and made FLANN assert, LeGO-LOAM
    // issue #202), so such points never enter it.
    if (!f.p.allFinite()) continue;
    points_.push_back(f.p);
    rows_.push_back(f.row);
  }
  tree_ = KdTree3(points_);
}

FeatureIndex::FeatureIndex(const std::vector<Eigen::Vector3f>& points) {
  points_.reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    if (p.allFinite()) points_.push_back(p);
  }
  rows_.assign(points_.size(), 0);
  tree_ = KdTree3(points_);
}

void FeatureIndex::nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
                           std::vector<float>& sq_dists) const {
  if (!q.allFinite()) {
    indices.clear();
    sq_dists.clear();
    return;
  }
  tree_.nearest(q, k, indices, sq_dists);
}

FeatureSearches::FeatureSearches(const FeatureIndex& index, std::size_t points, int k, bool reuse)
    : index_(index),
      k_(static_cast<std::size_t>(std::max(k, 0))),
      stride_(k_ + kExtra),
      reuse_(reuse),
      searched_at_(points, Eigen::Vector3f::Zero()),
      bound_(points, -1.0F),
      count_(points, 0),
      kept_(points * stride_, 0) {}

void FeatureSearches::nearest(std::size_t i, const Eigen::Vector3f& q, std::vector<int>& indices,
                              std::vector<float>& sq_dists) {
  if (reuse_ && bound_[i] >= 0.0F && q.allFinite()) {
    const int* kept = kept_.data() + i * stride_;
    ranked_.clear();
    for (int j = 0; j < count_[i]; ++j) {
      // (q - p), as the tree's search computes it: the same floats.
      insert_best(ranked_, {squared_distance(q, index_.point(kept[j])), kept[j]}, k_);
    }
    const std::size_t n = ranked_.size();
    // With every index point kept (a small cloud), the bound is infinite.
    if (n == 0 || still_nearest(ranked_.back().first, (q - searched_at_[i]).norm(), bound_[i])) {
      indices.clear();
      sq_dists.clear();
      for (std::size_t j = 0; j < n; ++j) {
        sq_dists.push_back(ranked_[j].first);
        indices.push_back(ranked_[j].second);
      }
      return;
    }
  }
  ++searches_;
  // Reusing needs the kept ones and the next one's distance; searching every time, k.
  index_.nearest(q, static_cast<int>(reuse_ ? stride_ + 1 : k_), indices, sq_dists);
  const std::size_t found = indices.size();
  if (reuse_ && q.allFinite()) {
    searched_at_[i] = q;
    const std::size_t keep = std::min(found, stride_);
    count_[i] = static_cast<int>(keep);
    std::copy_n(indices.begin(), keep, kept_.begin() + static_cast<std::ptrdiff_t>(i * stride_));
    bound_[i] =
        found > stride_ ? std::sqrt(sq_dists[stride_]) : std::numeric_limits<float>::infinity();
  }
  indices.resize(std::min(found, k_));
  sq_dists.resize(indices.size());
}

}  // namespace lidar_slam
