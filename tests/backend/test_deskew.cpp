// Constant-velocity de-skew against known answers.
#include "lidar_slam/backend/deskew.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lidar_slam {
namespace {

Eigen::Isometry3d motion(double yaw_deg, const Eigen::Vector3d& t) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() =
      Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.translation() = t;
  return m;
}

/// The pose a fraction s into a sweep of constant velocity `m` (what deskew assumes).
Eigen::Isometry3d at_fraction(const Eigen::Isometry3d& m, double s) {
  const Eigen::AngleAxisd r(m.linear());
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(s * r.angle(), r.axis()).toRotationMatrix();
  p.translation() = s * m.translation();
  return p;
}

TEST(Deskew, PointsSeenDuringTheSweepMoveBackToWhereTheSweepStartSawThem) {
  const Eigen::Isometry3d m = motion(3.0, {0.6, 0.05, 0.01});  // 6 m/s, 30 deg/s at 10 Hz
  FeatureCloud cloud;
  std::vector<Eigen::Vector3d> world;  // in the sweep-start frame
  for (int i = 0; i < 20; ++i) {
    const double s = i / 20.0;
    const Eigen::Vector3d w(10.0 * std::cos(i), 8.0 * std::sin(i), 0.5 * i - 3.0);
    FeaturePoint f;
    f.p = (at_fraction(m, s).inverse() * w).cast<float>();  // as the moving sensor saw it
    f.time = static_cast<float>(s);
    cloud.push_back(f);
    world.push_back(w);
  }
  deskew(cloud, m);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_LT((cloud[i].p.cast<double>() - world[i]).norm(), 1e-4) << "point " << i;
  }
}

TEST(Deskew, NoMotionOrTimeZeroLeavesPointsAlone) {
  FeatureCloud cloud(1);
  cloud[0].p = {3.F, -2.F, 1.F};
  cloud[0].time = 0.7F;
  deskew(cloud, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(cloud[0].p.isApprox(Eigen::Vector3f(3.F, -2.F, 1.F)));
  cloud[0].time = 0.F;
  deskew(cloud, motion(5.0, {1.0, 0.0, 0.0}));  // time 0: seen from the start pose
  EXPECT_TRUE(cloud[0].p.isApprox(Eigen::Vector3f(3.F, -2.F, 1.F)));
}

}  // namespace
}  // namespace lidar_slam
