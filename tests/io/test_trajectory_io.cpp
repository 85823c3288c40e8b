#include "lidar_slam/io/trajectory_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <sstream>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::read_text;
using gps_test::write_text;

// Poses with arbitrary rotations (not just yaw) and epoch-scale stamps, from a fixed seed.
Trajectory random_trajectory(std::size_t n) {
  std::mt19937 rng(42);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-500.0, 500.0);
  Trajectory trajectory;
  for (std::size_t i = 0; i < n; ++i) {
    StampedPose p;
    p.stamp = 1317042272.349659964 + 0.1 * static_cast<double>(i);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
    p.pose.linear() = q.toRotationMatrix();
    // Special cases among the random ones: identity, half turns (w = 0), tiny rotations.
    if (i == 1) p.pose.linear().setIdentity();
    if (i == 2) p.pose.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
    if (i == 3)
      p.pose.linear() = Eigen::AngleAxisd(1e-9, Eigen::Vector3d::UnitY()).toRotationMatrix();
    p.pose.translation() = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng) / 100);
    trajectory.push_back(p);
  }
  return trajectory;
}

// "" when equal, else the first line that differs in both versions.
std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::istringstream in_a(a), in_b(b);
  std::string line_a, line_b;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(in_a, line_a));
    const bool more_b = static_cast<bool>(std::getline(in_b, line_b));
    if (line_a != line_b || more_a != more_b) {
      return "line " + std::to_string(line) + ":\n" + line_a + "\n" + line_b;
    }
  }
}

Error error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return Error(ErrorKind::kInternal, "none");
}

void expect_same_poses(const Trajectory& a, const Trajectory& b, double stamp_tol,
                       double rotation_tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].stamp, b[i].stamp, stamp_tol) << i;
    EXPECT_EQ(a[i].pose.translation(), b[i].pose.translation()) << i;
    EXPECT_LT((a[i].pose.linear() - b[i].pose.linear()).cwiseAbs().maxCoeff(), rotation_tol) << i;
  }
}

