#pragma once
#include <string>
#include <vector>

#include "lidar_slam/common/trajectory.h"

namespace lidar_slam {

/// TUM: "t x y z qx qy qz qw" per line; '#' comments allowed.
Trajectory read_tum(const std::string& path);
void write_tum(const std::string& path, const Trajectory& trajectory);
/// What write_tum writes: a header comment, then one line per pose (stamps to 1 ns, positions
/// exact, quaternions to 9 digits).
std::string tum_text(const Trajectory& trajectory);
/// KITTI: 12 numbers per line (row-major 3x4). Stamps come from a times file (one number per
/// line) when given, else they are the line index times `period`.
Trajectory read_kitti_poses(const std::string& path, const std::string& times_path = "",
                            double period = 0.1);
void write_kitti_poses(const std::string& path, const Trajectory& trajectory);
void write_times(const std::string& path, const Trajectory& trajectory);
/// Dispatches on content: 8 columns = TUM, 12 = KITTI.
Trajectory read_trajectory(const std::string& path, const std::string& times_path = "");

}  // namespace lidar_slam
