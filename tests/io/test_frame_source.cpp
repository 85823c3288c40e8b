#include "lidar_slam/io/frame_source.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "expect_input_error.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::input_error_of;
using testing::scratch_dir;
using testing::write_file;

// A one-point scan whose x is the frame's tag, so the order of frames can be read back.
void write_tagged_bin(const fs::path& path, float tag) {
  Point p;
  p.x = tag;
  p.z = 1.F;
  write_kitti_bin(path.string(), {p});
}

fs::path three_frames(const fs::path& dir) {
  for (const int i : {0, 1, 2}) write_tagged_bin(dir / (std::to_string(i) + ".bin"), i);
  return dir;
}

TEST(FrameSource, SortsFramesNumericallyNotLexically) {
  const fs::path dir = scratch_dir();
  for (const int i : {10, 2, 1, 100}) {
    write_tagged_bin(dir / ("scan_" + std::to_string(i) + ".bin"), static_cast<float>(i));
  }
  write_file(dir / "notes.txt", "not a frame\n");
  const FrameSource source = FrameSource::open(dir.string());
  ASSERT_EQ(source.size(), 4U);
  const float expected[] = {1, 2, 10, 100};
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Scan scan = source.read(i);
    EXPECT_EQ(scan.index, i);
    EXPECT_EQ(scan.points.at(0).x, expected[i]);
  }
  EXPECT_EQ(fs::path(source.paths()[2]).filename(), "scan_10.bin");
}

TEST(FrameSource, MissingOrEmptyFolderIsAnError) {
  const fs::path dir = scratch_dir();
  const Error missing = input_error_of([&] { FrameSource::open((dir / "nope").string()); });
  EXPECT_TRUE(contains(missing.message(), "no such folder")) << missing.what();
  const Error empty = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_EQ(empty.where().file, dir.string());
  EXPECT_TRUE(contains(empty.message(), "no .bin or .pcd frames")) << empty.what();
  write_tagged_bin(dir / "000000.bin", 0);
  const Error file = input_error_of([&] { FrameSource::open((dir / "000000.bin").string()); });
  EXPECT_TRUE(contains(file.message(), "not a folder")) << file.what();
}

TEST(FrameSource, MixedExtensionsAreAnErrorNamingBoth) {
  const fs::path dir = scratch_dir();
  write_tagged_bin(dir / "000000.bin", 0);
  write_tagged_bin(dir / "000001.bin", 1);
  write_pcd((dir / "000002.pcd").string(), {});
  const Error e = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_TRUE(contains(e.message(), "2 .bin, 1 .pcd")) << e.what();
}

TEST(FrameSource, FileWithoutNumberOrRepeatedNumberIsAnError) {
  const fs::path dir = scratch_dir();
  write_tagged_bin(dir / "first.bin", 0);
  const Error no_number = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_EQ(no_number.where().file, (dir / "first.bin").string());
  fs::remove(dir / "first.bin");
  write_tagged_bin(dir / "1.bin", 0);
  write_tagged_bin(dir / "001.bin", 0);
  const Error repeated = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_TRUE(contains(repeated.message(), "same frame number 1")) << repeated.what();
}

TEST(FrameSource, WithoutTimesFileFramesAreAtScanPeriodSteps) {
  const fs::path dir = three_frames(scratch_dir());
  FrameSourceOptions options;
  options.scan_period = 0.05;
  const FrameSource source = FrameSource::open(dir.string(), options);
  EXPECT_EQ(source.stamps(), (std::vector<double>{0.0, 0.05, 0.1}));
  EXPECT_TRUE(contains(source.time_source(), "scan period")) << source.time_source();
  EXPECT_EQ(source.read(2).stamp, 0.1);
  EXPECT_TRUE(source.labels_dir().empty());
  EXPECT_TRUE(source.calib_dir().empty());
}

TEST(FrameSource, TimesTxtInSecondsIsUsed) {
  const fs::path dir = three_frames(scratch_dir());
  write_file(dir / "times.txt", "0.000000e+00\n1.036594e-01\n\n2.073292e-01\n\n");
  const FrameSource source = FrameSource::open(dir.string());
  EXPECT_EQ(source.stamps(), (std::vector<double>{0.0, 0.1036594, 0.2073292}));
  EXPECT_EQ(source.time_source(), "times.txt (3 lines of seconds)");
}

