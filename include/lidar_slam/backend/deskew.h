#pragma once
// Constant-velocity motion compensation: a point taken at fraction s of the sweep was seen from
// the pose interpolated a fraction s along the sweep's motion; moving it into the sweep-start
// frame removes the smear a moving sensor leaves in one sweep.
#include <Eigen/Geometry>

#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// Fraction of a counter-clockwise sweep that starts and ends behind the sensor (-x), the
/// fallback when the cloud carries no per-point time.
float azimuth_fraction(const Eigen::Vector3f& p);

/// `sweep_motion` = T_start_end, the motion during one sweep (the constant-velocity prior).
/// Points with time == 0 use azimuth_fraction when `time_from_azimuth` is set.
void deskew(FeatureCloud& cloud, const Eigen::Isometry3d& sweep_motion, bool time_from_azimuth);
void deskew(Features& features, const Eigen::Isometry3d& sweep_motion, bool time_from_azimuth);

}  // namespace lidar_slam
