#pragma once
// When in its sweep a point was measured, for clouds that carry no per-point time: a spinning
// head fires in azimuth order, so the azimuth past the sweep's start, in the turning
// direction, is the time (LeGO-LOAM, shared/reference/lego_loam.md section 5).
#include <cmath>

#include "lidar_slam/config/sensor_options.h"

namespace lidar_slam {

/// The direction and start of a sweep, resolved once from the sensor options.
struct SweepGeometry {
  float start_rad = 3.14159265F;  ///< azimuth of the first firing, counter-clockwise from +x
  bool clockwise = true;

  static SweepGeometry from(const SensorOptions& sensor);
};

/// Fraction of the sweep in [0, 1) at which azimuth `azimuth_rad` (atan2(y, x) in the sensor
/// frame) is reached. Inline, with the floor taken through an integer where that is exact
/// (projection calls it for every point of a cloud without time; the library floor was a
/// call each).
inline float sweep_fraction(float azimuth_rad, const SweepGeometry& sweep) {
  constexpr float kTwoPi = 6.28318530717958647692F;
  const float turned =
      sweep.clockwise ? sweep.start_rad - azimuth_rad : azimuth_rad - sweep.start_rad;
  float f = turned / kTwoPi;
  if (std::abs(f) < 8388608.F) {  // 2^23: the integer part is exact
    const auto i = static_cast<float>(static_cast<int>(f));
    f -= i > f ? i - 1.F : i;
  } else {
    f -= std::floor(f);
  }
  // The floor can leave exactly 1 after rounding a tiny negative turn.
  return f < 1.F ? f : 0.F;
}

}  // namespace lidar_slam
