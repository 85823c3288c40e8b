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
