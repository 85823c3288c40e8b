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
