#pragma once
// Which range-image row a return belongs to when the file carries no ring field.
#include <cstdint>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/sensor_options.h"

namespace lidar_slam {

/// Nominal elevation of every row (degrees, row 0 lowest): the explicit table when the config
/// gives one, else bottom + row x resolution.
std::vector<double> elevation_table(const SensorOptions& sensor);

/// Row whose nominal elevation is nearest, or -1 when the angle lies more than half a row
/// spacing beyond the lowest or highest row.
int nearest_row(const std::vector<double>& table_deg, double elevation_deg);

/// Rows from the storage order of a cloud written laser by laser (KITTI's HDL-64E files):
/// each laser sweeps a full turn, so a new laser starts where the azimuth wraps back. Sweeps
/// are ordered top-down or bottom-up (decided by their mean elevation) and counted from the
/// start of the file, so a file cut short loses its last lasers, not the row assignment.
/// Sweeps of a few points are not lasers and get row -1. Returns an empty vector when the
/// cloud is not stored that way (more sweeps than rows, or fewer than half).
/// `azimuth_rad` holds atan2(y, x) of each point.
std::vector<std::int16_t> rows_from_scan_order(const std::vector<Point>& points,
                                               const std::vector<float>& azimuth_rad, int rows);

}  // namespace lidar_slam
