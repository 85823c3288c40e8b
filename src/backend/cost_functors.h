#pragma once
// Ceres residuals of a Pose6 against one correspondence (automatic derivatives).
#include <ceres/autodiff_cost_function.h>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose6.h"

namespace lidar_slam {

/// direction x (T p - on_line): a 3-vector whose norm is the point-to-line distance; smooth at
/// zero, unlike the distance itself.
struct PointToLineCost {
  explicit PointToLineCost(const LineMatch& m) : match(m) {}

  template <class T>
  bool operator()(const T* pose, T* residual) const {
    const T p[3] = {T(match.point.x()), T(match.point.y()), T(match.point.z())};
    T q[3];
    transform_point(pose, p, q);
    const T d[3] = {q[0] - match.on_line.x(), q[1] - match.on_line.y(), q[2] - match.on_line.z()};
    const Eigen::Vector3d& u = match.direction;
    residual[0] = u.y() * d[2] - u.z() * d[1];
    residual[1] = u.z() * d[0] - u.x() * d[2];
    residual[2] = u.x() * d[1] - u.y() * d[0];
    return true;
  }

  static ceres::CostFunction* create(const LineMatch& m) {
    return new ceres::AutoDiffCostFunction<PointToLineCost, 3, 6>(new PointToLineCost(m));
  }

  LineMatch match;
};

/// Signed distance of T p from the plane, times the match's weight.
struct PointToPlaneCost {
  explicit PointToPlaneCost(const PlaneMatch& m) : match(m) {}

  template <class T>
  bool operator()(const T* pose, T* residual) const {
    const T p[3] = {T(match.point.x()), T(match.point.y()), T(match.point.z())};
    T q[3];
    transform_point(pose, p, q);
    residual[0] = match.weight * (match.normal.x() * q[0] + match.normal.y() * q[1] +
                                  match.normal.z() * q[2] + match.offset);
    return true;
  }

  static ceres::CostFunction* create(const PlaneMatch& m) {
    return new ceres::AutoDiffCostFunction<PointToPlaneCost, 1, 6>(new PointToPlaneCost(m));
  }

  PlaneMatch match;
};

}  // namespace lidar_slam
