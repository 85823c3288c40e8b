#pragma once
// Constant-velocity motion compensation: a point taken at fraction s of the sweep was seen from
// the pose interpolated a fraction s along the sweep's motion; moving it into the sweep-start
// frame removes the smear a moving sensor leaves in one sweep.
#include <Eigen/Geometry>

#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// `sweep_motion` = T_start_end, the motion during one sweep; each point's fraction of the
/// sweep is its `time` (from the cloud, or from its azimuth: frontend/sweep_time.h).
void deskew(FeatureCloud& cloud, const Eigen::Isometry3d& sweep_motion);
void deskew(Features& features, const Eigen::Isometry3d& sweep_motion);

}  // namespace lidar_slam
