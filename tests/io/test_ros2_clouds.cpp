// PointCloud2 and NavSatFix in ROS 2 .db3 bags written by tests/fixtures/write_ros2_bag.py,
// a writer with its own CDR encoder: the same made-up cloud in several layouts must read back
// the same, and KITTI drive 0005 frames from a bag must equal the same frames read as PCD.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "expect_input_error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/ros2_frames.h"
#include "lidar_slam/io/ros_messages.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::input_error_of;

const std::string kWriter =
    std::string(LIDAR_SLAM_SOURCE_DIR) + "/tests/fixtures/write_ros2_bag.py";
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";

std::string write_bag(const std::string& args, const std::string& name) {
  const std::string out = (testing::scratch_dir() / name).string();
  const std::string command = "python3 " + kWriter + " " + args + " " + out;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

Scan first_frame(const std::string& bag, const std::string& topic) {
  Scan scan;
  open_ros2_frames(bag, topic)->read(0, scan);
  return scan;
}

TEST(Ros2Clouds, EveryLayoutReadsAsThePlainCloud) {
  const std::string bag = write_bag("layouts", "layouts.db3");
  const Scan plain = first_frame(bag, "/plain");
  ASSERT_EQ(plain.points.size(), 60U);
  EXPECT_FALSE(plain.has_ring);
  for (const char* topic :
       {"/big_endian_float64", "/organised_padded", "/ouster_t", "/absolute_timestamp"}) {
    const Scan s = first_frame(bag, topic);
    ASSERT_EQ(s.points.size(), plain.points.size()) << topic;
    EXPECT_TRUE(s.has_time) << topic;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      EXPECT_EQ(s.points[i].x, plain.points[i].x) << topic << " point " << i;
      EXPECT_EQ(s.points[i].y, plain.points[i].y) << topic << " point " << i;
      EXPECT_EQ(s.points[i].z, plain.points[i].z) << topic << " point " << i;
      EXPECT_EQ(s.points[i].intensity, plain.points[i].intensity) << topic << " point " << i;
      // The writer's times step 1.5625 ms (Ouster's t: 1 us) from the earliest point.
      const double step = std::string(topic) == "/ouster_t" ? 1e-6 : 0.0015625;
      EXPECT_NEAR(s.points[i].time, i * step, 1e-6) << topic << " point " << i;
      if (std::string(topic) != "/absolute_timestamp") {
        EXPECT_EQ(s.points[i].ring, static_cast<int>(i % 16)) << topic << " point " << i;
      }
    }
  }
}

TEST(Ros2Clouds, NanAndOutOfRangePointsAreDroppedAndCountedAndAMissingZIsAnError) {
  const std::string bag = write_bag("layouts", "layouts.db3");
  const Scan holes = first_frame(bag, "/not_dense");
  EXPECT_EQ(holes.points.size(), 54U);
  EXPECT_EQ(holes.dropped_nonfinite, 6U);
  const Scan far = first_frame(bag, "/far_float64");  // 1e300 m does not fit a float
  EXPECT_EQ(far.points.size(), 54U);
  EXPECT_EQ(far.dropped_nonfinite, 6U);
  const Error e = input_error_of([&] { first_frame(bag, "/no_z"); });
  EXPECT_TRUE(contains(e.what(), "layouts.db3")) << e.what();
  EXPECT_TRUE(contains(e.what(), "without fields x, y and z")) << e.what();
  EXPECT_TRUE(contains(e.what(), "at byte")) << e.what();
}

TEST(Ros2Clouds, SeveralCloudTopicsWithoutTopicIsAnErrorListingThem) {
  const std::string bag = write_bag("layouts", "layouts.db3");
  const Error e = input_error_of([&] { open_ros2_frames(bag, ""); });
  EXPECT_TRUE(contains(e.what(), "several PointCloud2 topics")) << e.what();
  EXPECT_TRUE(contains(e.what(), "/ouster_t (sensor_msgs/msg/PointCloud2, 1 messages)"))
      << e.what();
  const Error missing = input_error_of([&] { open_ros2_frames(bag, "/velodyne_points"); });
  EXPECT_TRUE(contains(missing.what(), "no topic /velodyne_points")) << missing.what();
  const Error wrong = input_error_of([&] { open_ros2_frames(bag, "/fix"); });
  EXPECT_TRUE(contains(wrong.what(), "/fix is sensor_msgs/msg/NavSatFix")) << wrong.what();
}

