#pragma once
// One solve of a pose (Pose6) against line and plane matches, with a subset of the six
// parameters held constant and weak directions projected out. Two minimisers of the same
// robust cost: Ceres' Levenberg-Marquardt, and the same iteration on the 6x6 normal equations
// (normal_equations_solver.h), several times faster on a few thousand residuals.
#include <string>
#include <vector>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose6.h"

namespace lidar_slam {

struct PoseSolveOptions {
  std::vector<int> free_parameters = {0, 1, 2, 3, 4, 5};  ///< indices into Pose6
  int max_iterations = 5;
  std::string robust_loss = "huber";  ///< none | huber | cauchy
  double robust_loss_scale = 0.1;
  double degeneracy_eigenvalue = 10.0;
  std::string solver = "ceres";  ///< ceres | normal_equations
};

struct PoseSolveResult {
  Pose6 pose = Pose6::Zero();
  int weak_directions = 0;
  bool finite = true;
};

/// Starts at `start`; the update (pose - start) is projected onto the directions whose J^T J
/// eigenvalue at the solution is >= the threshold. A non-finite solution returns `start`.
PoseSolveResult solve_pose(const Pose6& start, const std::vector<LineMatch>& lines,
                           const std::vector<PlaneMatch>& planes, const PoseSolveOptions& options);

}  // namespace lidar_slam
