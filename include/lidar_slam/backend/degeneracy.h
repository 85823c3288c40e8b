#pragma once
// Zhang et al. 2016 degeneracy handling, as in LeGO-LOAM: directions of the normal equations
// with eigenvalues below a threshold are not constrained by the data, so the update is
// projected onto the well-constrained directions only.
#include <Eigen/Core>

namespace lidar_slam {

struct DegeneracyCheck {
  Eigen::MatrixXd projection;  ///< orthogonal projector onto the strong directions
  int weak_directions = 0;
  double min_eigenvalue = 0.0;
};

/// `normal_matrix` = J^T J (symmetric, n x n).
DegeneracyCheck check_degeneracy(const Eigen::MatrixXd& normal_matrix, double threshold);

}  // namespace lidar_slam
