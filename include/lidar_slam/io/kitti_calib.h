#pragma once
#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace lidar_slam {

/// Reads calib_imu_to_velo.txt ("R: 9 numbers", "T: 3 numbers"): maps IMU-frame points into
/// the Velodyne frame.
Eigen::Isometry3d read_kitti_rigid_calib(const std::string& path);
/// Finds calib_imu_to_velo.txt in DIR/calib/, DIR/ or DIR/.. ; empty if none.
std::optional<std::string> find_kitti_calib(const std::string& drive_dir,
                                            const std::string& file_name);

}  // namespace lidar_slam
