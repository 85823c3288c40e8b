#pragma once
// Levenberg-Marquardt for one Pose6 written on its 6x6 normal equations: the same minimiser
// Ceres runs for solve_pose (same residuals, robust losses, damping and step control), without
// a generic problem's per-residual bookkeeping. A scan-to-map solve has a few thousand
// one- and three-row residuals and two iterations, so Ceres spent most of its time building
// and walking its problem rather than on arithmetic (bench_pose_solver compares the two).
#include <Eigen/Core>
#include <vector>

#include "lidar_slam/backend/pose_solver.h"

namespace lidar_slam {

/// What either minimiser of solve_pose (Ceres or this one) hands back for the degeneracy
/// projection.
struct MinimiserResult {
  Pose6 pose = Pose6::Zero();  ///< before the degeneracy projection
  /// sum of rho'(s) J^T J at `pose` over the free parameters (what Ceres' Evaluate gives).
  Eigen::MatrixXd normal_matrix;
};

MinimiserResult minimise_on_normal_equations(const Pose6& start,
                                             const std::vector<LineMatch>& lines,
                                             const std::vector<PlaneMatch>& planes,
                                             const PoseSolveOptions& options);

}  // namespace lidar_slam
