#include "lidar_slam/backend/degeneracy.h"

#include <Eigen/Eigenvalues>

namespace lidar_slam {

DegeneracyCheck check_degeneracy(const Eigen::MatrixXd& normal_matrix, double threshold) {
  const auto n = normal_matrix.rows();
  DegeneracyCheck check;
  check.projection = Eigen::MatrixXd::Zero(n, n);
  if (n == 0) return check;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(normal_matrix);
  if (solver.info() != Eigen::Success || !normal_matrix.allFinite()) {
    check.weak_directions = static_cast<int>(n);  // no trustworthy direction: do not move
    check.min_eigenvalue = 0.0;
    return check;
  }
  check.min_eigenvalue = solver.eigenvalues()[0];
  // J^T J is symmetric, so its eigenvectors are orthonormal and LeGO-LOAM's V^-1 V' (rows of
  // weak eigenvectors zeroed) is the orthogonal projector onto the strong ones.
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::VectorXd v = solver.eigenvectors().col(i);
    if (solver.eigenvalues()[i] < threshold) {
      ++check.weak_directions;
    } else {
      check.projection += v * v.transpose();
    }
  }
  return check;
}

}  // namespace lidar_slam
