#include <gtest/gtest.h>

#include <limits>

#include "lidar_slam/backend/two_step_odometry.h"
#include "synthetic_scene.h"

namespace lidar_slam {
namespace {

using testing::angle_deg;
using testing::make_pose;
using testing::SyntheticScene;

OdometryResult register_pair(const Features& first, const Features& second,
                             const Eigen::Isometry3d& prior, const OdometryOptions& options = {}) {
  TwoStepOdometry odometry(options);
  odometry.register_scan(first, Eigen::Isometry3d::Identity());
  return odometry.register_scan(second, prior);
}

TEST(TwoStepOdometry, RecoversKnownMotionToMillimetres) {
  const SyntheticScene scene = SyntheticScene::road(20.0);
  const Eigen::Isometry3d start = make_pose(0, 0, 0, 0, 0, 0);
  const Eigen::Isometry3d motion = make_pose(0.8, 0.06, 0.03, 0.4, -0.3, 2.0);
  const OdometryResult r = register_pair(scene.observe(start), scene.observe(start * motion),
                                         Eigen::Isometry3d::Identity());
  EXPECT_LT((r.motion.translation() - motion.translation()).norm(), 1e-3);
  EXPECT_LT(angle_deg(r.motion, motion), 0.01);
  EXPECT_GT(r.plane_residuals, 100);
  EXPECT_GT(r.edge_residuals, 20);
  EXPECT_FALSE(r.kept_prior);
  EXPECT_FALSE(r.degenerate());
}

TEST(TwoStepOdometry, ConstantVelocityPriorIsRefinedNotCopied) {
  const SyntheticScene scene = SyntheticScene::road(20.0);
  const Eigen::Isometry3d motion = make_pose(1.0, -0.05, 0.0, 0.0, 0.2, -1.5);
  const Eigen::Isometry3d prior = make_pose(0.9, 0.0, 0.0, 0.0, 0.0, -1.0);
  const OdometryResult r =
      register_pair(scene.observe(Eigen::Isometry3d::Identity()), scene.observe(motion), prior);
  EXPECT_LT((r.motion.translation() - motion.translation()).norm(), 1e-3);
  EXPECT_LT(angle_deg(r.motion, motion), 0.01);
}

TEST(TwoStepOdometry, FirstScanOnlyStoresAndReturnsIdentity) {
  const SyntheticScene scene = SyntheticScene::road(20.0);
  TwoStepOdometry odometry({});
  const OdometryResult r = odometry.register_scan(scene.observe(Eigen::Isometry3d::Identity()),
                                                  make_pose(1, 2, 3, 0, 0, 10));
  EXPECT_TRUE(r.motion.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(TwoStepOdometry, TooFewFeaturesKeepsThePrior) {
  const SyntheticScene scene = SyntheticScene::road(20.0);
  const Eigen::Isometry3d prior = make_pose(0.7, 0.0, 0.0, 0.0, 0.0, 0.5);
  Features sparse = scene.observe(make_pose(0.5, 0, 0, 0, 0, 0));
  sparse.flat.resize(3);
  sparse.sharp.resize(2);
  const OdometryResult r =
      register_pair(scene.observe(Eigen::Isometry3d::Identity()), sparse, prior);
  EXPECT_TRUE(r.kept_prior);
  EXPECT_TRUE(r.motion.isApprox(prior, 1e-12));
}

TEST(TwoStepOdometry, NonFiniteInputNeverGivesANanPose) {
  const SyntheticScene scene = SyntheticScene::road(20.0);
  Features bad = scene.observe(make_pose(0.5, 0, 0, 0, 0, 0));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < bad.flat.size(); i += 2) bad.flat[i].p.x() = nan;
  for (std::size_t i = 0; i < bad.sharp.size(); i += 2) bad.sharp[i].p.z() = nan;
  bad.less_flat[0].p.y() = nan;
  const OdometryResult r = register_pair(scene.observe(Eigen::Isometry3d::Identity()), bad,
                                         Eigen::Isometry3d::Identity());
  EXPECT_TRUE(r.motion.matrix().allFinite());
  // Every point collapsed onto one spot: no plane, no line, still a finite prior.
  Features collapsed = bad;
  for (FeatureCloud* c :
       {&collapsed.flat, &collapsed.sharp, &collapsed.less_flat, &collapsed.less_sharp}) {
    for (FeaturePoint& p : *c) p.p = Eigen::Vector3f(1, 1, 1);
  }
  const OdometryResult r2 = register_pair(collapsed, collapsed, make_pose(0.2, 0, 0, 0, 0, 0));
  EXPECT_TRUE(r2.motion.matrix().allFinite());
  EXPECT_TRUE(r2.kept_prior);
}

/// A corridor: ground plus edges that all run along x, so nothing pins the motion along x.
Features corridor(const Eigen::Isometry3d& world_sensor) {
  const Eigen::Isometry3d to_sensor = world_sensor.inverse();
  Features f = SyntheticScene{}.observe(world_sensor);
  f.sharp.clear();
  f.less_sharp.clear();
  int i = 0;
  for (const double y : {2.0, -2.5}) {
    for (const double z : {-1.2, 1.5}) {
      for (double x = -30.0; x <= 30.0; x += 0.25, ++i) {
        // Rows alternate so LOAM's different-ring rule finds a second point on the line.
        const FeaturePoint p = testing::feature(to_sensor * Eigen::Vector3d(x, y, z), i % 3, false);
        if (i % 4 == 0) f.sharp.push_back(p);
        f.less_sharp.push_back(p);
      }
    }
  }
  return f;
}

TEST(TwoStepOdometry, CorridorDoesNotMoveAlongTheUnconstrainedAxis) {
  const Eigen::Isometry3d motion = make_pose(0.6, 0.05, 0.0, 0.0, 0.0, 1.0);
  const OdometryResult r = register_pair(corridor(Eigen::Isometry3d::Identity()), corridor(motion),
                                         Eigen::Isometry3d::Identity());
  EXPECT_TRUE(r.degenerate());
  EXPECT_GE(r.weak_directions, 1);
  EXPECT_NEAR(r.motion.translation().x(), 0.0, 1e-6);  // the prior's x, not a guess
  EXPECT_NEAR(r.motion.translation().y(), 0.05, 2e-3);
  EXPECT_TRUE(r.motion.matrix().allFinite());
}

}  // namespace
}  // namespace lidar_slam