TEST(FrameSource, ExplicitTimesFileWinsAndMayHoldDateTimes) {
  const fs::path dir = three_frames(scratch_dir());
  write_file(dir / "times.txt", "0\n1\n2\n");
  write_file(dir / "mine.txt",
             "1970-01-01 00:01:00.25\n1970-01-01 00:01:00.35\n1970-01-01 00:01:00.45\n");
  FrameSourceOptions options;
  options.times_file = (dir / "mine.txt").string();
  const FrameSource source = FrameSource::open(dir.string(), options);
  ASSERT_EQ(source.stamps().size(), 3U);
  EXPECT_NEAR(source.stamps()[0], 60.25, 1e-9);
  EXPECT_NEAR(source.stamps()[2], 60.45, 1e-9);
  EXPECT_EQ(source.time_source(), options.times_file + " (3 date-time lines)");
  options.times_file = (dir / "absent.txt").string();
  EXPECT_THROW(FrameSource::open(dir.string(), options), Error);
}

TEST(FrameSource, DecreasingTimeIsAnErrorAtItsLine) {
  const fs::path dir = three_frames(scratch_dir());
  write_file(dir / "times.txt", "0.0\n0.2\n0.1\n");
  const Error e = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_EQ(e.where().file, (dir / "times.txt").string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_TRUE(contains(e.what(), "times.txt:3:")) << e.what();
  EXPECT_TRUE(contains(e.message(), "time 0.1 is earlier than the previous frame's 0.2"))
      << e.what();
}

TEST(FrameSource, DuplicateTimeIsAnErrorAtItsLine) {
  const fs::path dir = three_frames(scratch_dir());
  write_file(dir / "times.txt", "# no comments allowed\n");
  EXPECT_THROW(FrameSource::open(dir.string()), Error);
  write_file(dir / "times.txt", "0.0\n\n0.1\n0.1\n");
  const Error e = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_EQ(e.where().line, 4);
  EXPECT_TRUE(contains(e.message(), "duplicate")) << e.what();
}

TEST(FrameSource, TimesCountMustMatchFrames) {
  const fs::path dir = three_frames(scratch_dir());
  write_file(dir / "times.txt", "0.0\n0.1\n");
  const Error e = input_error_of([&] { FrameSource::open(dir.string()); });
  EXPECT_EQ(e.where().file, (dir / "times.txt").string());
  EXPECT_TRUE(contains(e.message(), "2 times for 3 frames")) << e.what();
}

TEST(FrameSource, SimulatorFolderHasFramesTimesAndLabels) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "frames");
  fs::create_directories(dir / "labels");
  fs::create_directories(dir / "calib");
  write_file(dir / "calib" / "calib_imu_to_velo.txt", "R: 1 0 0 0 1 0 0 0 1\nT: 0 0 0\n");
  write_pcd((dir / "frames" / "000000.pcd").string(), {});
  write_pcd((dir / "frames" / "000001.pcd").string(), {});
  write_file(dir / "times.txt", "5.0\n5.1\n");
  const FrameSource source = FrameSource::open(dir.string());
  EXPECT_EQ(source.size(), 2U);
  EXPECT_EQ(source.frames_dir(), (dir / "frames").string());
  EXPECT_EQ(source.labels_dir(), (dir / "labels").string());
  EXPECT_EQ(source.calib_dir(), (dir / "calib").string());
  EXPECT_EQ(source.stamps(), (std::vector<double>{5.0, 5.1}));
  EXPECT_TRUE(source.read(1).has_ring);
}

// A miniature KITTI raw layout: date folder with the calibration, drive folder below it.
fs::path mini_kitti_drive(const fs::path& root) {
  const fs::path drive = root / "2011_09_26" / "2011_09_26_drive_0001_sync";
  fs::create_directories(drive / "velodyne_points" / "data");
  fs::create_directories(drive / "oxts");
  for (const int i : {0, 1}) {
    write_tagged_bin(
        drive / "velodyne_points" / "data" / ("000000000" + std::to_string(i) + ".bin"), i);
  }
  write_file(drive / "oxts" / "timestamps.txt",
             "2011-09-26 13:04:32.349659964\n2011-09-26 13:04:32.449659964\n");
  write_file(root / "2011_09_26" / "calib_imu_to_velo.txt", "R: 1 0 0 0 1 0 0 0 1\n");
  return drive;
}

