#include <gtest/gtest.h>

#include "lidar_slam/backend/pipeline.h"
#include "synthetic_scene.h"

namespace lidar_slam {
namespace {

using testing::angle_deg;
using testing::make_pose;
using testing::SyntheticScene;

/// A gentle S-curve with a little roll/pitch, 0.8 m per frame.
Eigen::Isometry3d truth(int k) {
  const double s = 0.05 * k;
  return make_pose(0.8 * k, 3.0 * std::sin(s), 0.2 * std::sin(0.5 * s), 0.5 * std::sin(s),
                   0.3 * std::cos(s), 10.0 * std::cos(s) * 0.3);
}

TEST(SlamPipeline, LongRunStaysAccurateAndTheLocalMapBounded) {
  Config config;
  config.mapping.max_keyframes = 8;
  config.mapping.keyframe_distance = 1.0;
  const int frames = 100;
  const SyntheticScene scene = SyntheticScene::road(0.8 * frames);
  SlamPipeline pipeline(config);
  std::size_t max_keyframes_in_map = 0;
  std::size_t map_points_at_30 = 0;
  std::size_t max_map_points = 0;
  Eigen::Isometry3d last = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d origin_inv = truth(0).inverse();
  for (int k = 0; k < frames; ++k) {
    const FrameEstimate e = pipeline.process(scene.observe(truth(k)));
    ASSERT_TRUE(e.pose.matrix().allFinite()) << "frame " << k;
    max_keyframes_in_map = std::max(max_keyframes_in_map, pipeline.map().keyframes_in_map());
    if (k == 30) map_points_at_30 = pipeline.map().map_points();
    if (k > 30) max_map_points = std::max(max_map_points, pipeline.map().map_points());
    last = e.pose;
  }
  EXPECT_LE(max_keyframes_in_map, 8U);
  EXPECT_GE(pipeline.map().keyframe_count(), 45U);  // many more keyframes than the bound
  EXPECT_LT(max_map_points, 2 * map_points_at_30);
  const Eigen::Isometry3d expected = origin_inv * truth(frames - 1);
  EXPECT_LT((last.translation() - expected.translation()).norm(), 0.01);
  EXPECT_LT(angle_deg(last, expected), 0.05);
}

TEST(SlamPipeline, MappingEveryThirdFrameStillGivesEveryFrameAPose) {
  Config config;
  config.mapping.every_n_frames = 3;
  const SyntheticScene scene = SyntheticScene::road(40.0);
  SlamPipeline pipeline(config);
  int mapped = 0;
  for (int k = 0; k < 40; ++k) {
    const FrameEstimate e = pipeline.process(scene.observe(truth(0).inverse() * truth(k)));
    mapped += e.mapped ? 1 : 0;
    const Eigen::Isometry3d expected = truth(0).inverse() * truth(k);
    EXPECT_LT((e.pose.translation() - expected.translation()).norm(), 0.01) << "frame " << k;
  }
  EXPECT_EQ(mapped, 13);  // frames 3, 6, ..., 39
}

TEST(SlamPipeline, EmptyFramesKeepTheMotionPriorAndAreCounted) {
  Config config;
  const SyntheticScene scene = SyntheticScene::road(20.0);
  SlamPipeline pipeline(config);
  pipeline.process(scene.observe(Eigen::Isometry3d::Identity()));
  pipeline.process(scene.observe(make_pose(0.5, 0, 0, 0, 0, 0)));
  const FrameEstimate e = pipeline.process(Features{});
  EXPECT_TRUE(e.skipped);
  EXPECT_TRUE(e.pose.matrix().allFinite());
  EXPECT_NEAR(e.pose.translation().x(), 1.0, 0.01);  // constant velocity carried on
}

}  // namespace
}  // namespace lidar_slam
