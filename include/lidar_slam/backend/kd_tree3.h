#pragma once
// A static k-d tree over 3-D float points with exact k-nearest search: the odometry's index
// of the last scan's features, built once per scan and asked a few hundred small questions.
//
// Written here rather than taken from FLANN (which it replaced) because the odometry's use is
// the worst case for a general library: a tree of a few thousand points rebuilt every scan
// and queried for 10 + 3 + 1 neighbours by a few hundred points. Points are stored in leaf order as
// 16-byte records (the coordinates and the original index), nodes in one array in depth-first
// order, and a search walks them with a fixed stack and no allocation; bench_local_map's BM_KdTree*
// compare it with FLANN's single k-d tree on a scan's features.
//
// Ties between equal distances are ranked by the points' indices, so results do not depend
// on how the tree was built.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace lidar_slam {

class KdTree3 {
 public:
  KdTree3() = default;
  /// The points must be finite; their indices in `points` are what searches return.
  explicit KdTree3(const std::vector<Eigen::Vector3f>& points);

  std::size_t size() const { return records_.size(); }

  /// The min(k, size()) nearest points to q: their indices and squared distances (the float
  /// sum dx^2 + dy^2 + dz^2 of q - p, as squared_distance computes it), nearest first.
  void nearest(const Eigen::Vector3f& q, int k, std::vector<int>& indices,
               std::vector<float>& sq_dists) const;

 private:
  struct Record {
    float x, y, z;
    std::uint32_t index;
  };
  /// An inner node splits on `dim` at `split` (left: coordinate <= split, right: >= split);
  /// its left child is the next node, its right child `right`. A leaf (dim < 0) holds the
  /// records [begin, end).
  struct Node {
    float split;
    std::int32_t dim;
    std::uint32_t begin_or_right;
    std::uint32_t end;
  };

  std::uint32_t build(std::uint32_t begin, std::uint32_t end);

  std::vector<Record> records_;
  std::vector<Node> nodes_;
  std::vector<Record> scratch_;  ///< the build's partition buffer, empty after it
};

}  // namespace lidar_slam
