#include "lidar_slam/eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "eval/synthetic.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/eval/evaluate.h"
#include "lidar_slam/eval/kitti_segments.h"

namespace lidar_slam {
namespace {

using testing::curved_drive;
using testing::straight_drive;

Trajectory scaled(const Trajectory& in, double s) {
  Trajectory out = in;
  for (auto& sp : out) sp.pose.translation() *= s;
  return out;
}

// Issue 22: a NaN reference position made the drift NaN, printed as "0.000 %" (NaN > 0 is
// false); a non-finite drift is an error, never a figure.
TEST(Metrics, NonFiniteFinalDriftIsAnErrorNotAFigure) {
  std::vector<AlignedFrame> frames(2);
  frames[1].distance_m = std::nan("");
  EXPECT_THROW(final_drift(frames), Error);
  frames[1].distance_m = 10.0;
  frames[1].reference.translation().x() = std::nan("");
  EXPECT_THROW(final_drift(frames), Error);
  frames[1].reference.translation().x() = 1.0;
  EXPECT_NEAR(final_drift(frames).drift_pct, 10.0, 1e-12);
}

TEST(Metrics, OnePercentScaleErrorOnAStraightLineIsOnePercentDrift) {
  const Trajectory ref = straight_drive(201);  // 100 m
  const Trajectory est = scaled(ref, 1.01);
  EvalSettings s;
  s.align = "origin";
  const EvalResult r = evaluate(est, pose_reference(ref, "gt.tum"), s);
  EXPECT_NEAR(r.drift.distance_m, 100.0, 1e-9);
  EXPECT_NEAR(r.drift.final_drift_m, 1.0, 1e-9);
  EXPECT_NEAR(r.drift.drift_pct, 1.0, 1e-9);
  EXPECT_NEAR(r.drift.horizontal_drift_m, 1.0, 1e-9);
  EXPECT_NEAR(r.drift.vertical_drift_m, 0.0, 1e-12);
  // The error grows linearly from 0 to 1 m: the mean is 0.5 m, the RMS 1/sqrt(3) m (discrete).
  EXPECT_NEAR(r.ate.mean_m, 0.5, 1e-9);
  EXPECT_NEAR(r.ate.median_m, 0.5, 1e-9);
  EXPECT_NEAR(r.ate.max_m, 1.0, 1e-9);
  EXPECT_NEAR(r.ate.rmse_m, std::sqrt((200.0 * 201.0 * 401.0 / 6.0) / 201.0) / 200.0, 1e-9);
  // Every 10 m segment is 10.1 m long: 0.1 m of RPE, and 1 % in the KITTI metric.
  EXPECT_NEAR(r.rpe.rmse_m, 0.1, 1e-9);
  EXPECT_NEAR(r.kitti.translation_pct, 1.0, 1e-6);
  EXPECT_NEAR(r.kitti.rotation_deg_per_m, 0.0, 1e-9);
}

TEST(Metrics, VerticalDriftIsSeparatedFromHorizontal) {
  const Trajectory ref = straight_drive(101);
  Trajectory est = ref;
  for (std::size_t i = 0; i < est.size(); ++i) {
    est[i].pose.translation().z() = 0.01 * static_cast<double>(i);  // 1 m up at the end
  }
  EvalSettings s;
  s.align = "origin";
  const EvalResult r = evaluate(est, pose_reference(ref, "gt.tum"), s);
  EXPECT_NEAR(r.drift.vertical_drift_m, 1.0, 1e-9);
  EXPECT_NEAR(r.drift.horizontal_drift_m, 0.0, 1e-9);
  EXPECT_NEAR(r.drift.final_drift_m, 1.0, 1e-9);
  EXPECT_NEAR(r.drift.drift_pct, 2.0, 1e-9);  // over 50 m
}

TEST(Metrics, AntennaLeverArmIsCarriedByTheEstimatedPose) {
  // The GPS antenna sits 1 m left of the vehicle origin; the log holds the antenna track.
  const Trajectory vehicle = curved_drive(120);
  Trajectory antenna = vehicle;
  const Eigen::Vector3d lever(0.0, 1.0, 0.0);
  for (auto& sp : antenna) sp.pose.translation() = sp.pose * lever;
  EvalSettings s;
  s.align = "se3";
  s.antenna_in_body = lever;
  const EvalResult with = evaluate(vehicle, testing::positions_of(antenna), s);
  EXPECT_NEAR(with.ate.max_m, 0.0, 1e-6);
  s.antenna_in_body = Eigen::Vector3d::Zero();
  const EvalResult without = evaluate(vehicle, testing::positions_of(antenna), s);
  EXPECT_GT(without.ate.max_m, 0.1);  // ignoring it shows up in the turn
}

TEST(Metrics, CumulativeDistance) {
  const auto d = cumulative_distance({{0, 0, 0}, {3, 4, 0}, {3, 4, 2}});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d[1], 5.0);
  EXPECT_DOUBLE_EQ(d[2], 7.0);
}

/// Frames along x at the reference positions `xs` (m), the estimate `scale` times as far.
std::vector<AlignedFrame> line_frames(const std::vector<double>& xs, double scale) {
  std::vector<AlignedFrame> frames;
  for (const double x : xs) {
    AlignedFrame f;
    f.frame = frames.size();
    f.reference.translation().x() = x;
    f.estimate.translation().x() = scale * x;
    f.distance_m = x;  // a straight path from 0
    frames.push_back(f);
  }
  return frames;
}

using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// The pair rule of docs/EVALUATION.md on uneven spacing: each frame to the first frame at
// least 10 m farther along the reference; frame 4 (12 m) has none, so it and later start none.
TEST(RpePairs, EachFrameToTheFirstFrameAtLeastDeltaFartherAlongTheReference) {
  const auto frames = line_frames({0, 4, 8, 9, 12, 20, 21}, 1.0);
  EXPECT_EQ(rpe_pairs(frames, 10.0), (Pairs{{0, 4}, {1, 5}, {2, 5}, {3, 5}}));
  EXPECT_EQ(rpe_pairs(frames, 21.0), (Pairs{{0, 6}}));
  EXPECT_TRUE(rpe_pairs(frames, 21.5).empty());
}

// 30 frames 1 m apart, the estimate 1 % long: pairs (i, i+10) for i = 0..19, each 0.1 m off.
// evo_rpe --delta 10 --delta_unit m on the same files forms other pairs (its rule, worked by
// hand from evo/core/filters.py, measures the path on the estimate, 1.01 m a frame):
// --all_pairs takes the j nearest 10 m within +-1 m, so also (20, 29) at 9.09 m: 21 pairs;
// without it, back-to-back segments from the first frame 10 m on: (10, 20) alone.
TEST(RpePairs, TwentyPairsOnThirtyFramesWhereEvoAllPairsFormsTwentyOne) {
  std::vector<double> xs;
  for (int i = 0; i < 30; ++i) xs.push_back(i);
  const auto frames = line_frames(xs, 1.01);
  Pairs expected;
  for (std::size_t i = 0; i < 20; ++i) expected.emplace_back(i, i + 10);
  EXPECT_EQ(rpe_pairs(frames, 10.0), expected);
  const RpeMetrics rpe = relative_pose_error(frames, 10.0, true);
  EXPECT_EQ(rpe.pairs, 20u);
  EXPECT_NEAR(rpe.rmse_m, 0.1, 1e-12);
  EXPECT_NEAR(rpe.max_m, 0.1, 1e-12);
}

TEST(KittiSegments, ShortPathsGetScaledLengthsAndSayWhy) {
  const Trajectory ref = straight_drive(141);  // 70 m
  const EvalResult r = evaluate(scaled(ref, 1.02), pose_reference(ref, "gt.tum"), {});
  EXPECT_TRUE(r.kitti.scaled);
  EXPECT_NEAR(r.kitti.lengths_m.front(), 7.0, 1e-9);
  EXPECT_NEAR(r.kitti.lengths_m.back(), 56.0, 1e-9);
  EXPECT_NE(r.kitti.note.find("scaled"), std::string::npos);
  EXPECT_GT(r.kitti.segments, 0u);
  EXPECT_NEAR(r.kitti.translation_pct, 2.0, 1e-6);
}

TEST(KittiSegments, LongPathsKeepTheStandardLengths) {
  const Trajectory ref = straight_drive(2001, 0.0, 10.0);  // 2 km
  const EvalResult r = evaluate(ref, pose_reference(ref, "gt.tum"), {});
  EXPECT_FALSE(r.kitti.scaled);
  EXPECT_DOUBLE_EQ(r.kitti.lengths_m.front(), 100.0);
  EXPECT_NEAR(r.kitti.translation_pct, 0.0, 1e-9);
}

TEST(KittiSegments, RotationErrorInDegreesPerMetre) {
  // Estimated heading turns 1 degree per 10 m more than the reference... on the spot: the
  // reference stands on a straight line, the estimate spins about z while following it.
  const Trajectory ref = straight_drive(201);
  Trajectory est = ref;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const double yaw = (M_PI / 180.0) * 0.05 * static_cast<double>(i);  // 0.1 deg/m at 0.5 m/f
    est[i].pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  const EvalResult r = evaluate(est, pose_reference(ref, "gt.tum"), {});
  EXPECT_NEAR(r.kitti.rotation_deg_per_m, 0.1, 1e-6);
}

}  // namespace
}  // namespace lidar_slam
