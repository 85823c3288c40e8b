#pragma once
// The sweep as a rows x columns image: row = beam (0 = lowest), column = azimuth bin with the
// forward direction (+x) in the centre column, growing counter-clockwise, wrapping.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/sensor_options.h"
#include "lidar_slam/frontend/elevation_table.h"

namespace lidar_slam {

struct RangeImage {
  int rows = 0;
  int cols = 0;
  /// Range per cell (metres), +infinity where there is no return. Index = row * cols + col.
  std::vector<float> range;
  /// Point per cell in the vehicle frame (sensor.mount applied), NaN where no return.
  std::vector<Eigen::Vector3f> point;
  /// Per-point time since sweep start (s): the cloud's own, else from the azimuth
  /// (sweep_time.h); NaN only where the cloud's time is.
  std::vector<float> time;
  /// Index of the scan point that filled the cell, -1 where no return.
  std::vector<std::int32_t> source_index;
  /// Nominal elevation of each row (degrees, sensor frame), from the sensor config.
  std::vector<double> row_elevation_deg;
  /// How the rows were assigned: "ring", "scan-order" or "elevation".
  const char* row_source = "elevation";

  int index(int row, int col) const { return row * cols + col; }
  bool valid(int cell) const {
    return range[static_cast<std::size_t>(cell)] < std::numeric_limits<float>::infinity();
  }
};

/// LiDAR-to-vehicle transform of the configured mount (R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Isometry3f mount_transform(const ExtrinsicOptions& mount);

/// Column of a sensor-frame direction: LeGO-LOAM's round(yaw / resolution) + cols / 2, so +x
/// lands in column cols / 2 and -x in column 0.
int azimuth_column(float x, float y, int cols);

/// Projects a scan: rows from the ring field, else from the point order (see
/// rows_from_scan_order), else from the elevation table; returns outside the configured range
/// or the rows are dropped. When two returns share a cell the later one wins (LeGO-LOAM).
RangeImage project_scan(const Scan& scan, const SensorOptions& sensor);

/// What projection keeps between scans, so that nothing is allocated or rebuilt once warm:
/// atan2(y, x) per point, and the row lookup of the elevation table (built again only when
/// the table changes; building it costs about as much as placing a VLP-16 scan's rows).
struct ProjectionScratch {
  std::vector<float> azimuth;
  std::optional<ElevationRows> rows;
};

/// The same into `image`, reusing its storage and `scratch`.
void project_scan(const Scan& scan, const SensorOptions& sensor, RangeImage& image,
                  ProjectionScratch& scratch);

}  // namespace lidar_slam
