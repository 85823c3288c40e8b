#pragma once
// The value types that flow out of io/ into the front end.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace lidar_slam {

/// One LiDAR return in the sensor frame (x forward, y left, z up, metres).
struct Point {
  float x = 0.F;
  float y = 0.F;
  float z = 0.F;
  float intensity = 0.F;
  /// Seconds since the start of the sweep; NaN when the file carries no per-point time.
  float time = std::numeric_limits<float>::quiet_NaN();
  /// Laser index (0 = lowest beam); -1 when the file carries no ring field.
  std::int16_t ring = -1;
};

/// One sweep as read from disk.
struct Scan {
  std::size_t index = 0;     // position in the sequence (0-based, after sorting)
  double stamp = 0.0;        // seconds; meaning set by the sequence's time source
  std::string path;          // file it came from (for messages)
  std::vector<Point> points;
  bool has_ring = false;
  bool has_time = false;
  std::size_t dropped_nonfinite = 0;  // NaN/Inf points removed while reading
  std::size_t dropped_origin = 0;     // (0,0,0) points removed while reading (not returns)
};

}  // namespace lidar_slam
