// The real KITTI raw drive 2011_09_26_drive_0005 (unpacked by the unpack_data CTest fixture or
// `cmake --build <dir> --target data`): the figures SOURCE.md states, measured by our readers.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/kitti_calib.h"
#include "lidar_slam/io/time_parse.h"

namespace lidar_slam {
namespace {

const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";

// Missing data fails the test instead of skipping it: a silent skip would hide a broken setup.
::testing::AssertionResult data_present() {
  if (std::filesystem::is_directory(kDrive + "/oxts/data")) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << kDrive << " is missing: run `cmake --build <build dir> --target data` "
         << "(or bash ../shared/data/unpack.sh <build dir>/data)";
}

TEST(KittiOxtsDrive, RecordsPathLengthAndAccuracyMatchSourceMd) {
  ASSERT_TRUE(data_present());
  const GpsLog log = read_gps_log(kDrive);
  EXPECT_EQ(log.format, "oxts");
  EXPECT_EQ(log.rows_read, 154u);
  ASSERT_EQ(log.fixes.size(), 154u);  // every record is at least a plain fix
  EXPECT_TRUE(log.dropped.empty());

  double horizontal = 0.0, spatial = 0.0, min_acc = 1e9, max_acc = -1e9;
  std::set<int> posmodes;
  for (std::size_t i = 0; i < log.fixes.size(); ++i) {
    const GpsFix& f = log.fixes[i];
    EXPECT_EQ(f.line, i);
    if (i > 0) {
      const Eigen::Vector3d step = f.enu - log.fixes[i - 1].enu;
      horizontal += step.head<2>().norm();
      spatial += step.norm();
    }
    min_acc = std::min(min_acc, f.accuracy_m);
    max_acc = std::max(max_acc, f.accuracy_m);
    posmodes.insert(f.posmode);
  }
  EXPECT_NEAR(horizontal, 69.40, 0.1);
  EXPECT_NEAR(spatial, 69.43, 0.1);
  EXPECT_GE(min_acc, 0.30);
  EXPECT_LE(max_acc, 0.52);
  EXPECT_EQ(posmodes, (std::set<int>{-1, 4, 5}));  // no RTK-fixed stretch in this drive
  EXPECT_NEAR(log.fixes.front().stamp, *parse_datetime_seconds("2011-09-26 13:04:32.349659964"),
              1e-6);
  EXPECT_NEAR(log.fixes.back().stamp - log.fixes.front().stamp, 15.800748, 1e-5);
  ::testing::Test::RecordProperty("horizontal_path_m", std::to_string(horizontal));
  ::testing::Test::RecordProperty("path_3d_m", std::to_string(spatial));
}

TEST(KittiOxtsDrive, ImuToVeloCalibration) {
  ASSERT_TRUE(data_present());
  const auto path = find_kitti_calib(kDrive, "calib_imu_to_velo.txt");
  ASSERT_TRUE(path.has_value());
  const Eigen::Isometry3d calib = read_kitti_rigid_calib(*path);
  EXPECT_NEAR(calib.translation().x(), -0.8087, 1e-4);
  EXPECT_NEAR(calib.translation().y(), 0.3196, 1e-4);
  EXPECT_NEAR(calib.translation().z(), -0.7997, 1e-4);
}

}  // namespace
}  // namespace lidar_slam
