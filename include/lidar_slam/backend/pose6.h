#pragma once
// Poses as 6-vectors [roll, pitch, yaw, x, y, z] (radians, metres), R = Rz(yaw) Ry(pitch) Rx(roll).
// This split is what LeGO-LOAM's two-step odometry needs: ground fixes [z, roll, pitch], edges
// fix [x, y, yaw]. Ground vehicles stay far from the pitch = +-90 deg singularity.
#include <Eigen/Geometry>
#include <cmath>

namespace lidar_slam {

using Pose6 = Eigen::Matrix<double, 6, 1>;

namespace pose6 {
constexpr int kRoll = 0, kPitch = 1, kYaw = 2, kX = 3, kY = 4, kZ = 5;
}  // namespace pose6

/// q = R(x) p + t(x); templated so Ceres can differentiate through it.
template <class T>
void transform_point(const T* x, const T* p, T* q) {
  using std::cos;
  using std::sin;
  const T cr = cos(x[0]), sr = sin(x[0]);
  const T cp = cos(x[1]), sp = sin(x[1]);
  const T cy = cos(x[2]), sy = sin(x[2]);
  q[0] = cy * cp * p[0] + (cy * sp * sr - sy * cr) * p[1] + (cy * sp * cr + sy * sr) * p[2] + x[3];
  q[1] = sy * cp * p[0] + (sy * sp * sr + cy * cr) * p[1] + (sy * sp * cr - cy * sr) * p[2] + x[4];
  q[2] = -sp * p[0] + cp * sr * p[1] + cp * cr * p[2] + x[5];
}

/// transform_point at one pose for many float points, computed in double: the sines and
/// cosines once, not once a point (they were a thirtieth of a mapping run). The matrix
/// entries are formed as transform_point forms them, so the results are the same bits.
class PoseTransform {
 public:
  explicit PoseTransform(const Pose6& x) {
    const double cr = std::cos(x[0]), sr = std::sin(x[0]);
    const double cp = std::cos(x[1]), sp = std::sin(x[1]);
    const double cy = std::cos(x[2]), sy = std::sin(x[2]);
    r_ << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,    //
        -sp, cp * sr, cp * cr;
    t_ = x.tail<3>();
  }

  Eigen::Vector3f operator()(const Eigen::Vector3f& p) const {
    const double x = p.x(), y = p.y(), z = p.z();
    const auto row = [&](int i) { return r_(i, 0) * x + r_(i, 1) * y + r_(i, 2) * z + t_[i]; };
    return {static_cast<float>(row(0)), static_cast<float>(row(1)), static_cast<float>(row(2))};
  }

 private:
  Eigen::Matrix3d r_;
  Eigen::Vector3d t_;
};

Eigen::Isometry3d to_isometry(const Pose6& x);
Pose6 to_pose6(const Eigen::Isometry3d& pose);
/// True when every entry of the pose is finite.
bool is_finite(const Eigen::Isometry3d& pose);

}  // namespace lidar_slam
