#include "lidar_slam/frontend/sweep_time.h"

#include <cmath>

namespace lidar_slam {

SweepGeometry SweepGeometry::from(const SensorOptions& sensor) {
  SweepGeometry g;
  g.start_rad = static_cast<float>(sensor.sweep_start_deg * M_PI / 180.0);
  g.clockwise = sensor.spin != "counter_clockwise";
  return g;
}

float sweep_fraction(float azimuth_rad, const SweepGeometry& sweep) {
  constexpr float kTwoPi = 6.28318530717958647692F;
  const float turned =
      sweep.clockwise ? sweep.start_rad - azimuth_rad : azimuth_rad - sweep.start_rad;
  float f = turned / kTwoPi;
  f -= std::floor(f);
  // floor can leave exactly 1 after rounding a tiny negative turn.
  return f < 1.F ? f : 0.F;
}

}  // namespace lidar_slam
