#pragma once
// When in its sweep a point was measured, for clouds that carry no per-point time: a spinning
// head fires in azimuth order, so the azimuth past the sweep's start, in the turning
// direction, is the time (LeGO-LOAM, shared/reference/lego_loam.md section 5).
#include "lidar_slam/config/sensor_options.h"

namespace lidar_slam {

/// The direction and start of a sweep, resolved once from the sensor options.
struct SweepGeometry {
  float start_rad = 3.14159265F;  ///< azimuth of the first firing, counter-clockwise from +x
  bool clockwise = true;

  static SweepGeometry from(const SensorOptions& sensor);
};

/// Fraction of the sweep in [0, 1) at which azimuth `azimuth_rad` (atan2(y, x) in the sensor
/// frame) is reached.
float sweep_fraction(float azimuth_rad, const SweepGeometry& sweep);

}  // namespace lidar_slam
