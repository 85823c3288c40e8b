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
/// zero, unlike the distance itself.
class PointToLineCost : public ceres::SizedCostFunction<3, 6> {
 public:
  PointToLineCost(const LineMatch& m, PoseCache& cache) : match_(m), cache_(cache) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    cache_.update(parameters[0]);
    const Eigen::Vector3d& u = match_.direction;
    const Eigen::Vector3d q = cache_.rotation * match_.point + cache_.translation;
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = u.cross(q - match_.on_line);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, 6, Eigen::RowMajor>> j(jacobians[0]);
      for (int i = 0; i < 3; ++i) j.col(i) = u.cross(cache_.d_rotation[i] * match_.point);
      for (int i = 0; i < 3; ++i) j.col(3 + i) = u.cross(Eigen::Vector3d::Unit(i));
    }
    return true;
  }

 private:
  LineMatch match_;
  PoseCache& cache_;
};

/// Signed distance of T p from the plane, times the match's weight.
class PointToPlaneCost : public ceres::SizedCostFunction<1, 6> {
 public:
  PointToPlaneCost(const PlaneMatch& m, PoseCache& cache) : match_(m), cache_(cache) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    cache_.update(parameters[0]);
    const Eigen::Vector3d& n = match_.normal;
    const Eigen::Vector3d q = cache_.rotation * match_.point + cache_.translation;
    residuals[0] = match_.weight * (n.dot(q) + match_.offset);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < 3; ++i) {
        jacobians[0][i] = match_.weight * n.dot(cache_.d_rotation[i] * match_.point);
      }
      for (int i = 0; i < 3; ++i) jacobians[0][3 + i] = match_.weight * n[i];
    }
    return true;
  }

 private:
  PlaneMatch match_;
  PoseCache& cache_;
};

}  // namespace lidar_slam
