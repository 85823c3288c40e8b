// CloudMatcher: ranking kept candidates again gives, bit for bit, what new searches give, and
// saves the searches.
#include "lidar_slam/backend/cloud_matcher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lidar_slam {
namespace {

/// A wavy ground and a wall, 0.2 m thinning: the shapes a scan meets.
VoxelNeighbours ground_and_wall() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-8.0F, 8.0F);
  std::vector<Eigen::Vector3f> cloud;
  for (int i = 0; i < 20000; ++i) {
    const float x = u(rng), y = u(rng);
    cloud.emplace_back(x, y, 0.1F * std::sin(x));
    cloud.emplace_back(x, 8.0F, 0.2F * (u(rng) + 8.0F));
  }
  VoxelNeighbours map(0.2, 1.0);
  map.insert(cloud, 0);
  return map;
}

/// Points on the ground and the wall, and some far above everything (no neighbours).
std::vector<Eigen::Vector3f> scan_points() {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-7.5F, 7.5F);
  std::vector<Eigen::Vector3f> scan;
  for (int i = 0; i < 500; ++i) scan.emplace_back(u(rng), u(rng), 0.1F);
  for (int i = 0; i < 200; ++i) scan.emplace_back(u(rng), 7.9F, 0.2F * (u(rng) + 8.0F));
  for (int i = 0; i < 20; ++i) scan.emplace_back(u(rng), u(rng), 30.0F);
  return scan;
}

MapMatchOptions plane_options() {
  MapMatchOptions o;
  o.min_plane_spread = 0.1;
  return o;
}

Pose6 pose_at(double x, double yaw) {
  Pose6 p = Pose6::Zero();
  p[pose6::kX] = x;
  p[pose6::kYaw] = yaw;
  return p;
}

CloudMatcher<PlaneMatch> plane_matcher(bool reuse, CloudMatcher<PlaneMatch>::Gate gate = nullptr) {
  CloudMatcher<PlaneMatch> m;
  m.reset(fit_plane, gate, plane_options(), reuse);
  return m;
}

void expect_same_bits(const std::vector<PlaneMatch>& a, const std::vector<PlaneMatch>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].point, b[i].point);
    EXPECT_EQ(a[i].normal, b[i].normal);
    EXPECT_EQ(a[i].offset, b[i].offset);
  }
}

TEST(CloudMatcher, KeptCandidatesGiveWhatNewSearchesGive) {
  const VoxelNeighbours map = ground_and_wall();
  const std::vector<Eigen::Vector3f> scan = scan_points();
  CloudMatcher<PlaneMatch> kept = plane_matcher(true);
  CloudMatcher<PlaneMatch> fresh = plane_matcher(false);
  std::size_t matched = 0;
  // The estimate creeps as it does between associations: millimetres and hundredths of a
  // degree.
  for (int step = 0; step < 6; ++step) {
    const Pose6 pose = pose_at(0.004 * step, 0.0003 * step);
    const std::vector<PlaneMatch> a = kept.match(scan, pose, map);
    const std::vector<PlaneMatch> b = fresh.match(scan, pose, map);
    expect_same_bits(a, b);
    matched += a.size();
  }
  EXPECT_GT(matched, 6U * 650U);  // nearly every ground and wall point, none of those above
  EXPECT_EQ(fresh.searches(), static_cast<long>(6 * scan.size()));
  // The kept matcher searched once a point, and again only where its candidates could no
  // longer be trusted (the points without neighbours search every time).
  EXPECT_LT(kept.searches(), static_cast<long>(scan.size() + 6 * 20 + 6 * 50));
}

// LocalMap searches a margin beyond the gate (1 m here, 0.1 m margin): a point without k map
// points inside its gate then has all of those within 1.1 m, and while it moves less than the
// margin it is known to have no match without a search. Points between 0.9 and 1.05 m above
// the ground have their k-th neighbour on either side of the gate.
TEST(CloudMatcher, PointsWithoutMatchSearchOnceWhenTheMapSearchesBeyondTheGate) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-8.0F, 8.0F);
  std::vector<Eigen::Vector3f> cloud;
  for (int i = 0; i < 20000; ++i) cloud.emplace_back(u(rng), u(rng), 0.0F);
  VoxelNeighbours map(0.2, 1.1);
  map.insert(cloud, 0);
  std::vector<Eigen::Vector3f> scan;
  for (int i = 0; i < 300; ++i) scan.emplace_back(u(rng) * 0.8F, u(rng) * 0.8F, 0.1F);
  for (int i = 0; i < 300; ++i) {
    scan.emplace_back(u(rng) * 0.8F, u(rng) * 0.8F, 0.9F + 0.0005F * static_cast<float>(i));
  }
  for (int i = 0; i < 50; ++i) scan.emplace_back(u(rng), u(rng), 30.0F);
  CloudMatcher<PlaneMatch> kept = plane_matcher(true);
  CloudMatcher<PlaneMatch> fresh = plane_matcher(false);
  std::size_t matched = 0;
  for (int step = 0; step < 6; ++step) {
    // The points rise 4 mm a step: some of those near the gate lose their match.
    Pose6 pose = pose_at(0.004 * step, 0.0003 * step);
    pose[pose6::kZ] = 0.004 * step;
    const std::vector<PlaneMatch> a = kept.match(scan, pose, map);
    const std::vector<PlaneMatch> b = fresh.match(scan, pose, map);
    expect_same_bits(a, b);
    matched += a.size();
  }
  EXPECT_GT(matched, 6U * 350U);  // the low ones and the high ones inside the gate
  EXPECT_LT(matched, 6U * 500U);  // those far above and the highest have none
  // Far above everything: one search each with the margin, one each step without it.
  const std::vector<Eigen::Vector3f> far(scan.end() - 50, scan.end());
  VoxelNeighbours no_margin(0.2, 1.0);
  no_margin.insert(cloud, 0);
  CloudMatcher<PlaneMatch> beyond = plane_matcher(true);
  CloudMatcher<PlaneMatch> at_gate = plane_matcher(true);
  for (int step = 0; step < 6; ++step) {
    EXPECT_TRUE(beyond.match(far, pose_at(0.004 * step, 0.0), map).empty());
    EXPECT_TRUE(at_gate.match(far, pose_at(0.004 * step, 0.0), no_margin).empty());
  }
  EXPECT_EQ(beyond.searches(), 50);
  EXPECT_EQ(at_gate.searches(), 6 * 50);
}

