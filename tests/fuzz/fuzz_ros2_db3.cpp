// libFuzzer target: a ROS 2 .db3 bag (sqlite3) of VelodyneScan or PointCloud2 messages: the
// topic listing, the message stepping, the CDR reader and the packets or points inside; then
// the same bag as a GPS log of NavSatFix messages.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("bag.db3", data, size);
  try {
    const lidar_slam::FrameSource source = lidar_slam::FrameSource::open(path);
    for (std::size_t i = 0; i < source.size(); ++i) {
      const lidar_slam::Scan scan = source.read(i);
      // A point's time is NaN by contract when the cloud carries no time field.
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
