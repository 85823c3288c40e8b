#pragma once
// Eigenvalues and one extreme eigenvector of a symmetric 3x3 matrix (a neighbourhood's
// covariance), without trigonometry.
//
// Scan-to-map fits decompose one covariance per match, about 4,000 a frame. Eigen's
// closed-form solver (SelfAdjointEigenSolver::computeDirect) takes an atan2, a sine and a
// cosine for the three roots of the characteristic cubic, and then builds all three
// eigenvectors; a fit needs one. Here the one root that fit needs is found by Newton's method
// on the normalised cubic, from the end of its interval where the iteration is monotone, the
// other two follow from the quadratic left after dividing it out, and only the eigenvector
// of that root is formed (bench_pose_solver: BM_Eigen3* compares the two).
#include <Eigen/Core>
#include <optional>

namespace lidar_slam {

struct ExtremeEigenpair {
  Eigen::Vector3d values;  ///< all three eigenvalues, ascending
  Eigen::Vector3d vector;  ///< unit eigenvector of the smallest or the largest of them
};

/// Eigenvalues of `a` and the unit eigenvector of its smallest one (a plane's normal), or
/// nothing when that eigenvector is not well determined: the next eigenvalue is within 1e-4
/// of the spread of the eigenvalues (their root mean square distance from their mean), or `a`
/// is a multiple of the identity or not finite. Only the lower triangle is read.
/// Accuracy, in units of that spread, for the extreme eigenvalue g from the next and the
/// other two h apart: the extreme eigenvalue to about 1e-16 / g, its vector to about
/// 1e-16 / g^2 rad, the other two to about 1e-16 / (g h) but never worse than 1e-7
/// (tests/backend/test_symmetric_eigen3.cpp).
std::optional<ExtremeEigenpair> smallest_eigenpair(const Eigen::Matrix3d& a);

/// The same for the largest eigenvalue (a line's direction).
std::optional<ExtremeEigenpair> largest_eigenpair(const Eigen::Matrix3d& a);

}  // namespace lidar_slam
