#pragma once
// Reading a per-frame times file; internal to FrameSource.
#include <cstdint>
#include <string>
#include <vector>

namespace lidar_slam::detail {

struct FrameTimes {
  std::vector<double> stamps;       ///< seconds (since the Unix epoch for date-time lines)
  bool date_time = false;           ///< the lines were KITTI date-times, not plain seconds
  std::vector<std::int64_t> lines;  ///< the line of each stamp (1-based), for error messages
  std::int64_t last_line = 0;       ///< the file's line count, where a missing time would go
};

/// One time per non-empty line: plain seconds ("1.5", "1.5e+01") or KITTI date-time
/// ("2011-09-26 13:04:32.349659964"), not mixed. Times must strictly increase: a decreasing
/// or repeated time is an input error at its line, because frame intervals are divided by
/// downstream (velocities, de-skew, interpolation) and a silent fix-up would hide a broken
/// recording from the user.
FrameTimes read_frame_times(const std::string& path);

}  // namespace lidar_slam::detail
