// MovingPointFilter: a box that keeps pace with the vehicle is dropped, the static world kept.
#include <gtest/gtest.h>

#include "lidar_slam/backend/moving_points.h"

namespace lidar_slam {
namespace {

FeaturePoint at(float x, float y, float z) {
  FeaturePoint f;
  f.p = Eigen::Vector3f(x, y, z);
  return f;
}

/// A wall across the road `wall_x` metres ahead and a car's back 8 m ahead (vehicle frame),
/// sampled every 5 cm, as less_flat points.
Features scene(float wall_x) {
  Features f;
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 20; ++k) {
      const float y = -10.0F + 0.5F * static_cast<float>(i) + 0.025F * static_cast<float>(k);
      f.less_flat.push_back(at(wall_x, y, 0.05F * static_cast<float>(k)));
    }
  }
  for (int i = 0; i < 36; ++i) {
    for (int k = 0; k < 20; ++k) {
      f.less_flat.push_back(
          at(8.0F, -0.9F + 0.05F * static_cast<float>(i), -1.0F + 0.05F * static_cast<float>(k)));
    }
  }
  return f;
}

MovingOptions on() {
  MovingOptions o;
  o.enabled = true;
  return o;
}

TEST(MovingPoints, ABoxKeepingPaceIsDroppedAndTheStaticWallKept) {
  MovingPointFilter filter(on());
  filter.keep_as_reference(scene(30.0F), Eigen::Isometry3d::Identity());
  Features now = scene(29.5F);  // the vehicle drove 0.5 m; the car ahead with it
  const std::size_t wall = 800, car = 720;
  ASSERT_EQ(now.less_flat.size(), wall + car);
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation().x() = 0.5;
  const double share = filter.remove_moving(now, motion);
  EXPECT_NEAR(share, static_cast<double>(car) / static_cast<double>(wall + car), 1e-9);
  ASSERT_EQ(now.less_flat.size(), wall);
  for (const FeaturePoint& f : now.less_flat) EXPECT_GT(f.p.x(), 20.0F);
}

TEST(MovingPoints, StandingStillNothingCanBeToldApartAndAllIsKept) {
  MovingPointFilter filter(on());
  filter.keep_as_reference(scene(30.0F), Eigen::Isometry3d::Identity());
  Features now = scene(30.0F);
  EXPECT_EQ(filter.remove_moving(now, Eigen::Isometry3d::Identity()), 0.0);
  EXPECT_EQ(now.less_flat.size(), 1520U);
}

Eigen::Isometry3d ahead(double x) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().x() = x;
  return pose;
}

// Pulling away from rest together: 0.1 m a frame is below the 0.3 m the test needs between
// two scans, so the box is judged against the newest kept scan 0.3 m or more behind (window
// 10); with only the last scan (window 1) nothing could be told apart and the box stayed in.
TEST(MovingPoints, ASlowStartIsJudgedAgainstTheNewestScanFarEnoughBehind) {
  for (const int window : {1, 10}) {
    MovingOptions o = on();
    o.window = window;
    MovingPointFilter filter(o);
    for (int i = 0; i < 4; ++i) {
      filter.keep_as_reference(scene(30.0F - 0.1F * static_cast<float>(i)), ahead(0.1 * i));
    }
    Features now = scene(29.55F);  // 0.45 m from the first scan, 0.15 m from the last
    const double share = filter.remove_moving(now, ahead(0.45));
    if (window == 1) {
      EXPECT_EQ(share, 0.0);
      EXPECT_EQ(now.less_flat.size(), 1520U);
    } else {
      EXPECT_NEAR(share, 720.0 / 1520.0, 1e-9);  // the box's points, the wall kept
      EXPECT_EQ(now.less_flat.size(), 800U);
    }
  }
}

TEST(MovingPoints, GroundIsNeverDropped) {
  MovingPointFilter filter(on());
  Features last = scene(30.0F);
  for (FeaturePoint& f : last.less_flat) f.ground = true;
  filter.keep_as_reference(last, Eigen::Isometry3d::Identity());
  Features now = last;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation().x() = 0.5;
  EXPECT_EQ(filter.remove_moving(now, motion), 0.0);
  EXPECT_EQ(now.less_flat.size(), last.less_flat.size());
}

}  // namespace
}  // namespace lidar_slam
