#pragma once
// Voxel-grid downsampling: one point per occupied voxel, at the mean of the voxel's points.
// What pcl::VoxelGrid computes, in its order (z slowest, the grid aligned to multiples of the
// leaf), with the voxel indices and sums in `Real` (float is PCL's arithmetic; its sums run in
// the order of its unstable sort, these in point order), and without copying the cloud into
// and out of PCL's point type or a shared_ptr: bench_local_map's BM_VoxelFilter* compare.
// (The order costs a fifth of the filter and nothing depends on it but float rounding, yet
// with the voxels in the order they first appear the simulated drives drifted more, campus
// 0.120 -> 0.191 % and the 1000-frame trail 0.458 -> 0.684 %, so the map and scan clouds keep
// it. The less-flat rows skip it, feature_extraction.cpp: that alone moved the gate's drifts
// by 0.006 % at most.)
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "lidar_slam/common/floor_index.h"

namespace lidar_slam {

/// Points grouped by voxel: each occupied voxel's first point, count and sum, in the order
/// the voxels first appear. Kept between calls, it allocates nothing once warm (the feature
/// extractor groups every row of every sweep).
template <class Real>
class VoxelGrouping {
 public:
  using Vector = Eigen::Matrix<Real, 3, 1>;
  struct Voxel {
    /// Voxel indices (z, y, x) from the cloud's lowest corner, 21 bits each: sorting by it is
    /// pcl::VoxelGrid's order.
    std::uint64_t key;
    std::uint32_t head;  ///< index of its first point
    std::uint32_t count;
    Vector sum;
    Eigen::Vector3f mean() const { return (sum / static_cast<Real>(count)).template cast<float>(); }
  };

  /// Groups points 0 .. n-1 (finite; position(i) is point i's Eigen::Vector3f) by `leaf`
  /// voxels (leaf > 0).
  template <class Position>
  void group(std::size_t n, double leaf, Position position) {
    voxels_.clear();
    if (n == 0) return;
    const Real inverse = Real(1) / static_cast<Real>(leaf);
    // Offset to be non-negative and packed 21 bits each (2 million leaves along an axis, 400
    // km at 0.2 m).
    Vector low = position(0).template cast<Real>();
    for (std::size_t i = 1; i < n; ++i) low = low.cwiseMin(position(i).template cast<Real>());
    const std::int64_t low_x = floor_index(low.x() * inverse);
    const std::int64_t low_y = floor_index(low.y() * inverse);
    const std::int64_t low_z = floor_index(low.z() * inverse);
    constexpr std::int64_t kMask = (1 << 21) - 1;
    // Points are summed into their voxel through an open-addressing table, in point order (so
    // the sums are those of sorting every point by (voxel, index)). A slot belongs to this
    // call only when it carries this call's generation, so the table is never cleared.
    std::size_t capacity = 16;
    int shift = 60;  // a slot is the top log2(capacity) bits of the key's product
    while (capacity < 2 * n) {
      capacity *= 2;
      --shift;
    }
    if (slots_.size() < capacity) slots_.assign(capacity, Slot{});
    if (++generation_ == 0) {  // wrapped: old generations could look current
      std::fill(slots_.begin(), slots_.end(), Slot{});
      generation_ = 1;
    }
    const std::size_t mask = capacity - 1;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f& p = position(i);
      const Vector v = p.template cast<Real>() * inverse;
      const std::uint64_t key = static_cast<std::uint64_t>(
          (((floor_index(v.z()) - low_z) & kMask) << 42) |
          (((floor_index(v.y()) - low_y) & kMask) << 21) | ((floor_index(v.x()) - low_x) & kMask));
      // The top bits of the product: lower ones ignore the key's high bits (z), and voxels
      // stacked along z then shared a slot and probed long runs.
      std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift);
      while (slots_[h].generation == generation_ && slots_[h].key != key) h = (h + 1) & mask;
      Slot& slot = slots_[h];
      if (slot.generation != generation_) {
        slot = {key, generation_, static_cast<std::uint32_t>(voxels_.size())};
        voxels_.push_back({key, static_cast<std::uint32_t>(i), 1, p.template cast<Real>()});
      } else {
        Voxel& voxel = voxels_[slot.voxel];
        voxel.sum += p.template cast<Real>();
        ++voxel.count;
      }
    }
  }

  /// Puts the voxels into pcl::VoxelGrid's order. Only the voxels, far fewer than the points,
  /// are sorted: sorting the points themselves cost twice PCL's radix sort on an unordered
  /// HDL-64E sweep.
  void sort_pcl_order() {
    std::sort(voxels_.begin(), voxels_.end(),
              [](const Voxel& a, const Voxel& b) { return a.key < b.key; });  // keys are unique
  }

  const std::vector<Voxel>& voxels() const { return voxels_; }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;  ///< 0: never used
    std::uint32_t voxel = 0;       ///< index in voxels_
  };
  std::vector<Slot> slots_;
  std::uint32_t generation_ = 0;
  std::vector<Voxel> voxels_;
};

/// The voxel means of `cloud` (finite positions, leaf > 0) in pcl::VoxelGrid's order: each
/// output point is a copy of the first point of its voxel with its position set to the
/// voxel's mean. `position(p)` gives a point's Eigen::Vector3f, `place(p, mean)` sets it.
template <class Real, class P, class Position, class Place>
std::vector<P> voxel_means(const std::vector<P>& cloud, double leaf, Position position,
                           Place place) {
  thread_local VoxelGrouping<Real> grouping;
  grouping.group(cloud.size(), leaf,
                 [&](std::size_t i) -> const Eigen::Vector3f& { return position(cloud[i]); });
  grouping.sort_pcl_order();
  std::vector<P> out;
  out.reserve(grouping.voxels().size());
  for (const auto& v : grouping.voxels()) {
    P p = cloud[v.head];
    place(p, v.mean());
    out.push_back(p);
  }
  return out;
}

}  // namespace lidar_slam
