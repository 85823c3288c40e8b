#pragma once
// An RTK-GPS log of the antenna path: fixed, float and lost epochs.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/sim/random.h"
#include "lidar_slam/sim/scenario.h"

namespace lidar_slam::sim {

/// Fixes every 1 / rate seconds over [0, t_end] (sequence time). antenna_at(t) is the true
/// antenna position in world ENU metres; stamps are epoch0 + t + clock_offset; lat/lon/alt
/// come from the noisy ENU position through GeographicLib::LocalCartesian at the origin.
std::vector<GpsFix> simulate_gps(const GpsSpec& spec,
                                 const std::function<Eigen::Vector3d(double)>& antenna_at,
                                 double t_end, double epoch0, Rng& rng);

/// Fix quality the scenario gives to sequence time t (lost wins over float).
FixQuality fix_at(const GpsSpec& spec, double t);

}  // namespace lidar_slam::sim
