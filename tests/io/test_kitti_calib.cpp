#include "lidar_slam/io/kitti_calib.h"

#include <gtest/gtest.h>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::write_text;

// The 2011_09_26 calib_imu_to_velo.txt of KITTI raw.
const char* kImuToVelo =
    "calib_time: 25-May-2012 16:47:16\n"
    "R: 9.999976e-01 7.553071e-04 -2.035826e-03 -7.854027e-04 9.998898e-01 -1.482298e-02 "
    "2.024406e-03 1.482454e-02 9.998881e-01\n"
    "T: -8.086759e-01 3.195559e-01 -7.997231e-01\n";

TEST(KittiCalib, ReadsRotationAndTranslation) {
  const auto path = write_text(fresh_dir() / "calib_imu_to_velo.txt", kImuToVelo);
  const Eigen::Isometry3d calib = read_kitti_rigid_calib(path);
  EXPECT_EQ(calib.translation(), Eigen::Vector3d(-8.086759e-01, 3.195559e-01, -7.997231e-01));
  const Eigen::Matrix3d r = calib.linear();
  EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(r(1, 2), -1.482298e-02, 1e-6);
  EXPECT_NEAR(r(2, 1), 1.482454e-02, 1e-6);
}

TEST(KittiCalib, MissingOrShortKeysAreErrors) {
  const auto dir = fresh_dir();
  const auto no_t = write_text(dir / "a.txt", "R: 1 0 0 0 1 0 0 0 1\n");
  EXPECT_THROW(read_kitti_rigid_calib(no_t), Error);
  const auto short_t = write_text(dir / "b.txt", "R: 1 0 0 0 1 0 0 0 1\nT: 1 2\n");
  try {
    read_kitti_rigid_calib(short_t);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(e.message().find("found 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_kitti_rigid_calib((dir / "missing.txt").string()), Error);
}

TEST(KittiCalib, FoundInCalibFolderDriveFolderOrTheDateFolderAbove) {
  const auto root = fresh_dir();
  const auto date = root / "2011_09_26";
  const auto drive = date / "2011_09_26_drive_0005_sync";
  std::filesystem::create_directories(drive);
  const std::string name = "calib_imu_to_velo.txt";
  EXPECT_FALSE(find_kitti_calib(drive.string(), name).has_value());

  write_text(date / name, kImuToVelo);
  EXPECT_EQ(find_kitti_calib(drive.string(), name), (date / name).lexically_normal().string());
  write_text(drive / name, kImuToVelo);
  EXPECT_EQ(find_kitti_calib(drive.string(), name), (drive / name).string());
  write_text(drive / "calib" / name, kImuToVelo);
  EXPECT_EQ(find_kitti_calib(drive.string(), name), (drive / "calib" / name).string());
}

}  // namespace
}  // namespace lidar_slam
