#include <gtest/gtest.h>

#include "lidar_slam/backend/degeneracy.h"

namespace lidar_slam {
namespace {

TEST(Degeneracy, WellConstrainedProblemProjectsToIdentity) {
  Eigen::MatrixXd a(3, 3);
  a << 50, 1, 0, 1, 40, 2, 0, 2, 30;
  const DegeneracyCheck c = check_degeneracy(a, 10.0);
  EXPECT_EQ(c.weak_directions, 0);
  EXPECT_TRUE(c.projection.isApprox(Eigen::MatrixXd::Identity(3, 3), 1e-12));
}

TEST(Degeneracy, WeakDirectionIsRemovedFromTheUpdate) {
  // Strong along y and z, almost nothing along x.
  Eigen::MatrixXd a = Eigen::Vector3d(0.5, 200.0, 300.0).asDiagonal();
  const DegeneracyCheck c = check_degeneracy(a, 10.0);
  EXPECT_EQ(c.weak_directions, 1);
  EXPECT_DOUBLE_EQ(c.min_eigenvalue, 0.5);
  const Eigen::Vector3d update = c.projection * Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_NEAR(update.x(), 0.0, 1e-12);
  EXPECT_NEAR(update.y(), 2.0, 1e-12);
  EXPECT_NEAR(update.z(), 3.0, 1e-12);
}

TEST(Degeneracy, NonFiniteMatrixAllowsNoMotion) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(3, 3) * 100.0;
  a(1, 1) = std::numeric_limits<double>::quiet_NaN();
  const DegeneracyCheck c = check_degeneracy(a, 10.0);
  EXPECT_EQ(c.weak_directions, 3);
  EXPECT_TRUE(c.projection.isZero());
}

}  // namespace
}  // namespace lidar_slam
