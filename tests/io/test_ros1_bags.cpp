// ROS 1 bags written by tests/fixtures/write_ros1_bag.py (Debian's python3-rosbag, the ROS
// project's own writer): KITTI drive 0005 frames in none, lz4 and bz2 chunks must read as the
// same frames read as PCD, the NavSatFix topic as the OXTS records, and a broken file must be
// an input error at the byte offset of the broken record.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "expect_input_error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/recording_info.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::input_error_of;

const std::string kWriter =
    "/usr/bin/python3 " + std::string(LIDAR_SLAM_SOURCE_DIR) + "/tests/fixtures/write_ros1_bag.py";
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";

void run_writer(const std::string& args) {
  const std::string command = kWriter + " " + args;
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t le32_at(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

void expect_same_frames(const FrameSource& bag, const FrameSource& pcd, std::size_t n) {
  ASSERT_EQ(bag.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(bag.stamps()[i], pcd.stamps()[i]) << "frame " << i;
    const Scan a = bag.read(i), b = pcd.read(i);
    ASSERT_EQ(a.points.size(), b.points.size());
    EXPECT_EQ(a.dropped_origin, b.dropped_origin);
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      ASSERT_EQ(std::memcmp(&a.points[k], &b.points[k], 4 * sizeof(float)), 0) << k;
    }
  }
}

TEST(Ros1Bags, KittiFramesInEveryCompressionEqualThePcdFramesAndTheFixesTheOxts) {
  const fs::path dir = testing::scratch_dir();
  run_writer("kitti " + kDrive + " " + dir.string() + " none:2 lz4:2 bz2:1");
  const FrameSource pcd = FrameSource::open(kDrive);
  for (const auto& [name, frames] :
       {std::pair{"none", 2U}, std::pair{"lz4", 2U}, std::pair{"bz2", 1U}}) {
    SCOPED_TRACE(name);
    const std::string bag = (dir / ("kitti_" + std::string(name) + ".bag")).string();
    expect_same_frames(FrameSource::open(bag), pcd, frames);
    EXPECT_TRUE(contains(inspect_recording(bag).format, std::string(name) + " chunks"));
  }
  // --stamp bag: the writer received every message 2 ms after its header stamp.
  FrameSourceOptions options;
  options.stamp = FrameStamp::kBag;
  const FrameSource received = FrameSource::open((dir / "kitti_lz4.bag").string(), options);
  EXPECT_NEAR(received.stamps()[1] - pcd.stamps()[1], 0.002, 1e-6);
  EXPECT_TRUE(contains(received.time_source(), "bag receive times of /velodyne_points"));
  const GpsLog fixes = read_gps_log((dir / "kitti_bz2.bag").string()), oxts = read_gps_log(kDrive);
  EXPECT_EQ(fixes.format, "navsatfix");
  ASSERT_EQ(fixes.fixes.size(), oxts.fixes.size());
  for (std::size_t i = 0; i < fixes.fixes.size(); ++i) {
    EXPECT_EQ(fixes.fixes[i].stamp, oxts.fixes[i].stamp);
    EXPECT_EQ(fixes.fixes[i].lat_deg, oxts.fixes[i].lat_deg);
    EXPECT_EQ(fixes.fixes[i].lon_deg, oxts.fixes[i].lon_deg);
    EXPECT_EQ(fixes.fixes[i].alt_m, oxts.fixes[i].alt_m);
    EXPECT_DOUBLE_EQ(fixes.fixes[i].accuracy_m, oxts.fixes[i].accuracy_m);
  }
}

// The seed bag: magic (13 bytes), bag header record, then its one uncompressed chunk.
std::size_t first_chunk_offset(const std::string& b) {
  const std::size_t header_len = le32_at(b, 13);
  return 13 + 4 + header_len + 4 + le32_at(b, 13 + 4 + header_len);
}

Error error_of_bytes(const fs::path& dir, const std::string& bytes) {
  const fs::path p = dir / "broken.bag";
  testing::write_file(p, bytes);
  return input_error_of([&] { FrameSource::open(p.string()); });
}

TEST(Ros1Bags, TruncatedOrBrokenRecordsAreInputErrorsAtTheirOffset) {
  const fs::path dir = testing::scratch_dir();
  run_writer("seed " + (dir / "seed.bag").string());
  const std::string good = read_bytes(dir / "seed.bag");
  EXPECT_EQ(FrameSource::open((dir / "seed.bag").string()).read(0).points.size(), 8U);
  const std::size_t chunk = first_chunk_offset(good);
  const std::string at_chunk = "(byte " + std::to_string(chunk) + ")";
  // Cut inside the chunk: the bag header's index lies past the end.
  const Error cut = error_of_bytes(dir, good.substr(0, chunk + 100));
  EXPECT_TRUE(contains(cut.what(), "broken.bag (byte 13)")) << cut.what();
  EXPECT_TRUE(contains(cut.what(), "truncated")) << cut.what();
  std::string huge = good;
  const std::uint32_t too_long = 0x7ffffff0;
  std::memcpy(&huge[chunk], &too_long, 4);
  const Error header = error_of_bytes(dir, huge);
  EXPECT_TRUE(contains(header.what(), at_chunk)) << header.what();
  EXPECT_TRUE(contains(header.what(), "runs past the end of the file")) << header.what();
  std::string zstd = good;
  zstd.replace(zstd.find("compression=none"), 16, "compression=zstd");
  const Error compression = error_of_bytes(dir, zstd);
  EXPECT_TRUE(contains(compression.what(), at_chunk)) << compression.what();
  EXPECT_TRUE(contains(compression.what(), "compression 'zstd'")) << compression.what();
  const Error magic = error_of_bytes(dir, "#ROSBAG V1.2\n" + good.substr(13));
  EXPECT_TRUE(contains(magic.what(), "(byte 0)")) << magic.what();
  const Error topic = input_error_of([&] {
    FrameSourceOptions o;
    o.topic = "/velodyne_points";
    FrameSource::open((dir / "seed.bag").string(), o);
  });
  EXPECT_TRUE(contains(topic.what(),
                       "no topic /velodyne_points; the bag holds: /fix "
                       "(sensor_msgs/NavSatFix, 1 messages), /points"))
      << topic.what();
}

}  // namespace
}  // namespace lidar_slam
