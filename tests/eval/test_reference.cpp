#include "lidar_slam/eval/reference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lidar_slam {
namespace {

GpsLog oxts_log(std::size_t n, double yaw, double vf, double vl) {
  GpsLog log;
  log.path = "oxts";
  log.format = "oxts";
  for (std::size_t i = 0; i < n; ++i) {
    GpsFix f;
    f.stamp = 10.0 + 0.1 * static_cast<double>(i);
    f.has_attitude = true;
    f.yaw = yaw;
    f.vf = vf;
    f.vl = vl;
    f.vu = 0.5;
    f.enu = Eigen::Vector3d(1.0, 2.0, 3.0);  // a frozen GPS: ins must ignore it after the first
    log.fixes.push_back(f);
  }
  return log;
}

TEST(Reference, OxtsYawZeroIsEastAndCounterClockwise) {
  const Eigen::Quaterniond q = oxts_orientation(0.0, 0.0, M_PI / 2);
  const Eigen::Vector3d forward = q * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(forward.isApprox(Eigen::Vector3d::UnitY(), 1e-12));  // facing north
  // Roll positive = left side up: the left axis tips upwards.
  const Eigen::Vector3d left = oxts_orientation(0.1, 0.0, 0.0) * Eigen::Vector3d::UnitY();
  EXPECT_GT(left.z(), 0.0);
}

TEST(Reference, InsIntegratesVelocitiesRotatedByYaw) {
  // Heading north (yaw 90 deg), 4 m/s forward and 1 m/s to the left (= west), 0.5 m/s up,
  // for 10 s.
  const Reference r = oxts_ins_reference(oxts_log(101, M_PI / 2, 4.0, 1.0));
  EXPECT_EQ(r.kind, "oxts-ins");
  EXPECT_TRUE(r.has_orientation);
  const Eigen::Vector3d end = r.samples.back().position;
  EXPECT_NEAR(end.x(), 1.0 - 10.0, 1e-9);
  EXPECT_NEAR(end.y(), 2.0 + 40.0, 1e-9);
  EXPECT_NEAR(end.z(), 3.0 + 5.0, 1e-9);
}

TEST(Reference, GpsUsesThePositions) {
  const Reference r = oxts_gps_reference(oxts_log(5, 0.0, 1.0, 0.0));
  EXPECT_EQ(r.kind, "oxts-gps");
  EXPECT_TRUE(r.samples.back().position.isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(Reference, MovingToTheBodyAppliesTheLeverArmInTheRotatedFrame) {
  Reference r = oxts_gps_reference(oxts_log(2, M_PI / 2, 0.0, 0.0));
  Eigen::Isometry3d imu_T_body = Eigen::Isometry3d::Identity();
  imu_T_body.translation() = Eigen::Vector3d(-0.8, 0.3, 0.8);
  move_reference_to_body(r, imu_T_body, "calib");
  // Facing north: 0.8 m behind is south, 0.3 m left is west.
  EXPECT_TRUE(r.samples[0].position.isApprox(Eigen::Vector3d(1.0 - 0.3, 2.0 - 0.8, 3.8), 1e-12));
  EXPECT_EQ(r.body_note, "calib");
}

TEST(Reference, PathLength) {
  std::vector<ReferenceSample> s(3);
  s[1].position = Eigen::Vector3d(3, 4, 0);
  s[2].position = Eigen::Vector3d(3, 4, 12);
  EXPECT_DOUBLE_EQ(path_length(s), 17.0);
}

}  // namespace
}  // namespace lidar_slam
