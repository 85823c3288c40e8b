// CloudMatcher: which points search the map again and which keep their result, and that
// keeping gives what a new search would.
#include "lidar_slam/backend/cloud_matcher.h"

#include <gtest/gtest.h>

#include <random>

namespace lidar_slam {
namespace {

int searches = 0;
float stable = 0.0F;  // what the stand-in search reports as MapSearch::stable_distance

/// Every point at x > 0 matches the plane x = 0; the others match nothing.
MapSearch<PlaneMatch> count_and_match(const Eigen::Vector3f& point, const Eigen::Vector3f& world,
                                      const VoxelNeighbours&, const MapMatchOptions&) {
  ++searches;
  MapSearch<PlaneMatch> s;
  s.stable_distance = stable;
  if (world.x() > 0.0F)
    s.match = PlaneMatch{point.cast<double>(), Eigen::Vector3d::UnitX(), -world.x()};
  return s;
}

Pose6 shifted(double dx) {
  Pose6 x = Pose6::Zero();
  x[pose6::kX] = dx;
  return x;
}

const VoxelNeighbours kMap(0.1, 1.0);  // never searched: count_and_match stands in for it
const std::vector<Eigen::Vector3f> kPoints = {{1, 0, 0}, {2, 0, 0}, {-1, 0, 0}};

/// A matcher on count_and_match whose searches report `stable_distance`, with the search
/// count set back to zero.
CloudMatcher<PlaneMatch> counting_matcher(float stable_distance, double reuse_distance,
                                          CloudMatcher<PlaneMatch>::Gate gate = nullptr) {
  CloudMatcher<PlaneMatch> m;
  m.reset(count_and_match, gate, {}, reuse_distance);
  searches = 0;
  stable = stable_distance;
  return m;
}

TEST(CloudMatcher, WithoutStableResultsEveryPointSearchesEveryTime) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.0F, 0.0);
  EXPECT_EQ(m.match(kPoints, shifted(0.0), kMap).size(), 2U);
  EXPECT_EQ(m.match(kPoints, shifted(0.0), kMap).size(), 2U);
  EXPECT_EQ(searches, 6);
}

TEST(CloudMatcher, PointsWithinTheirStableDistanceKeepTheirResult) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.01F, 0.0);
  const std::vector<PlaneMatch> first = m.match(kPoints, shifted(0.0), kMap);
  ASSERT_EQ(first.size(), 2U);
  EXPECT_EQ(searches, 3);
  // 5 mm: all three keep what they found, the unmatched one its "no match" too.
  const std::vector<PlaneMatch> second = m.match(kPoints, shifted(0.005), kMap);
  EXPECT_EQ(searches, 3);
  ASSERT_EQ(second.size(), 2U);
  EXPECT_DOUBLE_EQ(second[0].offset, first[0].offset);
  EXPECT_DOUBLE_EQ(second[1].offset, first[1].offset);
  // 2 cm from where they searched: all search again and find the planes at the new places.
  const std::vector<PlaneMatch> third = m.match(kPoints, shifted(0.02), kMap);
  EXPECT_EQ(searches, 6);
  ASSERT_EQ(third.size(), 2U);
  EXPECT_NEAR(third[0].offset, -1.02, 1e-6);
}

TEST(CloudMatcher, ReuseDistanceKeepsMatchesOnlyAndBeyondTheStableDistance) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.001F, 0.01);
  m.match(kPoints, shifted(0.0), kMap);
  EXPECT_EQ(searches, 3);
  // 5 mm is past the stable 1 mm: the matched points keep their planes (within the reuse
  // distance), the unmatched one searches again.
  m.match(kPoints, shifted(0.005), kMap);
  EXPECT_EQ(searches, 4);
}

TEST(CloudMatcher, TheGateIsAskedAtEveryPlace) {
  // Accepts a plane only while the point lies within 1.5 m of x = 0.
  const auto gate = [](const PlaneMatch&, const Eigen::Vector3f& world, const MapMatchOptions&) {
    return world.x() < 1.5F;
  };
  CloudMatcher<PlaneMatch> m = counting_matcher(1.0F, 0.0, gate);
  EXPECT_EQ(m.match(kPoints, shifted(0.0), kMap).size(), 1U);  // x = 2 is past the gate
  EXPECT_EQ(m.match(kPoints, shifted(0.6), kMap).size(), 0U);  // kept, but both now past it
  EXPECT_EQ(searches, 3);
}

