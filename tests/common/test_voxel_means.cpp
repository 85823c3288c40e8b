// VoxelGrouping and voxel_means on hand-checked clouds (tests/backend/test_voxel_filter.cpp
// compares voxel_means with pcl::VoxelGrid on real sweeps).
#include "lidar_slam/common/voxel_means.h"

#include <gtest/gtest.h>

#include <vector>

namespace lidar_slam {
namespace {

const std::vector<Eigen::Vector3f> kCloud = {
    {0.05F, 0.05F, 0.F},   // voxel A
    {0.25F, 0.F, 0.F},     // voxel B: next in x
    {0.15F, 0.15F, 0.F},   // voxel A again, after B
    {0.F, 0.F, -0.1F},     // voxel C: lower in z, first in pcl::VoxelGrid's (z, y, x) order
    {-0.05F, 0.1F, 0.F}};  // voxel D: lower in x, same y and z as A

TEST(VoxelGrouping, VoxelsInTheOrderTheyFirstAppearWithTheirSumsAndFirstPoints) {
  VoxelGrouping<double> grouping;
  grouping.group(kCloud.size(), 0.2,
                 [](std::size_t i) -> const Eigen::Vector3f& { return kCloud[i]; });
  const auto& v = grouping.voxels();
  ASSERT_EQ(v.size(), 4U);
  EXPECT_EQ(v[0].head, 0U);
  EXPECT_EQ(v[0].count, 2U);
  EXPECT_TRUE(v[0].mean().isApprox(Eigen::Vector3f(0.1F, 0.1F, 0.F)));
  EXPECT_EQ(v[1].head, 1U);
  EXPECT_EQ(v[2].head, 3U);
  EXPECT_EQ(v[3].head, 4U);
  for (std::size_t i = 1; i < v.size(); ++i) {
    EXPECT_EQ(v[i].count, 1U);
    EXPECT_EQ(v[i].mean(), kCloud[v[i].head]);
  }
  grouping.sort_pcl_order();
  const std::vector<std::uint32_t> heads = {v[0].head, v[1].head, v[2].head, v[3].head};
  EXPECT_EQ(heads, (std::vector<std::uint32_t>{3, 4, 0, 1}));  // C, then D A B along x
}

TEST(VoxelGrouping, AKeptGroupingForgetsTheLastCloud) {
  // The table is reused through generations: the second cloud must not find the first's
  // voxels, however the two overlap.
  VoxelGrouping<float> grouping;
  grouping.group(kCloud.size(), 0.2,
                 [](std::size_t i) -> const Eigen::Vector3f& { return kCloud[i]; });
  // The same lowest corner (C's z, D's x), so voxel A has the same key in both clouds.
  const std::vector<Eigen::Vector3f> second = {
      kCloud[3], kCloud[4], {0.1F, 0.1F, 0.F}, {0.12F, 0.1F, 0.F}};
  grouping.group(second.size(), 0.2,
                 [&](std::size_t i) -> const Eigen::Vector3f& { return second[i]; });
  const auto& v = grouping.voxels();
  ASSERT_EQ(v.size(), 3U);
  EXPECT_EQ(v[0].count, 1U);  // C
  EXPECT_EQ(v[1].count, 1U);  // D
  EXPECT_EQ(v[2].head, 2U);   // A, found afresh
  EXPECT_EQ(v[2].count, 2U);
  EXPECT_TRUE(v[2].mean().isApprox(Eigen::Vector3f(0.11F, 0.1F, 0.F)));
  grouping.group(0, 0.2, [&](std::size_t i) -> const Eigen::Vector3f& { return second[i]; });
  EXPECT_TRUE(grouping.voxels().empty());
}

TEST(VoxelMeans, CopiesTheFirstMemberAndPlacesItAtTheMeanInPclOrder) {
  struct Tagged {
    Eigen::Vector3f p;
    int tag;
  };
  std::vector<Tagged> cloud;
  for (std::size_t i = 0; i < kCloud.size(); ++i) cloud.push_back({kCloud[i], static_cast<int>(i)});
  const std::vector<Tagged> out = voxel_means<float>(
      cloud, 0.2, [](const Tagged& t) -> const Eigen::Vector3f& { return t.p; },
      [](Tagged& t, const Eigen::Vector3f& mean) { t.p = mean; });
  ASSERT_EQ(out.size(), 4U);
  EXPECT_EQ(out[0].tag, 3);
  EXPECT_EQ(out[1].tag, 4);
  EXPECT_EQ(out[2].tag, 0);
  EXPECT_TRUE(out[2].p.isApprox(Eigen::Vector3f(0.1F, 0.1F, 0.F)));
  EXPECT_EQ(out[3].tag, 1);
}

}  // namespace
}  // namespace lidar_slam
