#pragma once
// Voxel-grid downsampling: one point per occupied voxel, at the mean of the voxel's points.
// What pcl::VoxelGrid computes, in its order (z slowest, the grid aligned to multiples of the
// leaf), with the voxel indices and sums in `Real` (float is PCL's arithmetic; its sums run in
// the order of its unstable sort, these in point order), and without copying the cloud into
// and out of PCL's point type or a shared_ptr: bench_local_map's BM_VoxelFilter* compare.
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace lidar_slam {
namespace voxel_detail {

/// std::floor to an integer, without the library call (a key takes three per point).
inline std::int64_t floor_index(double v) {
  const auto i = static_cast<std::int64_t>(v);
  return i - (v < static_cast<double>(i) ? 1 : 0);
}

}  // namespace voxel_detail

/// The voxel means of `cloud` (finite positions, leaf > 0): each output point is a copy of
/// the first point of its voxel with its position set to the voxel's mean. `position(p)`
/// gives a point's Eigen::Vector3f, `place(p, mean)` sets it.
template <class Real, class P, class Position, class Place>
std::vector<P> voxel_means(const std::vector<P>& cloud, double leaf, Position position,
                           Place place) {
  using voxel_detail::floor_index;
  using Vector = Eigen::Matrix<Real, 3, 1>;
  if (cloud.empty()) return {};
  const Real inverse = Real(1) / static_cast<Real>(leaf);
  // One sortable integer per point: voxel indices (z, y, x) offset to be non-negative and
  // packed 21 bits each (2 million leaves along an axis, 400 km at 0.2 m).
  Vector low = position(cloud.front()).template cast<Real>();
  for (const P& p : cloud) low = low.cwiseMin(position(p).template cast<Real>());
  const std::int64_t low_x = floor_index(low.x() * inverse);
  const std::int64_t low_y = floor_index(low.y() * inverse);
  const std::int64_t low_z = floor_index(low.z() * inverse);
  constexpr std::int64_t kMask = (1 << 21) - 1;
  const auto key_of = [&](const Eigen::Vector3f& p) {
    const Vector v = p.template cast<Real>() * inverse;
    const std::int64_t ix = (floor_index(v.x()) - low_x) & kMask;
    const std::int64_t iy = (floor_index(v.y()) - low_y) & kMask;
    const std::int64_t iz = (floor_index(v.z()) - low_z) & kMask;
    return static_cast<std::uint64_t>((iz << 42) | (iy << 21) | ix);
  };
  // Points are summed into their voxel through a small open-addressing table, in point order
  // (so the sums are those of sorting every point by (voxel, index)); then only the voxels,
  // far fewer than the points, are sorted into PCL's order. Sorting the points themselves
  // cost twice PCL's radix sort on an unordered HDL-64E sweep.
  struct Voxel {
    std::uint64_t key;
    std::uint32_t head;  ///< first point
    std::uint32_t count;
    Vector sum;
  };
  std::vector<Voxel> voxels;
  std::size_t capacity = 16;
  while (capacity < 2 * cloud.size()) capacity *= 2;
  constexpr std::uint32_t kFree = ~std::uint32_t{0};
  std::vector<std::uint32_t> slot(capacity, kFree);  // table cell -> index in voxels
  std::vector<std::uint64_t> slot_key(capacity);
  const std::size_t mask = capacity - 1;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = position(cloud[i]);
    const std::uint64_t key = key_of(p);
    std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 20) & mask;
    while (slot[h] != kFree && slot_key[h] != key) h = (h + 1) & mask;
    if (slot[h] == kFree) {
      slot[h] = static_cast<std::uint32_t>(voxels.size());
      slot_key[h] = key;
      voxels.push_back({key, static_cast<std::uint32_t>(i), 1, p.template cast<Real>()});
    } else {
      Voxel& v = voxels[slot[h]];
      v.sum += p.template cast<Real>();
      ++v.count;
    }
  }
  struct Order {
    std::uint64_t key;
    std::uint32_t voxel;
    bool operator<(const Order& o) const { return key < o.key; }  // keys are unique
  };
  std::vector<Order> order(voxels.size());
  for (std::size_t v = 0; v < voxels.size(); ++v) {
    order[v] = {voxels[v].key, static_cast<std::uint32_t>(v)};
  }
  std::sort(order.begin(), order.end());
  std::vector<P> out;
  out.reserve(voxels.size());
  for (const Order& o : order) {
    const Voxel& v = voxels[o.voxel];
    P p = cloud[v.head];
    place(p, (v.sum / static_cast<Real>(v.count)).template cast<float>());
    out.push_back(p);
  }
  return out;
}

}  // namespace lidar_slam
