#pragma once
// Decoders of the ROS message types a recording's frames and GPS come in, from their CDR
// serialisation (cdr_reader.h): sensor_msgs/msg/PointCloud2 and sensor_msgs/msg/NavSatFix.
// Each reads the message's own layout; nothing is assumed about the driver that wrote it.
#include <cstdint>
#include <string>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {

constexpr const char* kPointCloud2Type = "sensor_msgs/msg/PointCloud2";
constexpr const char* kNavSatFixType = "sensor_msgs/msg/NavSatFix";

/// builtin_interfaces/Time as epoch seconds, summed as the KITTI date-time parser sums
/// (whole seconds + nanoseconds / 1e9), so the same instant gives the same double.
double ros_time_seconds(std::int32_t sec, std::uint32_t nanosec);

/// Reads a std_msgs/Header (stamp, frame_id) and returns the stamp in epoch seconds.
double read_ros_header(CdrReader& cdr);

/// How a cloud's per-point times were read, for reports.
struct CloudTimeField {
  std::string name;       ///< "time", "t", "timestamp" or empty when the cloud has none
  bool absolute = false;  ///< epoch times (made relative to the cloud's earliest point)
};

/// Decodes a PointCloud2 (after its header) into scan: x, y, z (required) and intensity, ring,
/// time / t / timestamp when present, of any datatype and either endianness, organised or
/// not. Non-finite and (0,0,0) points are dropped and counted as every reader does. Per-point
/// times become seconds since the cloud's earliest point (integer times are nanoseconds).
CloudTimeField decode_point_cloud2(CdrReader& cdr, Scan& scan);

/// A NavSatFix (after its header) as a fix candidate: status -1 is no fix, 0 a single fix,
/// 1 (SBAS) and 2 (GBAS) differential; the horizontal sigma from a known covariance.
GpsFix decode_nav_sat_fix(CdrReader& cdr);

}  // namespace lidar_slam
