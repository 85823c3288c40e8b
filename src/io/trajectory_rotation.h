#pragma once
// Rotation matrices read from text are only orthonormal to the printed precision (KITTI prints
// 6-7 digits); the readers replace them by the nearest rotation.
#include <Eigen/Core>

namespace lidar_slam {

struct RotationFit {
  Eigen::Matrix3d rotation;
  double deviation = 0.0;  ///< largest |m - rotation| entry; about 2 for a reflection
};

/// The rotation nearest to m in the Frobenius norm (SVD). A matrix that already is a rotation
/// to double precision is returned unchanged, so re-reading a written file is exact.
RotationFit nearest_rotation(const Eigen::Matrix3d& m);

}  // namespace lidar_slam
