#pragma once
// Stage times of run.json and the ground tables: wall milliseconds on the steady clock.
#include <chrono>

namespace lidar_slam {

/// Wall milliseconds from `start` (a std::chrono::steady_clock::now()) to now.
inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace lidar_slam