TEST(CloudMatcher, KeptMatchesTakeTheNewPointAndResetForgetsThem) {
  CloudMatcher<PlaneMatch> m = counting_matcher(0.05F, 0.0);
  m.match({{1, 0, 0}}, shifted(0.0), kMap);
  // De-skew moves the point a little within a solve: the plane stays, the point follows.
  const std::vector<PlaneMatch> moved = m.match({{1.001F, 0, 0}}, shifted(0.0), kMap);
  EXPECT_EQ(searches, 1);
  ASSERT_EQ(moved.size(), 1U);
  EXPECT_NEAR(moved[0].point.x(), 1.001, 1e-6);
  // A new solve searches afresh, as does a cloud of another size.
  m.reset(count_and_match, nullptr, {}, 0.0);
  m.match({{1, 0, 0}}, shifted(0.0), kMap);
  EXPECT_EQ(searches, 2);
  m.match({{1, 0, 0}, {3, 0, 0}}, shifted(0.0), kMap);
  EXPECT_EQ(searches, 4);
}

/// search_plane_map, counted.
MapSearch<PlaneMatch> counted_plane_search(const Eigen::Vector3f& point,
                                           const Eigen::Vector3f& world, const VoxelNeighbours& map,
                                           const MapMatchOptions& options) {
  ++searches;
  return search_plane_map(point, world, map, options);
}

/// The kept results are those a new search gives, on a real map: a wavy ground with walls,
/// queried while the pose creeps as it does between the associations of a solve.
TEST(CloudMatcher, KeptResultsEqualNewSearchesOnARealMap) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-8.0F, 8.0F);
  std::vector<Eigen::Vector3f> cloud;
  for (int i = 0; i < 20000; ++i) {
    const float x = u(rng), y = u(rng);
    cloud.emplace_back(x, y, 0.1F * std::sin(x));         // ground
    cloud.emplace_back(x, 8.0F, 0.2F * (u(rng) + 8.0F));  // a wall
  }
  VoxelNeighbours map(0.2, 1.0);
  map.insert(cloud, 0);
  std::vector<Eigen::Vector3f> scan;
  for (int i = 0; i < 500; ++i) scan.emplace_back(u(rng), u(rng), 0.1F);
  for (int i = 0; i < 200; ++i) scan.emplace_back(u(rng), 7.9F, 0.2F * (u(rng) + 8.0F));
  MapMatchOptions options;
  options.min_plane_spread = 0.1;
  CloudMatcher<PlaneMatch> kept;
  kept.reset(counted_plane_search, nullptr, options, 0.0);
  searches = 0;
  int kept_matches = 0;
  for (int step = 0; step < 6; ++step) {
    Pose6 pose = Pose6::Zero();
    pose[pose6::kX] = 0.004 * step;
    pose[pose6::kYaw] = 0.0003 * step;
    const std::vector<PlaneMatch> a = kept.match(scan, pose, map);
    CloudMatcher<PlaneMatch> fresh;
    fresh.reset(search_plane_map, nullptr, options, 0.0);
    const std::vector<PlaneMatch> b = fresh.match(scan, pose, map);
    ASSERT_EQ(a.size(), b.size()) << "step " << step;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i].point.isApprox(b[i].point));
      const double same_side = a[i].normal.dot(b[i].normal) < 0.0 ? -1.0 : 1.0;  // one plane
      EXPECT_NEAR(same_side * a[i].normal.dot(b[i].normal), 1.0, 1e-9);
      EXPECT_NEAR(same_side * a[i].offset, b[i].offset, 1e-9);
    }
    kept_matches += static_cast<int>(a.size());
  }
  EXPECT_GT(kept_matches, 6 * 500);
  // And the keeping saved searches: a third of the 6 x 700 at least.
  EXPECT_LT(searches, 6 * 700 * 2 / 3);
}

}  // namespace
}  // namespace lidar_slam
