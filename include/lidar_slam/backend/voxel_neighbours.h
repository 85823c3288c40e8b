#pragma once
// An incrementally updated map cloud with exact k-nearest-neighbour search inside a fixed
// radius: the local map of scan-to-map matching.
//
// Why not a k-d tree: the local map changes at every keyframe. Rebuilding it from all keyframes
// (de-duplicating voxels, then building FLANN's tree) cost about 200 ms per keyframe on the
// KITTI drive (50 keyframes, 212k points); here a keyframe costs only its own points, inserted
// once and removed once (bench_local_map compares the two).
//
// Points are thinned to one per `leaf` voxel, the newest keyframe's point winning. They are
// bucketed in cubic cells of twice the search radius; a query scans the cells overlapping the
// cube around its ball (at most 8), so the search is exact. Ties are broken by insertion order, so
// results are deterministic.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "lidar_slam/backend/cell_table.h"
#include "lidar_slam/backend/nearest_ranking.h"

namespace lidar_slam {

class VoxelNeighbours {
 public:
  VoxelNeighbours() = default;
  /// `leaf`: thinning voxel (0 keeps every point); `radius`: the largest search radius used.
  VoxelNeighbours(double leaf, double radius);

  /// Adds world-frame points owned by `owner` (a keyframe id, 0 or more).
  void insert(const std::vector<Eigen::Vector3f>& points, int owner);
  /// Removes the points `owner` still holds (those not replaced by a newer keyframe).
  void remove(const std::vector<Eigen::Vector3f>& points, int owner);

  /// What a search found around a query point, nearest first.
  struct Neighbours {
    std::vector<Eigen::Vector3f> points;
    std::vector<float> sq_dists;        ///< squared_distance to the query
    std::vector<std::uint32_t> orders;  ///< each point's insertion sequence, the tie-break
    /// No other map point lies closer than sqrt(next_sq) to the query: the distance of the
    /// first point not returned, or the radius searched when there was none within it.
    float next_sq = 0.0F;
  };

  /// The k + extra nearest points within `radius` of q, nearest first; fewer when fewer lie
  /// within. The first k are found exactly as nearest() finds them; the extra ones, with
  /// next_sq, let a caller find the k nearest of a point near q again without a search
  /// (CloudMatcher). At least k are returned when k lie within the radius.
  void nearest(const Eigen::Vector3f& q, int k, int extra, Neighbours& out) const;
  /// The k nearest points within `radius` of q, nearest first; fewer when fewer lie within.
  void nearest(const Eigen::Vector3f& q, int k, std::vector<Eigen::Vector3f>& points,
               std::vector<float>& sq_dists) const;

  std::size_t size() const { return size_; }
  double radius() const { return radius_; }

 private:
  /// 16 bytes, so a cell's scan reads as few cache lines as it can (it is most of a query),
  /// and the ball test reads the entries as records of four floats (voxel_neighbours.cpp).
  struct Entry {
    Eigen::Vector3f p;
    /// Insertion sequence, the tie-break. It wraps after 2^32 insertions (over a million
    /// keyframes), which would change only which of two equidistant points comes first.
    std::uint32_t order;
  };
  /// Who holds a thinning voxel: its keyframe, the cell of its point and the point itself,
  /// which identifies the entry to erase.
  struct Owner {
    int keyframe = -1;
    std::uint64_t cell = 0;
    Eigen::Vector3f p = Eigen::Vector3f::Zero();
  };

  std::uint64_t cell_key(const Eigen::Vector3f& p) const;
  std::uint64_t leaf_key(const Eigen::Vector3f& p) const;
  void erase_from_cell(const Owner& held);

  double leaf_ = 0.0, radius_ = 1.0;
  double inv_leaf_ = 0.0, inv_cell_ = 0.5;  ///< cells are twice the radius
  CellTable<std::vector<Entry>> cells_;
  CellTable<Owner> leaves_;  ///< thinning voxel -> who holds it
  std::uint32_t next_order_ = 0;
  std::size_t size_ = 0;
};

}  // namespace lidar_slam
