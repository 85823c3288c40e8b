// libFuzzer target: an MCAP file (ROS 2's bag storage since Iron): the summary and its
// indexes, or the linear pass when it has none; chunks plain, zstd and lz4; every message of
// every topic read back, then the PointCloud2 frames and the NavSatFix GPS log through the
// decoders the .db3 bags share. Seeds (tests/fuzz/corpus/fuzz_mcap), from the repo root:
//   python3 tests/fixtures/write_ros2_bag.py seed - |
//     node tests/fixtures/write_mcap.js tests/fuzz/corpus/fuzz_mcap/zstd_4096_index.mcap zstd 4096
// (and none 0 index, none 4096 noindex, lz4 4096 index).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"
#include "lidar_slam/common/error.h"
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
  lidar_slam::fuzz::read_every_frame(path);
  lidar_slam::fuzz::read_gps_fixes(path);
  return 0;
}
