// KdTree3 against a brute-force search: random clouds, clouds with many equal distances and
// duplicate points, skewed clouds that force median splits, and the small cases.
#include "lidar_slam/backend/kd_tree3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "lidar_slam/backend/nearest_ranking.h"

namespace lidar_slam {
namespace {

/// The k nearest (squared distance, index), ties by index: what the tree must return.
std::vector<std::pair<float, int>> brute_force(const std::vector<Eigen::Vector3f>& cloud,
                                               const Eigen::Vector3f& q, int k) {
  std::vector<std::pair<float, int>> all;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    all.emplace_back(squared_distance(q, cloud[i]), static_cast<int>(i));
  }
  std::sort(all.begin(), all.end());
  all.resize(std::min(all.size(), static_cast<std::size_t>(k)));
  return all;
}

void expect_exact(const KdTree3& tree, const std::vector<Eigen::Vector3f>& cloud,
                  const std::vector<Eigen::Vector3f>& queries, const std::vector<int>& ks) {
  std::vector<int> indices;
  std::vector<float> sq;
  for (const Eigen::Vector3f& q : queries) {
    for (const int k : ks) {
      tree.nearest(q, k, indices, sq);
      const auto expected = brute_force(cloud, q, k);
      ASSERT_EQ(indices.size(), expected.size());
      ASSERT_EQ(sq.size(), expected.size());
      for (std::size_t i = 0; i < expected.size(); ++i) {
        ASSERT_EQ(sq[i], expected[i].first) << "k " << k << " rank " << i;
        ASSERT_EQ(indices[i], expected[i].second) << "k " << k << " rank " << i;
      }
    }
  }
}

std::vector<Eigen::Vector3f> uniform(std::size_t n, float extent, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Eigen::Vector3f> out;
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(u(rng), u(rng), 0.2F * u(rng));
  return out;
}

TEST(KdTree3, ExactOnARandomCloud) {
  std::mt19937 rng(3);
  const std::vector<Eigen::Vector3f> cloud = uniform(5000, 30.F, rng);
  const KdTree3 tree(cloud);
  EXPECT_EQ(tree.size(), cloud.size());
  expect_exact(tree, cloud, uniform(300, 35.F, rng), {1, 4, 9});
}

TEST(KdTree3, EqualDistancesComeInIndexOrder) {
  // A lattice with duplicates: queries on lattice points and half-way between see many ties,
  // which a search that skipped equal bounds or kept the first found would get wrong.
  std::vector<Eigen::Vector3f> cloud;
  for (int copy = 0; copy < 2; ++copy) {
    for (int x = 0; x < 12; ++x) {
      for (int y = 0; y < 12; ++y) {
        for (int z = 0; z < 3; ++z) {
          cloud.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
        }
      }
    }
  }
  std::shuffle(cloud.begin(), cloud.end(), std::mt19937(5));
  const KdTree3 tree(cloud);
  std::vector<Eigen::Vector3f> queries;
  for (int i = 0; i < 12; ++i) {
    queries.emplace_back(static_cast<float>(i), static_cast<float>(11 - i), 1.F);
    queries.emplace_back(static_cast<float>(i) + 0.5F, 5.5F, 0.5F);
  }
  expect_exact(tree, cloud, queries, {1, 2, 4, 7, 30});
}

TEST(KdTree3, SkewedAndDegenerateClouds) {
  std::mt19937 rng(7);
  // Coordinates growing geometrically: middle splits leave one side almost empty.
  std::vector<Eigen::Vector3f> skewed;
  for (int i = 0; i < 2000; ++i) {
    const float v = std::pow(1.01F, static_cast<float>(i));
    skewed.emplace_back(v, 0.001F * static_cast<float>(i % 7), 0.F);
  }
  expect_exact(KdTree3(skewed), skewed, uniform(100, 400.F, rng), {1, 4});
  // One point repeated: a single leaf, however large.
  const std::vector<Eigen::Vector3f> same(1000, Eigen::Vector3f(1.F, 2.F, 3.F));
  expect_exact(KdTree3(same), same, uniform(20, 5.F, rng), {1, 4, 9});
  // Points on a line along z only.
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 500; ++i) line.emplace_back(0.F, 0.F, 0.1F * static_cast<float>(i % 250));
  expect_exact(KdTree3(line), line, uniform(50, 30.F, rng), {1, 4});
}

TEST(KdTree3, SmallTreesAndEdgeCases) {
  std::vector<int> indices = {9};
  std::vector<float> sq = {9.F};
  const KdTree3 empty(std::vector<Eigen::Vector3f>{});
  empty.nearest({0.F, 0.F, 0.F}, 3, indices, sq);
  EXPECT_TRUE(indices.empty());
  EXPECT_TRUE(sq.empty());
  const std::vector<Eigen::Vector3f> three = {{0.F, 0.F, 0.F}, {3.F, 0.F, 0.F}, {1.F, 0.F, 0.F}};
  const KdTree3 tree(three);
  tree.nearest({2.9F, 0.F, 0.F}, 10, indices, sq);  // k beyond the size: all, nearest first
  EXPECT_EQ(indices, (std::vector<int>{1, 2, 0}));
  tree.nearest({2.9F, 0.F, 0.F}, 0, indices, sq);
  EXPECT_TRUE(indices.empty());
}

}  // namespace
}  // namespace lidar_slam
