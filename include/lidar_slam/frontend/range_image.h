#pragma once
// The sweep as a rows x columns image: row = beam (0 = lowest), column = azimuth bin with the
// forward direction (+x) in the centre column, growing counter-clockwise, wrapping.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/sensor_options.h"

namespace lidar_slam {

struct RangeImage {
  int rows = 0;
  int cols = 0;
  /// Range per cell (metres), +infinity where there is no return. Index = row * cols + col.
  std::vector<float> range;
  /// Point per cell in the vehicle frame (sensor.mount applied), NaN where no return.
  std::vector<Eigen::Vector3f> point;
  /// Per-point time since sweep start (s), NaN when unknown.
  std::vector<float> time;
  /// Index of the scan point that filled the cell, -1 where no return.
  std::vector<std::int32_t> source_index;

  int index(int row, int col) const { return row * cols + col; }
  bool valid(int cell) const { return range[static_cast<std::size_t>(cell)] <
                                       std::numeric_limits<float>::infinity(); }
};

}  // namespace lidar_slam
