#pragma once
// Ceres residuals of a Pose6 against one correspondence, with analytic derivatives.
//
// Every residual of a solve is evaluated at the same pose, so R(x), t(x) and the three
// derivatives of R are computed once per pose in a shared PoseCache instead of once per
// residual: automatic differentiation spent most of the solve in sin/cos of 6-wide jets
// (bench_pose_solver). tests/backend/test_cost_functors.cpp checks these Jacobians against
// automatic differentiation of transform_point.
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose6.h"

namespace lidar_slam {

/// R = Rz(yaw) Ry(pitch) Rx(roll), t, and dR/d(roll, pitch, yaw) at the last pose asked for.
/// Not thread-safe: solves run on one thread (see pose_solver.cpp).
class PoseCache {
 public:
  void update(const double* x) {
    if (valid_ && std::equal(x, x + 6, x_.begin())) return;
    std::copy(x, x + 6, x_.begin());
    valid_ = true;
    const double cr = std::cos(x[0]), sr = std::sin(x[0]);
    const double cp = std::cos(x[1]), sp = std::sin(x[1]);
    const double cy = std::cos(x[2]), sy = std::sin(x[2]);
    Eigen::Matrix3d rx, ry, rz, drx, dry, drz;
    rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
    ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
    rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
    drx << 0, 0, 0, 0, -sr, -cr, 0, cr, -sr;
    dry << -sp, 0, cp, 0, 0, 0, -cp, 0, -sp;
    drz << -sy, -cy, 0, cy, -sy, 0, 0, 0, 0;
    rotation = rz * ry * rx;
    d_rotation[0] = rz * ry * drx;
    d_rotation[1] = rz * dry * rx;
    d_rotation[2] = drz * ry * rx;
    translation = Eigen::Vector3d(x[3], x[4], x[5]);
  }

  Eigen::Matrix3d rotation;
  std::array<Eigen::Matrix3d, 3> d_rotation;
  Eigen::Vector3d translation;

 private:
  std::array<double, 6> x_{};
  bool valid_ = false;
};

/// direction x (T p - on_line): a 3-vector whose norm is the point-to-line distance; smooth at
/// zero, unlike the distance itself. `jacobian` (3x6, row-major) may be null.
inline void line_residual(const LineMatch& m, const PoseCache& pose, double* residual,
                          double* jacobian) {
  const Eigen::Vector3d& u = m.direction;
  const Eigen::Vector3d q = pose.rotation * m.point + pose.translation;
  Eigen::Map<Eigen::Vector3d> r(residual);
  r = u.cross(q - m.on_line);
  if (jacobian == nullptr) return;
  Eigen::Map<Eigen::Matrix<double, 3, 6, Eigen::RowMajor>> j(jacobian);
  for (int i = 0; i < 3; ++i) j.col(i) = u.cross(pose.d_rotation[i] * m.point);
  for (int i = 0; i < 3; ++i) j.col(3 + i) = u.cross(Eigen::Vector3d::Unit(i));
}

/// Signed distance of T p from the plane, times the match's weight. `jacobian` (1x6) may be
/// null.
inline void plane_residual(const PlaneMatch& m, const PoseCache& pose, double* residual,
                           double* jacobian) {
  const Eigen::Vector3d& n = m.normal;
  const Eigen::Vector3d q = pose.rotation * m.point + pose.translation;
  residual[0] = m.weight * (n.dot(q) + m.offset);
  if (jacobian == nullptr) return;
  for (int i = 0; i < 3; ++i) jacobian[i] = m.weight * n.dot(pose.d_rotation[i] * m.point);
  for (int i = 0; i < 3; ++i) jacobian[3 + i] = m.weight * n[i];
}

/// line_residual as a Ceres cost function.
class PointToLineCost : public ceres::SizedCostFunction<3, 6> {
 public:
  PointToLineCost(const LineMatch& m, PoseCache& cache) : match_(m), cache_(cache) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    cache_.update(parameters[0]);
    line_residual(match_, cache_, residuals, jacobians != nullptr ? jacobians[0] : nullptr);
    return true;
  }

 private:
  LineMatch match_;
  PoseCache& cache_;
};

/// plane_residual as a Ceres cost function.
class PointToPlaneCost : public ceres::SizedCostFunction<1, 6> {
 public:
  PointToPlaneCost(const PlaneMatch& m, PoseCache& cache) : match_(m), cache_(cache) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    cache_.update(parameters[0]);
    plane_residual(match_, cache_, residuals, jacobians != nullptr ? jacobians[0] : nullptr);
    return true;
  }

 private:
  PlaneMatch match_;
  PoseCache& cache_;
};

}  // namespace lidar_slam
