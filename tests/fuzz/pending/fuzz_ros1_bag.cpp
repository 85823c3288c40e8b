// Not built yet (CMake builds tests/fuzz/*.cpp only): move it up one folder once a run of
// scripts/fuzz.sh --runs 30000 on it finds nothing; see docs/FUZZING.md.
// libFuzzer target: a ROS 1 .bag: our record walk (ros1_bag_records.cpp), then rosbag_storage
// reading the chunks (none, bz2, lz4) and the index, whose exceptions must become input
// Errors, then the ROS 1 deserialisation of the PointCloud2 frames; then the same bag as a GPS
// log of NavSatFix messages.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("input.bag", data, size);
  try {
    const lidar_slam::FrameSource source = lidar_slam::FrameSource::open(path);
    for (std::size_t i = 0; i < source.size(); ++i) {
      const lidar_slam::Scan scan = source.read(i);
      for (const lidar_slam::Point& p : scan.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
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
