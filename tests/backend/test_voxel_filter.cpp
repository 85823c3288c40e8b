#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "backend/pcl_voxel_grid.h"
#include "lidar_slam/backend/voxel_filter.h"

namespace lidar_slam {
namespace {

TEST(VoxelFilter, SameVoxelsAndCentroidsAsPclsVoxelGrid) {
  // A sweep-like cloud: points on rings around a vehicle far from the origin, with noise.
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.F, 0.02F);
  std::vector<Eigen::Vector3f> points;
  for (int ring = 0; ring < 16; ++ring) {
    for (int c = 0; c < 1800; ++c) {
      const float a = static_cast<float>(c) * 0.0034906585F;
      const float range = 4.F + 1.5F * static_cast<float>(ring) + noise(rng);
      points.emplace_back(310.F + range * std::cos(a), -120.F + range * std::sin(a),
                          2.F + 0.1F * static_cast<float>(ring) + noise(rng));
    }
  }
  for (const float leaf : {0.2F, 0.4F, 1.0F}) {
    const std::vector<Eigen::Vector3f> ours = voxel_filter(points, leaf);
    const std::vector<Eigen::Vector3f> reference = test::pcl_voxel_grid(points, leaf);
    // The same voxels in the same order; PCL sums each voxel's points in the order its
    // unstable sort leaves them, so the means agree to float rounding only (sums of a hundred
    // coordinates of 300 m).
    ASSERT_EQ(ours.size(), reference.size()) << leaf;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      ASSERT_LT((ours[i] - reference[i]).norm(), 5e-4F) << leaf << " voxel " << i;
    }
  }
}

TEST(VoxelFilter, NonFinitePointsAreDroppedAndZeroLeafKeepsAll) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Eigen::Vector3f> points = {
      {0.1F, 0.1F, 0.1F}, {nan, 0.F, 0.F}, {0.3F, 0.1F, 0.1F}, {5.F, 5.F, 5.F}};
  const std::vector<Eigen::Vector3f> out = voxel_filter(points, 1.0);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_TRUE(out[0].isApprox(Eigen::Vector3f(0.2F, 0.1F, 0.1F)));
  EXPECT_TRUE(out[1].isApprox(Eigen::Vector3f(5.F, 5.F, 5.F)));
  EXPECT_EQ(voxel_filter(points, 0.0).size(), points.size());
}

}  // namespace
}  // namespace lidar_slam
