#pragma once
// A k-d tree over feature points (KdTree3, exact search), built once per cloud and queried
// many times. Keeps the cloud so callers can read the rows of the neighbours.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "lidar_slam/backend/kd_tree3.h"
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

  /// Up to k nearest neighbours of q, nearest first (indices and squared distances); equal
  /// distances in index order.
  void nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
               std::vector<float>& sq_dists) const;

 private:
  std::vector<Eigen::Vector3f> points_;
  std::vector<int> rows_;
  KdTree3 tree_;
};

/// The k-nearest searches of one cloud's points in a FeatureIndex through the associations of
/// an odometry step, kept as CloudMatcher keeps map searches: each search takes kExtra more
/// neighbours than asked and the distance of the next one as a bound, and a point that has
/// moved less than the margin this leaves ranks its kept neighbours again instead of
/// searching. The answer is the search's: the same points in the same order (ties between
/// equal distances in index order).
class FeatureSearches {
 public:
  static constexpr int kExtra = 3;

  /// Searches of `points` cloud points for their `k` nearest in `index`; `reuse` false
  /// searches every time.
  FeatureSearches(const FeatureIndex& index, std::size_t points, int k, bool reuse);

  const FeatureIndex& index() const { return index_; }
  /// The k nearest of `q`, where point `i` of the cloud now lies, nearest first.
  void nearest(std::size_t i, const Eigen::Vector3f& q, std::vector<int>& indices,
               std::vector<float>& sq_dists);
  long searches() const { return searches_; }

 private:
  const FeatureIndex& index_;
  std::size_t k_, stride_;
  bool reuse_;
  long searches_ = 0;
  std::vector<Eigen::Vector3f> searched_at_;
  std::vector<float> bound_;  ///< no index point outside the kept ones is nearer; -1: none
  std::vector<int> count_;    ///< kept neighbours of each point
  std::vector<int> kept_;     ///< stride_ a point
  std::vector<std::pair<float, int>> ranked_;
};

}  // namespace lidar_slam
