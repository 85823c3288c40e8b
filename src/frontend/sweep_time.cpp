#include "lidar_slam/frontend/sweep_time.h"

#include <cmath>

namespace lidar_slam {

SweepGeometry SweepGeometry::from(const SensorOptions& sensor) {
  SweepGeometry g;
  g.start_rad = static_cast<float>(sensor.sweep_start_deg * M_PI / 180.0);
  g.clockwise = sensor.spin != "counter_clockwise";
  return g;
}

}  // namespace lidar_slam
