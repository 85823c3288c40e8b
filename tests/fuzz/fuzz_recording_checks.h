#pragma once
// What every recording reader under fuzz must hold, whatever the bytes: it either throws an
// input Error or hands out frames and fixes made of finite numbers. One home for the checks
// the bag, pcap and GPS-log targets share.
#include <cmath>
#include <cstddef>
#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"

namespace lidar_slam::fuzz {

/// Opens `path` as a frame source and reads every frame: each point finite, and its time
/// finite when the scan has per-point times (NaN is the "no time" value otherwise).
inline void read_every_frame(const std::string& path) {
  try {
    const FrameSource source = FrameSource::open(path);
    for (std::size_t i = 0; i < source.size(); ++i) {
      const Scan scan = source.read(i);
      for (const Point& p : scan.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
        if (scan.has_time && !std::isfinite(p.time)) __builtin_trap();
      }
    }
  } catch (const Error&) {
  }
}

/// Reads `path` as a GPS log: every fix's local position and stamp finite.
inline void read_gps_fixes(const std::string& path) {
  try {
    const GpsLog log = read_gps_log(path);
    for (const GpsFix& fix : log.fixes) {
      if (!fix.enu.allFinite() || !std::isfinite(fix.stamp)) __builtin_trap();
    }
  } catch (const Error&) {
  }
}

}  // namespace lidar_slam::fuzz