TEST(TrajectoryIo, TumKnownAnswerNormalisesTheQuaternion) {
  const auto path = write_text(fresh_dir() / "t.tum",
                               "# t x y z qx qy qz qw\n"
                               "1.5 1 2 3 0 0 0 2\n"
                               "2.5 4 5 6 0 0 3 3\n");  // 90 deg about z, scaled by 3*sqrt(2)
  const Trajectory t = read_tum(path);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].stamp, 1.5);
  EXPECT_EQ(t[0].pose.translation(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(t[0].pose.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_TRUE(
      (t[1].pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_NEAR(t[1].pose.linear().determinant(), 1.0, 1e-15);
}

TEST(TrajectoryIo, TumRoundTripIsBitExactAfterRewrite) {
  const auto dir = fresh_dir();
  const Trajectory original = random_trajectory(2000);
  const auto a = (dir / "a.tum").string(), b = (dir / "b.tum").string();
  write_tum(a, original);
  const Trajectory read_back = read_tum(a);
  // Stamps printed with %.9f, quaternions to 1e-12.
  expect_same_poses(original, read_back, 5e-7, 1e-11);
  write_tum(b, read_back);
  EXPECT_EQ(first_difference(read_text(a), read_text(b)), "");
}

TEST(TrajectoryIo, KittiRoundTripIsBitExactAfterRewrite) {
  const auto dir = fresh_dir();
  const Trajectory original = random_trajectory(2000);
  const auto a = (dir / "a.txt").string(), b = (dir / "b.txt").string();
  const auto times = (dir / "times.txt").string();
  write_kitti_poses(a, original);
  write_times(times, original);
  const Trajectory read_back = read_kitti_poses(a, times);
  for (std::size_t i = 0; i < original.size(); ++i) {
    ASSERT_EQ(original[i].pose.matrix(), read_back[i].pose.matrix()) << i;  // exact numbers
  }
  write_kitti_poses(b, read_back);
  EXPECT_EQ(first_difference(read_text(a), read_text(b)), "");
}

TEST(TrajectoryIo, KittiRotationPrintedTo6DigitsIsReorthonormalised) {
  // KITTI's own pose files print %e with 6 decimals, so their rotations are off by ~1e-7.
  const Eigen::Matrix3d exact = (Eigen::AngleAxisd(0.5236, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  std::string line;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      char number[32];
      std::snprintf(number, sizeof(number), "%.6e ", c < 3 ? exact(r, c) : 0.5 * r);
      line += number;
    }
  }
  const Eigen::Matrix3d printed = [&] {
    std::istringstream in(line);
    Eigen::Matrix3d m;
    double t;
    for (int r = 0; r < 3; ++r) in >> m(r, 0) >> m(r, 1) >> m(r, 2) >> t;
    return m;
  }();
  ASSERT_GT((printed.transpose() * printed - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
            1e-8);
  const auto path = write_text(fresh_dir() / "p.txt", line + "\n");
  const Trajectory t = read_kitti_poses(path, "", 0.1);
  ASSERT_EQ(t.size(), 1u);
  const Eigen::Matrix3d r = t[0].pose.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  EXPECT_LT((r - exact).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(t[0].pose.translation(), Eigen::Vector3d(0.0, 0.5, 1.0));
  EXPECT_EQ(t[0].stamp, 0.0);
}

TEST(TrajectoryIo, FarFromARotationIsAnErrorWithLine) {
  const auto path = write_text(fresh_dir() / "p.txt",
                               "1 0 0 0 0 1 0 0 0 0 1 0\n"
                               "1 0 0 0 0 1 0 0 0 0 -1 0\n");  // a mirror
  const Error e = error_of([&] { read_kitti_poses(path); });
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("not a rotation"), std::string::npos) << e.what();
}

TEST(TrajectoryIo, WrongColumnCountsNameTheLine) {
  const auto dir = fresh_dir();
  const auto tum = write_text(dir / "t.tum", "1 0 0 0 0 0 0 1\n\n2 0 0 0 0 0 1\n");
  const Error e_tum = error_of([&] { read_tum(tum); });
  EXPECT_EQ(e_tum.where().line, 3);
  EXPECT_NE(std::string(e_tum.what()).find("t.tum:3:"), std::string::npos) << e_tum.what();
  const auto kitti = write_text(dir / "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_EQ(error_of([&] { read_kitti_poses(kitti); }).where().line, 2);
  const auto bad = write_text(dir / "b.txt", "# header\n1 2 3\n");
  EXPECT_EQ(error_of([&] { read_trajectory(bad); }).where().line, 2);
  const auto nan = write_text(dir / "n.tum", "1 0 0 nan 0 0 0 1\n");
  EXPECT_EQ(error_of([&] { read_tum(nan); }).where().line, 1);
  const auto zero = write_text(dir / "z.tum", "1 0 0 0 0 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_tum(zero); }).where().line, 1);
}

TEST(TrajectoryIo, ReadTrajectoryDetectsTheFormatAndTimes) {
  const auto dir = fresh_dir();
  const Trajectory original = random_trajectory(5);
  write_tum((dir / "t.tum").string(), original);
  write_kitti_poses((dir / "k.txt").string(), original);
  write_times((dir / "times.txt").string(), original);
  expect_same_poses(original, read_trajectory((dir / "t.tum").string()), 5e-7, 1e-11);
  expect_same_poses(original,
                    read_trajectory((dir / "k.txt").string(), (dir / "times.txt").string()), 5e-7,
                    1e-15);
  const Trajectory by_period = read_kitti_poses((dir / "k.txt").string(), "", 0.25);
  EXPECT_EQ(by_period[4].stamp, 1.0);
  const auto short_times = write_text(dir / "short.txt", "0\n0.1\n");
  EXPECT_THROW(read_kitti_poses((dir / "k.txt").string(), short_times), Error);
}

}  // namespace
}  // namespace lidar_slam
