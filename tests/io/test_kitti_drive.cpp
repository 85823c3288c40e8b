// The real KITTI drive in shared/data, unpacked into the build tree by the unpack_data
// fixture (or `bash shared/data/unpack.sh <build>/data`). A missing drive fails the test:
// silently skipping would report a green run that read nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lidar_slam/io/frame_source.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const fs::path kDrive = fs::path(LIDAR_SLAM_DATA_DIR) / "kitti_2011_09_26_drive_0005";

// POINTS from a PCD header, parsed here independently of the library's reader.
std::size_t header_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  for (std::string line; std::getline(in, line) && line.rfind("DATA", 0) != 0;) {
    std::istringstream words(line);
    std::string key;
    std::size_t value = 0;
    if (words >> key && key == "POINTS" && words >> value) return value;
  }
  ADD_FAILURE() << path << ": no POINTS line";
  return 0;
}

class KittiDrive : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::is_directory(kDrive / "velodyne_points" / "data"))
        << kDrive << " is missing: run `bash shared/data/unpack.sh " << LIDAR_SLAM_DATA_DIR
        << "` (or ctest, whose unpack_data fixture does it)";
  }
};

TEST_F(KittiDrive, OpensWith154FramesStampedByOxts) {
  const FrameSource source = FrameSource::open(kDrive.string());
  ASSERT_EQ(source.size(), 154U);
  EXPECT_EQ(source.time_source(), "oxts/timestamps.txt (154 date-time lines)");
  // 2011-09-26 13:04:32.349659964 and 13:04:48.150407950 UTC (date -u -d ... +%s).
  EXPECT_NEAR(source.stamps().front(), 1317042272.349659964, 1e-6);
  EXPECT_NEAR(source.stamps().back(), 1317042288.150407950, 1e-6);
  for (std::size_t i = 1; i < source.size(); ++i) {
    const double step = source.stamps()[i] - source.stamps()[i - 1];
    EXPECT_GT(step, 0.099) << i;
    EXPECT_LT(step, 0.111) << i;
  }
  EXPECT_EQ(fs::path(source.calib_dir()), kDrive / "calib");
  EXPECT_TRUE(source.labels_dir().empty());
  EXPECT_EQ(fs::path(source.paths()[10]).filename(), "0000000010.pcd");
}

TEST_F(KittiDrive, EveryFrameKeepsAllPointsButTheOriginOnes) {
  const FrameSource source = FrameSource::open(kDrive.string());
  ASSERT_EQ(source.size(), 154U);
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Scan scan = source.read(i);
    ASSERT_EQ(scan.index, i);
    EXPECT_EQ(scan.stamp, source.stamps()[i]);
    EXPECT_FALSE(scan.has_ring);
    EXPECT_FALSE(scan.has_time);
    EXPECT_EQ(scan.dropped_nonfinite, 0U) << scan.path;
    EXPECT_GE(scan.dropped_origin, 1U) << scan.path;  // the converter's (0,0,0,0) last point
    EXPECT_EQ(scan.points.size(), header_points(scan.path) - scan.dropped_origin) << scan.path;
    float lowest = 1.F;
    float highest = 0.F;
    for (const Point& p : scan.points) {
      lowest = std::min(lowest, p.intensity);
      highest = std::max(highest, p.intensity);
    }
    EXPECT_GE(lowest, 0.F) << scan.path;
    EXPECT_LE(highest, 1.F) << scan.path;
  }
}

TEST_F(KittiDrive, DataFolderGivenDirectlyGetsTheSameFramesAndTimes) {
  const FrameSource drive = FrameSource::open(kDrive.string());
  const FrameSource data = FrameSource::open((kDrive / "velodyne_points" / "data").string());
  EXPECT_EQ(data.paths(), drive.paths());
  EXPECT_EQ(data.stamps(), drive.stamps());
  EXPECT_EQ(data.calib_dir(), drive.calib_dir());
}

}  // namespace
}  // namespace lidar_slam