TEST(Ros2Clouds, NavSatFixStatusAndCovariance) {
  const std::string bag = write_bag("layouts", "layouts.db3");
  GpsReadOptions options;
  options.min_fix = FixQuality::kNone;
  const GpsLog log = read_gps_log(bag, options);
  EXPECT_EQ(log.format, "navsatfix");
  EXPECT_EQ(log.rows_read, 4U);
  ASSERT_EQ(log.fixes.size(), 3U);
  EXPECT_EQ(log.dropped.at(drop_reason::kNoFix), 1U);  // status -1 with a NaN position
  EXPECT_EQ(log.fixes[0].fix, FixQuality::kSingle);
  EXPECT_DOUBLE_EQ(log.fixes[0].accuracy_m, 0.5);
  EXPECT_EQ(log.fixes[1].fix, FixQuality::kDgps);
  EXPECT_DOUBLE_EQ(log.fixes[1].accuracy_m, 0.02);
  EXPECT_EQ(log.fixes[2].accuracy_m, -1.0);  // covariance type unknown
  EXPECT_DOUBLE_EQ(log.fixes[1].stamp, 1700000002.0);
  EXPECT_DOUBLE_EQ(log.fixes[1].lat_deg, 48.1001);
  options.min_fix = FixQuality::kDgps;
  EXPECT_EQ(read_gps_log(bag, options).fixes.size(), 2U);
}

// fuzz_point_cloud2 finding 1: a cloud of width 0 and a height near 2^32 looped over every
// empty row (minutes under the sanitizers); a width-0 cloud now visits no row.
TEST(Ros2Clouds, FuzzFinding1WidthZeroWithAHugeHeightEndsAtOnce) {
  std::ifstream in(std::string(LIDAR_SLAM_SOURCE_DIR) +
                       "/tests/fuzz/corpus/fuzz_point_cloud2/finding1_width0_height_max.cdr",
                   std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  ASSERT_FALSE(bytes.empty());
  Scan scan;
  try {
    CdrReader cdr(bytes.data(), bytes.size(), "finding1.cdr", "message 1");
    read_ros_header(cdr);
    decode_point_cloud2(cdr, scan);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput) << e.what();
  }
  EXPECT_TRUE(scan.points.empty());
}

TEST(Ros2Clouds, KittiFramesFromABagEqualTheSameFramesAsPcd) {
  const std::string bag = write_bag("kitti " + kDrive + " 2", "kitti.db3");
  const FrameSource from_bag = FrameSource::open(bag);
  const FrameSource from_pcd = FrameSource::open(kDrive);
  ASSERT_EQ(from_bag.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(from_bag.stamps()[i], from_pcd.stamps()[i]) << "frame " << i;
    const Scan a = from_bag.read(i), b = from_pcd.read(i);
    ASSERT_EQ(a.points.size(), b.points.size());
    EXPECT_EQ(a.dropped_origin, b.dropped_origin);
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      ASSERT_EQ(std::memcmp(&a.points[k], &b.points[k], 4 * sizeof(float)), 0) << k;
    }
  }
  // NavSatFix from the OXTS records: the same positions, times and accuracy as OXTS gives.
  const GpsLog fixes = read_gps_log(bag), oxts = read_gps_log(kDrive);
  ASSERT_EQ(fixes.fixes.size(), oxts.fixes.size());
  for (std::size_t i = 0; i < fixes.fixes.size(); ++i) {
    EXPECT_EQ(fixes.fixes[i].stamp, oxts.fixes[i].stamp);
    EXPECT_EQ(fixes.fixes[i].lat_deg, oxts.fixes[i].lat_deg);
    EXPECT_EQ(fixes.fixes[i].lon_deg, oxts.fixes[i].lon_deg);
    EXPECT_EQ(fixes.fixes[i].alt_m, oxts.fixes[i].alt_m);
    EXPECT_DOUBLE_EQ(fixes.fixes[i].accuracy_m, oxts.fixes[i].accuracy_m);
  }
}

}  // namespace
}  // namespace lidar_slam
