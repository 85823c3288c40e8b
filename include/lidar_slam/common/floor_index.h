#pragma once
// std::floor to an integer without the library call: voxel and cell keys take three per
// point (voxel_means.h, VoxelNeighbours), and the call was a measurable part of both.
#include <cstdint>

namespace lidar_slam {

/// floor(v) as an integer, for |v| < 2^63.
inline std::int64_t floor_index(double v) {
  const auto i = static_cast<std::int64_t>(v);
  return i - (v < static_cast<double>(i) ? 1 : 0);
}

}  // namespace lidar_slam
