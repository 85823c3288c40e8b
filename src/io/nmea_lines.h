#pragma once
// NMEA sentences that do not come from a text file of their own (the position packets of a
// Velodyne capture); internal to io/.
#include <string>
#include <vector>

#include "csv_text.h"
#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {

/// read_nmea on lines already in memory; `path` and each line's number name the source in
/// errors (for a capture: the file and the packet number).
GpsLog read_nmea_lines(const std::string& path, const std::vector<csv_text::TextLine>& lines,
                       const GpsReadOptions& options);

}  // namespace lidar_slam
