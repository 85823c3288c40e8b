#pragma once
// Test helper: the OXTS INS reference of a KITTI raw drive, built independently of eval/
// (velocities vf, vl, vu of a level, heading-aligned frame, rotated by yaw and integrated over
// the OXTS stamps), and the end-point drift of a LiDAR trajectory against it.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lidar_slam/common/trajectory.h"

namespace lidar_slam::testing {

struct OxtsReference {
  std::vector<Eigen::Isometry3d> imu_poses;  ///< T_world_imu per frame (ENU, yaw 0 = east)
  Eigen::Isometry3d imu_velo = Eigen::Isometry3d::Identity();  ///< T_imu_velo
  double path_length = 0.0;
};

inline double seconds_of_day(const std::string& line) {
  int h = 0, m = 0;
  double s = 0.0;
  std::sscanf(line.c_str() + 11, "%d:%d:%lf", &h, &m, &s);
  return h * 3600.0 + m * 60.0 + s;
}

inline OxtsReference load_oxts_reference(const std::string& drive) {
  OxtsReference ref;
  std::ifstream times(drive + "/oxts/timestamps.txt");
  std::vector<double> stamps;
  for (std::string line; std::getline(times, line);) {
    if (line.size() > 11) stamps.push_back(seconds_of_day(line));
  }
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_velocity = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "/oxts/data/%010zu.txt", i);
    std::ifstream in(drive + name);
    std::vector<double> v(30, 0.0);
    for (double& x : v) in >> x;
    const double roll = v[3], pitch = v[4], yaw = v[5];
    const Eigen::Vector3d velocity =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(v[8], v[9], v[10]);
    if (i > 0) {  // trapezoid between the two records
      const Eigen::Vector3d step = 0.5 * (velocity + last_velocity) * (stamps[i] - stamps[i - 1]);
      position += step;
      ref.path_length += step.norm();
    }
    last_velocity = velocity;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = position;
    ref.imu_poses.push_back(pose);
  }
  // calib_imu_to_velo.txt: R, T map IMU coordinates into LiDAR coordinates.
  std::ifstream calib(drive + "/calib/calib_imu_to_velo.txt");
  Eigen::Isometry3d velo_imu = Eigen::Isometry3d::Identity();
  for (std::string line; std::getline(calib, line);) {
    std::istringstream s(line.substr(line.find(':') + 1));
    if (line.rfind("R:", 0) == 0) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) s >> velo_imu.matrix()(r, c);
    } else if (line.rfind("T:", 0) == 0) {
      for (int r = 0; r < 3; ++r) s >> velo_imu.matrix()(r, 3);
    }
  }
  ref.imu_velo = velo_imu.inverse();
  return ref;
}

/// End-point error (m) of `trajectory` (LiDAR poses, frame 0 = origin, frames first..) after
/// placing its start at the reference LiDAR pose of frame `first`.
inline double end_point_error(const OxtsReference& ref, const Trajectory& trajectory,
                              std::size_t first = 0) {
  const std::size_t last = first + trajectory.size() - 1;
  const Eigen::Isometry3d start = ref.imu_poses[first] * ref.imu_velo;
  const Eigen::Isometry3d end = ref.imu_poses[last] * ref.imu_velo;
  const Eigen::Isometry3d estimated = start * trajectory.back().pose;
  return (estimated.translation() - end.translation()).norm();
}

}  // namespace lidar_slam::testing
