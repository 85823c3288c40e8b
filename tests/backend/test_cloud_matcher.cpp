// CloudMatcher: which points search the map again and which keep their match.
#include "lidar_slam/backend/cloud_matcher.h"

#include <gtest/gtest.h>

namespace lidar_slam {
namespace {

int searches = 0;

/// Every point at x > 0 matches the plane x = 0; the others match nothing.
std::optional<PlaneMatch> count_and_match(const Eigen::Vector3f& point,
                                          const Eigen::Vector3f& world, const VoxelNeighbours&,
                                          const MapMatchOptions&) {
  ++searches;
  if (world.x() <= 0.0F) return std::nullopt;
  return PlaneMatch{point.cast<double>(), Eigen::Vector3d::UnitX(), -world.x()};
}

Pose6 shifted(double dx) {
  Pose6 x = Pose6::Zero();
  x[pose6::kX] = dx;
  return x;
}

const VoxelNeighbours kMap(0.1, 1.0);  // never searched: count_and_match stands in for it
const std::vector<Eigen::Vector3f> kPoints = {{1, 0, 0}, {2, 0, 0}, {-1, 0, 0}};

/// A matcher on count_and_match with the search count set back to zero.
CloudMatcher<PlaneMatch> counting_matcher(double reuse_distance) {
  CloudMatcher<PlaneMatch> m;
  m.reset(count_and_match, {}, reuse_distance);
  searches = 0;
  return m;
}

TEST(CloudMatcher, AtZeroReuseEveryPointSearchesEveryTime) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.0);
  EXPECT_EQ(m.match(kPoints, shifted(0.0), kMap).size(), 2U);
  EXPECT_EQ(m.match(kPoints, shifted(0.0), kMap).size(), 2U);
  EXPECT_EQ(searches, 6);
}

TEST(CloudMatcher, MatchedPointsThatBarelyMovedKeepTheirPlane) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.01);
  const std::vector<PlaneMatch> first = m.match(kPoints, shifted(0.0), kMap);
  ASSERT_EQ(first.size(), 2U);
  EXPECT_EQ(searches, 3);
  // 5 mm: the two matched points keep their planes (offsets from the first search); the
  // unmatched one searches again.
  const std::vector<PlaneMatch> second = m.match(kPoints, shifted(0.005), kMap);
  EXPECT_EQ(searches, 4);
  ASSERT_EQ(second.size(), 2U);
  EXPECT_DOUBLE_EQ(second[0].offset, first[0].offset);
  EXPECT_DOUBLE_EQ(second[1].offset, first[1].offset);
  // 2 cm from where they searched: all search again and find the planes at the new places.
  const std::vector<PlaneMatch> third = m.match(kPoints, shifted(0.02), kMap);
  EXPECT_EQ(searches, 7);
  ASSERT_EQ(third.size(), 2U);
  EXPECT_NEAR(third[0].offset, -1.02, 1e-6);
}

TEST(CloudMatcher, KeptMatchesTakeTheNewPointAndResetForgetsThem) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.05);
  m.match({{1, 0, 0}}, shifted(0.0), kMap);
  // De-skew moves the point a little within a solve: the plane stays, the point follows.
  const std::vector<PlaneMatch> moved = m.match({{1.001F, 0, 0}}, shifted(0.0), kMap);
  EXPECT_EQ(searches, 1);
  ASSERT_EQ(moved.size(), 1U);
  EXPECT_NEAR(moved[0].point.x(), 1.001, 1e-6);
  // A new solve searches afresh, as does a cloud of another size.
  m.reset(count_and_match, {}, 0.05);
  m.match({{1, 0, 0}}, shifted(0.0), kMap);
  EXPECT_EQ(searches, 2);
  m.match({{1, 0, 0}, {3, 0, 0}}, shifted(0.0), kMap);
  EXPECT_EQ(searches, 4);
}

}  // namespace
}  // namespace lidar_slam
