// The shared KITTI drive (tests need the data unpacked at LIDAR_SLAM_DATA_DIR). The trajectory
// scored here is built from the OXTS record itself, so the figures do not depend on the SLAM.
#include <gtest/gtest.h>

#include <filesystem>

#include "lidar_slam/eval/evaluate.h"
#include "lidar_slam/eval/reference.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/kitti_calib.h"

namespace lidar_slam {
namespace {

const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";

/// The trajectory a perfect SLAM would output: LiDAR poses relative to the first frame.
Trajectory trajectory_from(const Reference& ref) {
  Trajectory out;
  const Eigen::Isometry3d first_inv = ref.samples.front().pose().inverse();
  for (const auto& s : ref.samples) out.push_back({s.stamp, first_inv * s.pose()});
  return out;
}

class RealDrive : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(kDrive + "/oxts")) GTEST_SKIP() << "no data at " << kDrive;
    log_ = read_gps_log(kDrive + "/oxts", {FixQuality::kNone});
    const auto calib = find_kitti_calib(kDrive, "calib_imu_to_velo.txt");
    ASSERT_TRUE(calib.has_value());
    imu_T_velo_ = read_kitti_rigid_calib(*calib).inverse();
  }
  GpsLog log_;
  Eigen::Isometry3d imu_T_velo_ = Eigen::Isometry3d::Identity();
};

TEST_F(RealDrive, GpsReferenceIs69Point4Metres) {
  Reference ref = oxts_gps_reference(log_);
  ASSERT_EQ(ref.samples.size(), 154u);
  EXPECT_NEAR(path_length(ref.samples), 69.43, 0.01);  // the IMU's own track
  move_reference_to_body(ref, imu_T_velo_, "calib");
  const EvalResult r = evaluate(trajectory_from(ref), ref, {});
  EXPECT_EQ(r.frames.size(), 154u);
  EXPECT_EQ(r.association.unmatched, 0u);
  EXPECT_NEAR(r.drift.distance_m, 69.4, 0.05);
  EXPECT_NEAR(r.drift.final_drift_m, 0.0, 1e-6);
  // OXTS pos_accuracy at the ends, and a zero drift is below it.
  EXPECT_GT(r.accuracy_start.accuracy_m, 0.29);
  EXPECT_LT(r.accuracy_end.accuracy_m, 0.53);
  EXPECT_TRUE(r.drift_within_uncertainty);
}

TEST_F(RealDrive, InsReferenceIsAbout71Point3Metres) {
  Reference ref = oxts_ins_reference(log_);
  move_reference_to_body(ref, imu_T_velo_, "calib");
  const EvalResult r = evaluate(trajectory_from(ref), ref, {});
  EXPECT_NEAR(r.drift.distance_m, 71.3, 0.1);
  EXPECT_NEAR(r.ate.max_m, 0.0, 1e-6);
}

TEST_F(RealDrive, InsUncertaintyIsItsIntegratedVelocityAccuracyNotTheFixAccuracy) {
  Reference ref = oxts_ins_reference(log_);
  move_reference_to_body(ref, imu_T_velo_, "calib");
  // The bound the record states: vel_accuracy (m/s) integrated over its stamps, from the start.
  double bound = 0.0;
  for (std::size_t i = 1; i < log_.fixes.size(); ++i) {
    const GpsFix &a = log_.fixes[i - 1], &b = log_.fixes[i];
    ASSERT_GT(a.velocity_accuracy_mps, 0.0);
    bound += 0.5 * (b.stamp - a.stamp) * (a.velocity_accuracy_mps + b.velocity_accuracy_mps);
  }
  EXPECT_NEAR(bound, 0.756, 0.001);  // 0.025-0.078 m/s over 15.8 s
  // A trajectory 1 % too long: 0.71 m of drift along the path, nothing else.
  Trajectory scaled = trajectory_from(ref);
  for (auto& p : scaled) p.pose.translation() *= 1.01;
  const EvalResult r = evaluate(scaled, ref, {});
  ASSERT_TRUE(r.start_attitude.has_value());
  EXPECT_EQ(r.start_attitude->source, "reference");
  EXPECT_NE(r.start_attitude->detail.find("from the reference"), std::string::npos);
  EXPECT_NEAR(r.drift.final_drift_m,
              0.01 * (ref.samples.back().position - ref.samples.front().position).norm(), 1e-6);
  // The end's error alone (the path is pinned at its start), equal on every axis.
  EXPECT_NEAR(r.drift_uncertainty.sigma_m, bound, 1e-9);
  EXPECT_NEAR(r.drift_uncertainty.horizontal_sigma_m, bound, 1e-9);
  EXPECT_NEAR(r.drift_uncertainty.vertical_sigma_m, bound, 1e-9);
  EXPECT_NE(r.drift_uncertainty.note.find("vel_accuracy"), std::string::npos);
  // Not the fixes' pos_accuracy (0.30-0.52 m at each end, 0.87 m combined before).
  EXPECT_NEAR(r.reference_uncertainty_m, bound, 1e-9);
  EXPECT_EQ(r.accuracy_start.accuracy_m, 0.0);
}

TEST_F(RealDrive, TheTwoReferencesDisagreeByAboutTwoMetresAtTheEnd) {
  // Scoring the INS track against the GPS positions measures their disagreement.
  Reference gps = oxts_gps_reference(log_), ins = oxts_ins_reference(log_);
  const EvalResult r = evaluate(trajectory_from(ins), gps, {});
  EXPECT_NEAR(r.drift.final_drift_m, 2.3, 0.3);
}

TEST_F(RealDrive, IgnoringTheLeverArmShowsUpAsError) {
  Reference imu = oxts_gps_reference(log_);
  Reference velo = imu;
  move_reference_to_body(velo, imu_T_velo_, "calib");
  // LiDAR poses scored against the IMU's track: the 0.8 m lever arm turns with the car.
  const EvalResult r = evaluate(trajectory_from(velo), imu, {});
  EXPECT_GT(r.ate.max_m, 0.1);
}

}  // namespace
}  // namespace lidar_slam
