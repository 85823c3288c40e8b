#include "lidar_slam/backend/pose6.h"

namespace lidar_slam {

Eigen::Isometry3d to_isometry(const Pose6& x) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(x[pose6::kYaw], Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(x[pose6::kPitch], Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(x[pose6::kRoll], Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = x.tail<3>();
  return pose;
}

Pose6 to_pose6(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  Pose6 x;
  x[pose6::kRoll] = std::atan2(r(2, 1), r(2, 2));
  x[pose6::kPitch] = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  x[pose6::kYaw] = std::atan2(r(1, 0), r(0, 0));
  x.tail<3>() = pose.translation();
  return x;
}

bool is_finite(const Eigen::Isometry3d& pose) { return pose.matrix().allFinite(); }

}  // namespace lidar_slam
