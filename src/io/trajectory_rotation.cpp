#include "trajectory_rotation.h"

#include <Eigen/LU>
#include <Eigen/SVD>

namespace lidar_slam {

RotationFit nearest_rotation(const Eigen::Matrix3d& m) {
  // 1e-12 is far below any printed precision yet above the rounding noise (~1e-16) of a
  // rotation that went through a few products.
  constexpr double kAlreadyOrthonormal = 1e-12;
  const double orthonormality =
      (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality <= kAlreadyOrthonormal && m.determinant() > 0) return {m, 0.0};

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  // Flip the weakest axis when U V^T would be a reflection (det -1).
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d rotation = svd.matrixU() * d * svd.matrixV().transpose();
  return {rotation, (m - rotation).cwiseAbs().maxCoeff()};
}

}  // namespace lidar_slam
