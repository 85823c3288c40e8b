// VoxelNeighbours against a brute-force search, and its keyframe bookkeeping.
#include "lidar_slam/backend/voxel_neighbours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace lidar_slam {
namespace {

std::vector<Eigen::Vector3f> random_points(std::size_t n, std::mt19937& rng, float extent) {
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Eigen::Vector3f> out;
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(u(rng), u(rng), 0.3F * u(rng));
  return out;
}

/// The k nearest of `cloud` within `radius`, by brute force.
std::vector<float> brute_force(const std::vector<Eigen::Vector3f>& cloud, const Eigen::Vector3f& q,
                               int k, double radius) {
  std::vector<float> sq;
  for (const Eigen::Vector3f& p : cloud) {
    const float d = (p - q).squaredNorm();
    if (d <= radius * radius) sq.push_back(d);
  }
  std::sort(sq.begin(), sq.end());
  if (sq.size() > static_cast<std::size_t>(k)) sq.resize(static_cast<std::size_t>(k));
  return sq;
}

TEST(VoxelNeighbours, NearestMatchesBruteForceWithinTheRadius) {
  std::mt19937 rng(7);
  // Leaf 0 means the smallest, 1 cm: no two of these points share one.
  const std::vector<Eigen::Vector3f> cloud = random_points(20000, rng, 10.0F);
  for (const double radius : {1.0, 2.0}) {
    VoxelNeighbours map(0.0, radius);
    map.insert(cloud, 0);
    ASSERT_EQ(map.size(), cloud.size());
    std::vector<Eigen::Vector3f> near;
    std::vector<float> sq;
    for (const Eigen::Vector3f& q : random_points(500, rng, 11.0F)) {
      for (const int k : {1, 5, 10}) {
        map.nearest(q, k, near, sq);
        const std::vector<float> expected = brute_force(cloud, q, k, radius);
        ASSERT_EQ(sq.size(), expected.size());
        for (std::size_t i = 0; i < sq.size(); ++i) {
          EXPECT_FLOAT_EQ(sq[i], expected[i]);
          EXPECT_FLOAT_EQ((near[i] - q).squaredNorm(), sq[i]);
        }
      }
    }
  }
}

TEST(VoxelNeighbours, ExtraCandidatesAndTheBoundCoverEveryOtherPoint) {
  std::mt19937 rng(11);
  const std::vector<Eigen::Vector3f> cloud = random_points(5000, rng, 5.0F);
  const double radius = 1.0;
  VoxelNeighbours map(0.0, radius);
  map.insert(cloud, 0);
  VoxelNeighbours::Neighbours found;
  int saw_next = 0;
  for (const Eigen::Vector3f& q : random_points(300, rng, 5.5F)) {
    for (const int k : {5, 10}) {
      map.nearest(q, k, 3, found);
      const std::vector<float> all = brute_force(cloud, q, static_cast<int>(cloud.size()), 1e9);
      const std::size_t n = found.points.size();
      ASSERT_LE(n, static_cast<std::size_t>(k + 3));
      ASSERT_EQ(found.orders.size(), n);
      // The returned are the nearest, in order (to float rounding: the brute force sums the
      // squares in another order).
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR(found.sq_dists[i], all[i], 1e-6F);
      }
      // At least k when k lie within the radius.
      if (all.size() >= static_cast<std::size_t>(k) &&
          all[static_cast<std::size_t>(k) - 1] < radius * radius * 0.999) {
        EXPECT_GE(n, static_cast<std::size_t>(k));
      }
      // No point not returned lies nearer than sqrt(next_sq).
      ASSERT_GT(found.next_sq, 0.0F);
      if (all.size() > n) {
        EXPECT_GE(all[n], found.next_sq * (1.0F - 1e-6F));
      }
      if (n > 0) {
        EXPECT_GE(found.next_sq, found.sq_dists.back());
      }
      if (n == static_cast<std::size_t>(k + 3) && std::abs(found.next_sq - all[n]) < 1e-6F) {
        ++saw_next;
      }
    }
  }
  EXPECT_GT(saw_next, 300);  // most queries see the first point beyond the extra ones
}

TEST(VoxelNeighbours, OnePointPerLeafAndTheNewestKeyframeWins) {
  VoxelNeighbours map(0.5, 1.0);
  map.insert({{0.1F, 0.1F, 0.1F}, {0.2F, 0.2F, 0.2F}, {0.7F, 0.1F, 0.1F}}, 0);
  EXPECT_EQ(map.size(), 2U);            // the first two share a 0.5 m voxel
  map.insert({{0.3F, 0.3F, 0.3F}}, 1);  // same voxel, newer keyframe: replaces keyframe 0's
  EXPECT_EQ(map.size(), 2U);
  std::vector<Eigen::Vector3f> near;
  std::vector<float> sq;
  map.nearest({0.3F, 0.3F, 0.3F}, 1, near, sq);
  ASSERT_EQ(near.size(), 1U);
  EXPECT_FLOAT_EQ(sq[0], 0.0F);
  // Keyframe 0 leaves: only the point it still holds goes.
  map.remove({{0.1F, 0.1F, 0.1F}, {0.2F, 0.2F, 0.2F}, {0.7F, 0.1F, 0.1F}}, 0);
  EXPECT_EQ(map.size(), 1U);
  map.nearest({0.7F, 0.1F, 0.1F}, 5, near, sq);
  ASSERT_EQ(near.size(), 1U);
  EXPECT_TRUE(near[0].isApprox(Eigen::Vector3f(0.3F, 0.3F, 0.3F)));
  map.remove({{0.3F, 0.3F, 0.3F}}, 1);
  EXPECT_EQ(map.size(), 0U);
  map.nearest({0.0F, 0.0F, 0.0F}, 5, near, sq);
  EXPECT_TRUE(near.empty());
}

TEST(VoxelNeighbours, InsertingAndRemovingKeyframesLeavesTheSameSearchAsBuildingOnce) {
  std::mt19937 rng(3);
  std::vector<std::vector<Eigen::Vector3f>> keyframes;
  for (int k = 0; k < 6; ++k) keyframes.push_back(random_points(3000, rng, 6.0F));
  VoxelNeighbours sliding(0.2, 1.0);
  for (int k = 0; k < 6; ++k) {
    sliding.insert(keyframes[static_cast<std::size_t>(k)], k);
    if (k >= 3) sliding.remove(keyframes[static_cast<std::size_t>(k - 3)], k - 3);
  }
  VoxelNeighbours fresh(0.2, 1.0);
  for (int k = 3; k < 6; ++k) fresh.insert(keyframes[static_cast<std::size_t>(k)], k);
  EXPECT_EQ(sliding.size(), fresh.size());
  std::vector<Eigen::Vector3f> a, b;
  std::vector<float> sa, sb;
  for (const Eigen::Vector3f& q : random_points(300, rng, 6.0F)) {
    sliding.nearest(q, 5, a, sa);
    fresh.nearest(q, 5, b, sb);
    ASSERT_EQ(sa, sb);
  }
}

TEST(VoxelNeighbours, NonFinitePointsAndQueriesAreIgnored) {
  VoxelNeighbours map(0.2, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  map.insert({{nan, 0.F, 0.F}, {0.F, 0.F, 0.F}}, 0);
  EXPECT_EQ(map.size(), 1U);
  std::vector<Eigen::Vector3f> near;
  std::vector<float> sq;
  map.nearest({nan, 0.F, 0.F}, 5, near, sq);
  EXPECT_TRUE(near.empty());
}

}  // namespace
}  // namespace lidar_slam