TEST(FrameSource, KittiRawDriveUsesOxtsTimesAndTheDateFolderCalibration) {
  const fs::path root = scratch_dir();
  const fs::path drive = mini_kitti_drive(root);
  fs::create_directories(drive / "labels");  // ignored: KITTI raw has no labels
  const FrameSource source = FrameSource::open(drive.string());
  EXPECT_EQ(source.size(), 2U);
  EXPECT_EQ(source.time_source(), "oxts/timestamps.txt (2 date-time lines)");
  EXPECT_NEAR(source.stamps()[0], 1317042272.349659964, 1e-6);
  EXPECT_NEAR(source.stamps()[1] - source.stamps()[0], 0.1, 1e-6);
  EXPECT_EQ(fs::path(source.calib_dir()), (root / "2011_09_26").lexically_normal());
  EXPECT_TRUE(source.labels_dir().empty());
  EXPECT_EQ(source.frames_dir(), (drive / "velodyne_points" / "data").string());
}

TEST(FrameSource, KittiVelodyneTimestampsWinOverOxts) {
  const fs::path drive = mini_kitti_drive(scratch_dir());
  write_file(drive / "velodyne_points" / "timestamps.txt",
             "2011-09-26 13:04:32.300000000\n2011-09-26 13:04:32.400000000\n");
  const FrameSource source = FrameSource::open(drive.string());
  EXPECT_EQ(source.time_source(), "velodyne_points/timestamps.txt (2 date-time lines)");
  EXPECT_NEAR(source.stamps()[0], 1317042272.3, 1e-6);
}

TEST(FrameSource, KittiDataFolderGivenDirectlyStillFindsTheDrive) {
  const fs::path drive = mini_kitti_drive(scratch_dir());
  const FrameSource source = FrameSource::open((drive / "velodyne_points" / "data/").string());
  EXPECT_EQ(source.time_source(), "oxts/timestamps.txt (2 date-time lines)");
  EXPECT_FALSE(source.calib_dir().empty());
}

TEST(FrameSource, StrideTwoKeepsFramesZeroTwoFourWithTheirOwnTimes) {
  const fs::path dir = scratch_dir();
  for (int i = 0; i < 7; ++i) write_tagged_bin(dir / (std::to_string(i) + ".bin"), i);
  // Uneven times, so a kept frame carrying its new index's time would show.
  write_file(dir / "times.txt", "0.0\n0.1\n0.25\n0.3\n0.5\n0.55\n0.7\n");
  FrameSourceOptions options;
  options.stride = 2;
  const FrameSource source = FrameSource::open(dir.string(), options);
  ASSERT_EQ(source.size(), 4U);
  EXPECT_EQ(source.stride(), 2U);
  EXPECT_EQ(source.stamps(), (std::vector<double>{0.0, 0.25, 0.5, 0.7}));
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Scan scan = source.read(i);
    EXPECT_EQ(scan.index, i);
    EXPECT_EQ(scan.points.at(0).x, static_cast<float>(2 * i));
    EXPECT_EQ(scan.stamp, source.stamps()[i]);
  }
  EXPECT_EQ(fs::path(source.paths()[3]).filename(), "6.bin");
  EXPECT_TRUE(contains(source.time_source(), "stride 2")) << source.time_source();
}

TEST(FrameSource, StrideChecksTheWholeTimesFileAndRejectsZero) {
  const fs::path dir = three_frames(scratch_dir());
  write_file(dir / "times.txt", "0.0\n0.1\n");  // one short: an error at any stride
  FrameSourceOptions options;
  options.stride = 2;
  const Error e = input_error_of([&] { FrameSource::open(dir.string(), options); });
  EXPECT_TRUE(contains(e.message(), "2 times for 3 frames")) << e.what();
  fs::remove(dir / "times.txt");
  options.stride = 5;  // longer than the sequence: the first frame alone
  EXPECT_EQ(FrameSource::open(dir.string(), options).size(), 1U);
  options.stride = 0;
  try {
    FrameSource::open(dir.string(), options);
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_EQ(err.kind(), ErrorKind::kUsage);
  }
}

TEST(FrameSource, ReadOutOfRangeIsAnInternalError) {
  const FrameSource source = FrameSource::open(three_frames(scratch_dir()).string());
  try {
    source.read(3);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInternal);
  }
}

}  // namespace
}  // namespace lidar_slam
