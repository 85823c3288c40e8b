// Bad recordings: each an input Error (exit 2) that names the file and, where there is one,
// the packet or message and its byte offset.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "expect_input_error.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::bytes_of;
using testing::contains;
using testing::input_error_of;
using testing::scratch_dir;
using testing::write_file;

const fs::path kRecordings =
    fs::path(LIDAR_SLAM_SOURCE_DIR) / ".." / "shared" / "data" / "recordings";

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A classic pcap (Ethernet) of UDP datagrams with the given payload sizes, port 2368.
std::string udp_capture(const std::vector<std::size_t>& sizes) {
  std::string out;
  out += bytes_of<std::uint32_t>(0xA1B2C3D4) + bytes_of<std::uint16_t>(2) +
         bytes_of<std::uint16_t>(4) + bytes_of<std::int32_t>(0) + bytes_of<std::uint32_t>(0) +
         bytes_of<std::uint32_t>(65535) + bytes_of<std::uint32_t>(1);
  for (std::size_t n : sizes) {
    std::string frame(14, '\0');
    frame[12] = 0x08;  // IPv4
    std::string ip(20, '\0');
    ip[0] = 0x45;
    ip[2] = static_cast<char>((20 + 8 + n) >> 8);
    ip[3] = static_cast<char>((20 + 8 + n) & 0xFF);
    ip[9] = 17;
    std::string udp(8, '\0');
    udp[0] = udp[2] = 0x09;
    udp[1] = udp[3] = 0x40;  // 2368
    udp[4] = static_cast<char>((8 + n) >> 8);
    udp[5] = static_cast<char>((8 + n) & 0xFF);
    const std::string packet = frame + ip + udp + std::string(n, 'x');
    out += bytes_of<std::uint32_t>(1000) + bytes_of<std::uint32_t>(0) +
           bytes_of<std::uint32_t>(static_cast<std::uint32_t>(packet.size())) +
           bytes_of<std::uint32_t>(static_cast<std::uint32_t>(packet.size())) + packet;
  }
  return out;
}

TEST(RecordingErrors, TruncatedPcapNamesThePacketAndItsOffset) {
  const fs::path file = scratch_dir() / "cut.pcap";
  const std::string whole = read_bytes(kRecordings / "velodyne_pcap" / "velodyne_example.pcap");
  // Keep the global header, one whole record (16 + 1248 bytes), half of the next.
  write_file(file, whole.substr(0, 24 + 1264 + 600));
  const Error e = input_error_of([&] { FrameSource::open(file.string()); });
  EXPECT_TRUE(contains(e.what(), file.string())) << e.what();
  EXPECT_EQ(e.where().offset, 24 + 1264) << e.what();
  EXPECT_TRUE(contains(e.what(), "packet 2")) << e.what();
}

TEST(RecordingErrors, PcapOfAnotherProtocolSaysWhatItHolds) {
  const fs::path file = scratch_dir() / "dns.pcap";
  write_file(file, udp_capture({64, 100, 512}));
  const Error e = input_error_of([&] { FrameSource::open(file.string()); });
  EXPECT_TRUE(contains(e.what(), "no Velodyne data packet")) << e.what();
  EXPECT_TRUE(contains(e.what(), "2 other UDP datagrams")) << e.what();
  // A 1206-byte datagram that is not Velodyne data: its packet and offset.
  write_file(file, udp_capture({64, 1206}));
  const Error bad = input_error_of([&] { FrameSource::open(file.string()); });
  EXPECT_TRUE(contains(bad.what(), "packet 2")) << bad.what();
  EXPECT_EQ(bad.where().offset, 24 + 16 + 14 + 28 + 64);
  EXPECT_TRUE(contains(bad.what(), "FF EE")) << bad.what();
}

TEST(RecordingErrors, NotAPcapAndNoGpsInIt) {
  const fs::path file = scratch_dir() / "text.pcap";
  write_file(file, "hello, not a capture\n");
  const Error e = input_error_of([&] { FrameSource::open(file.string()); });
  EXPECT_TRUE(contains(e.what(), "not a readable pcap")) << e.what();
  // A capture without position packets has no GPS track.
  const std::string vlp16 = (kRecordings / "velodyne_pcap" / "velodyne_example.pcap").string();
  const Error gps = input_error_of([&] { read_gps_log(vlp16); });
  EXPECT_TRUE(contains(gps.what(), "no Velodyne position packet")) << gps.what();
  // Position packets without a sentence (no GPS connected) say so.
  const std::string empty = (kRecordings / "velodyne_pcap" / "velodyne_vlp16.pcap").string();
  const Error none = input_error_of([&] { read_gps_log(empty); });
  EXPECT_TRUE(contains(none.what(), "carry no NMEA sentence")) << none.what();
}

TEST(RecordingErrors, BagWithoutTheTopicListsItsTopics) {
  const fs::path bag = kRecordings / "velodyne_ros2_nebula" / "vlp16" / "1673400471837873222";
  RecordingOptions options;
  options.topic = "/points";
  const Error e = input_error_of(
      [&] { open_recording_frames((bag / "1673400471837873222_0.db3").string(), options); });
  EXPECT_TRUE(contains(e.what(), "no topic /points")) << e.what();
  EXPECT_TRUE(contains(e.what(), "/velodyne_packets (velodyne_msgs/msg/VelodyneScan, 4 messages)"))
      << e.what();
}

TEST(RecordingErrors, TruncatedBagIsAnInputError) {
  const fs::path file = scratch_dir() / "cut.db3";
  const std::string whole = read_bytes(kRecordings / "velodyne_ros2_nebula" / "vlp16" /
                                       "1673400471837873222" / "1673400471837873222_0.db3");
  write_file(file, whole.substr(0, whole.size() / 2));
  const Error e = input_error_of([&] {
    const FrameSource s = FrameSource::open(file.string());
    for (std::size_t i = 0; i < s.size(); ++i) s.read(i);
  });
  EXPECT_TRUE(contains(e.what(), file.string())) << e.what();
}

}  // namespace
}  // namespace lidar_slam
