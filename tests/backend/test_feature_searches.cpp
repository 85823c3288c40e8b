// FeatureSearches: k-d tree neighbours kept between the associations of an odometry step give
// what new searches give, and save the searches.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "lidar_slam/backend/feature_index.h"

namespace lidar_slam {
namespace {

std::vector<Eigen::Vector3f> random_cloud(std::size_t n, unsigned seed, float extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Eigen::Vector3f> out;
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(u(rng), u(rng), 0.2F * u(rng));
  return out;
}

/// The queries `cloud` moved by `shift`.
std::vector<Eigen::Vector3f> shifted(const std::vector<Eigen::Vector3f>& cloud,
                                     const Eigen::Vector3f& shift) {
  std::vector<Eigen::Vector3f> out;
  for (const Eigen::Vector3f& p : cloud) out.push_back(p + shift);
  return out;
}

TEST(FeatureSearches, KeptNeighboursGiveWhatNewSearchesGive) {
  const FeatureIndex index(random_cloud(3000, 1, 20.0F));
  const std::vector<Eigen::Vector3f> queries = random_cloud(400, 2, 20.0F);
  FeatureSearches kept(index, queries.size(), 10, true);
  FeatureSearches fresh(index, queries.size(), 10, false);
  std::vector<int> a, b;
  std::vector<float> sa, sb;
  // Small moves, as between associations, then one far past the kept neighbours.
  const float steps[] = {0.0F, 0.002F, 0.005F, 0.01F, 0.02F, 3.0F};
  for (const float step : steps) {
    const std::vector<Eigen::Vector3f> q = shifted(queries, {step, 0.5F * step, 0.0F});
    for (std::size_t i = 0; i < q.size(); ++i) {
      kept.nearest(i, q[i], a, sa);
      fresh.nearest(i, q[i], b, sb);
      ASSERT_EQ(a, b) << "point " << i << " at step " << step;
      ASSERT_EQ(sa, sb);
      ASSERT_EQ(a.size(), 10U);
    }
  }
  EXPECT_EQ(fresh.searches(), static_cast<long>(6 * queries.size()));
  // The first and the 3 m step search; the small steps mostly rank their kept neighbours.
  EXPECT_LT(kept.searches(), static_cast<long>(3 * queries.size()));
  EXPECT_GE(kept.searches(), static_cast<long>(2 * queries.size()));
}

TEST(FeatureSearches, ASmallCloudIsKeptWhole) {
  const FeatureIndex index(random_cloud(8, 3, 5.0F));  // fewer points than k + kExtra
  FeatureSearches kept(index, 1, 5, true);
  std::vector<int> idx;
  std::vector<float> sq;
  kept.nearest(0, {0, 0, 0}, idx, sq);
  EXPECT_EQ(idx.size(), 5U);
  // Every point of the index is kept, so any move is answered without a search.
  kept.nearest(0, {4, 4, 0}, idx, sq);
  std::vector<int> expected;
  std::vector<float> expected_sq;
  index.nearest({4, 4, 0}, 5, expected, expected_sq);
  EXPECT_EQ(idx, expected);
  EXPECT_EQ(kept.searches(), 1);
}

TEST(FeatureSearches, NonFiniteQueriesFindNothing) {
  const FeatureIndex index(random_cloud(100, 4, 5.0F));
  FeatureSearches kept(index, 1, 5, true);
  std::vector<int> idx;
  std::vector<float> sq;
  kept.nearest(0, {1, 1, 0}, idx, sq);
  ASSERT_EQ(idx.size(), 5U);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  kept.nearest(0, {nan, 1, 0}, idx, sq);
  EXPECT_TRUE(idx.empty());
}

}  // namespace
}  // namespace lidar_slam
