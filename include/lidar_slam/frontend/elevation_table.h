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

/// nearest_row of a return's elevation, computed as projection does (atan2 of z over the
/// horizontal distance, in float, then degrees), for any (z, horizontal) - but with atan2 only
/// for returns within 1e-5 rad of a row boundary: the others are placed by comparing z /
/// horizontal with the tangents of the boundaries, which cannot disagree with atan2 that far
/// from one. The boundaries are the float angles where nearest_row changes, found exactly.
class ElevationRows {
 public:
  explicit ElevationRows(const std::vector<double>& table_deg);
  int row(float z, float horizontal) const;
  const std::vector<double>& table() const { return table_deg_; }

 private:
  int row_of_angle(float elevation_rad) const;
  /// The row of a slope z / horizontal when it is clear of every boundary, else kNeedsAngle.
  int row_of_slope(double slope) const;
  void build_slope_bins();

  static constexpr int kNeedsAngle = -2;
  static constexpr int kSlopeBins = 4096;

  std::vector<double> table_deg_;
  bool sorted_ = true;            ///< strictly increasing; otherwise nearest_row every time
  std::vector<float> boundary_;   ///< smallest angle of row k - 1 (k = 0: of row 0; last: of -1)
  std::vector<double> tan_low_;   ///< tan(boundary - 1e-5 rad)
  std::vector<double> tan_high_;  ///< tan(boundary + 1e-5 rad)
  /// row_of_slope of every slope of an equal bin, or kNeedsAngle where that is not one row;
  /// empty when not sorted. Bin b holds the slopes bins_low_ + [b, b + 1) / bins_scale_.
  std::vector<std::int16_t> bins_;
  double bins_low_ = 0.0, bins_scale_ = 0.0;
};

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
