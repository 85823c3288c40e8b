// libFuzzer target: one CDR message read as a sensor_msgs/msg/PointCloud2 (header, layout,
// every point decoded) and, from the same bytes, as a sensor_msgs/msg/NavSatFix.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/ros_messages.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    lidar_slam::CdrReader cdr(data, size, "message.cdr", "message 1");
    lidar_slam::read_ros_header(cdr);
    lidar_slam::Scan scan;
    lidar_slam::decode_point_cloud2(cdr, scan);
    for (const lidar_slam::Point& p : scan.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.intensity)) __builtin_trap();
      if (scan.has_time && !(p.time >= 0.F)) __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  try {
    lidar_slam::CdrReader cdr(data, size, "message.cdr", "message 1");
    lidar_slam::read_ros_header(cdr);
    const lidar_slam::GpsFix fix = lidar_slam::decode_nav_sat_fix(cdr);
    if (fix.accuracy_m != -1.0 && !(fix.accuracy_m >= 0)) __builtin_trap();
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
