// libFuzzer target: an MCAP file (ROS 2's bag storage since Iron): the summary and its
// indexes, or the linear pass when it has none; chunks plain, zstd and lz4; every message of
// every topic read back, then the PointCloud2 frames and the NavSatFix GPS log through the
// decoders the .db3 bags share. Seeds (tests/fuzz/corpus/fuzz_mcap), from the repo root:
//   python3 tests/fixtures/write_ros2_bag.py seed - |
//     node tests/fixtures/write_mcap.js tests/fuzz/corpus/fuzz_mcap/zstd_4096_index.mcap zstd 4096
// (and none 0 index, none 4096 noindex, lz4 4096 index).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/mcap_bag.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("bag.mcap", data, size);
  try {
    lidar_slam::McapBag bag(path);
    lidar_slam::BagMessage m;
    for (const lidar_slam::BagTopic& t : bag.topics()) {
      bag.start(t, 12);
      while (bag.next(m)) {
        if (m.data.size() > 12) __builtin_trap();  // a prefix read gives the prefix at most
      }
      std::size_t n = 0;
      bag.start(t);
      while (bag.next(m)) ++n;
      if (n != t.messages) __builtin_trap();  // the count listed is the count read
    }
  } catch (const lidar_slam::Error&) {
  }
  try {
    const lidar_slam::FrameSource source = lidar_slam::FrameSource::open(path);
    for (std::size_t i = 0; i < source.size(); ++i) {
      const lidar_slam::Scan scan = source.read(i);
      for (const lidar_slam::Point& p : scan.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
        if (scan.has_time && !std::isfinite(p.time)) __builtin_trap();
      }
    }
  } catch (const lidar_slam::Error&) {
  }
  try {
    const lidar_slam::GpsLog log = lidar_slam::read_gps_log(path);
    for (const lidar_slam::GpsFix& f : log.fixes) {
      if (!f.enu.allFinite()) __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
