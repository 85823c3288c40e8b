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
#include <utility>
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

/// The k-nearest searches of one cloud's points in a FeatureIndex through the associations of
/// an odometry step, kept as CloudMatcher keeps map searches: each search takes kExtra more
/// neighbours than asked and the distance of the next one as a bound, and a point that has
/// moved less than the margin this leaves ranks its kept neighbours again instead of
/// searching. The answer is the search's: the same points in the same order (ties between
/// equal distances, which FLANN orders by discovery, are put in index order).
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