TEST(CloudMatcher, PointsThatMoveFarSearchAgainAndStillAgree) {
  const VoxelNeighbours map = ground_and_wall();
  const std::vector<Eigen::Vector3f> scan = scan_points();
  CloudMatcher<PlaneMatch> kept = plane_matcher(true);
  CloudMatcher<PlaneMatch> fresh = plane_matcher(false);
  kept.match(scan, pose_at(0.0, 0.0), map);
  const long first = kept.searches();
  // Half a metre is past any point's kept candidates (0.2 m map spacing).
  const std::vector<PlaneMatch> a = kept.match(scan, pose_at(0.5, 0.0), map);
  const std::vector<PlaneMatch> b = fresh.match(scan, pose_at(0.5, 0.0), map);
  expect_same_bits(a, b);
  EXPECT_EQ(kept.searches(), 2 * first);
}

TEST(CloudMatcher, TheGateIsAskedAtEveryPlace) {
  const VoxelNeighbours map = ground_and_wall();
  // Accepts a match only while its point lies at x < 0.
  const auto gate = [](const PlaneMatch&, const Eigen::Vector3f& world, const MapMatchOptions&) {
    return world.x() < 0.0F;
  };
  std::vector<Eigen::Vector3f> scan = scan_points();
  for (int i = 0; i < 30; ++i) scan.emplace_back(-0.005F, -7.0F + 0.5F * i, 0.1F);  // just left
  CloudMatcher<PlaneMatch> m = plane_matcher(true, gate);
  const std::size_t at_zero = m.match(scan, pose_at(0.0, 0.0), map).size();
  // 1 cm to the right: the candidates are still good, but points that crossed x = 0 drop out.
  const std::size_t moved = m.match(scan, pose_at(0.01, 0.0), map).size();
  CloudMatcher<PlaneMatch> fresh = plane_matcher(false, gate);
  EXPECT_EQ(moved, fresh.match(scan, pose_at(0.01, 0.0), map).size());
  EXPECT_LE(moved + 20, at_zero);  // the 30 just left of x = 0 crossed it
}

TEST(CloudMatcher, KeptMatchesTakeTheNewPointAndResetForgetsThem) {
  const VoxelNeighbours map = ground_and_wall();
  CloudMatcher<PlaneMatch> m = plane_matcher(true);
  m.match({{1, 1, 0.1F}}, pose_at(0.0, 0.0), map);
  // De-skew moves the point a little within a solve: the plane stays, the point follows.
  const std::vector<PlaneMatch> moved = m.match({{1.001F, 1, 0.1F}}, pose_at(0.0, 0.0), map);
  EXPECT_EQ(m.searches(), 1);
  ASSERT_EQ(moved.size(), 1U);
  EXPECT_NEAR(moved[0].point.x(), 1.001, 1e-6);
  // A new solve searches afresh, as does a cloud of another size.
  m.reset(fit_plane, nullptr, plane_options(), true);
  m.match({{1, 1, 0.1F}}, pose_at(0.0, 0.0), map);
  EXPECT_EQ(m.searches(), 1);
  m.match({{1, 1, 0.1F}, {2, 2, 0.1F}}, pose_at(0.0, 0.0), map);
  EXPECT_EQ(m.searches(), 3);
}

TEST(CloudMatcher, EdgesKeepTheirLinesExactlyToo) {
  // Three poles along z, 0.2 m apart vertically, and edge points beside them.
  std::vector<Eigen::Vector3f> poles;
  for (int i = 0; i < 40; ++i) {
    for (const float x : {0.0F, 3.0F, 6.0F}) poles.emplace_back(x, 0.0F, 0.2F * i);
  }
  VoxelNeighbours map(0.1, 1.0);
  map.insert(poles, 0);
  std::vector<Eigen::Vector3f> scan;
  for (int i = 0; i < 30; ++i) {
    for (const float x : {0.05F, 3.05F, 6.05F}) scan.emplace_back(x, 0.05F, 0.25F * i + 0.1F);
  }
  MapMatchOptions options;
  options.max_line_distance = 0.3;
  CloudMatcher<LineMatch> kept, fresh;
  kept.reset(fit_edge, near_line, options, true);
  fresh.reset(fit_edge, near_line, options, false);
  for (int step = 0; step < 4; ++step) {
    const Pose6 pose = pose_at(0.003 * step, 0.0);
    const std::vector<LineMatch> a = kept.match(scan, pose, map);
    const std::vector<LineMatch> b = fresh.match(scan, pose, map);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GT(a.size(), 60U);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].on_line, b[i].on_line);
      EXPECT_EQ(a[i].direction, b[i].direction);
    }
  }
  EXPECT_LT(kept.searches(), fresh.searches() / 2);
}

}  // namespace
}  // namespace lidar_slam
