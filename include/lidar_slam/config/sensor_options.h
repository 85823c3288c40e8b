#pragma once
#include <limits>
#include <string>
#include <vector>

#include "lidar_slam/config/field.h"

namespace lidar_slam {

/// A rigid transform given as translation (m) and roll/pitch/yaw (degrees, applied as
/// R = Rz(yaw) * Ry(pitch) * Rx(roll)).
struct ExtrinsicOptions {
  double x = 0.0, y = 0.0, z = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
};

template <class V>
void visit(V& v, ExtrinsicOptions& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("z", o.z, "metres");
  v.field("roll", o.roll_deg, "degrees, about x", -180.0, 180.0);
  v.field("pitch", o.pitch_deg, "degrees, about y", -90.0, 90.0);
  v.field("yaw", o.yaw_deg, "degrees, about z", -180.0, 180.0);
}

struct LeverArmOptions {
  double x = 0.0, y = 0.0, z = 0.0;
};

template <class V>
void visit(V& v, LeverArmOptions& o) {
  v.field("x", o.x, "metres");
  v.field("y", o.y, "metres");
  v.field("z", o.z, "metres");
}

/// The spinning LiDAR and how it sits on the vehicle. The beam layout defaults to `auto`:
/// taken from the first scans (frontend/sensor_model.h), so an unknown sensor needs no table.
struct SensorOptions {
  static constexpr int kAuto = 0;  ///< rows / columns: from the data
  std::string name = "LiDAR";
  int rows = kAuto;     ///< beams = range-image rows (0 = lowest beam); kAuto = from the data
  int columns = kAuto;  ///< azimuth bins = range-image columns; kAuto = firings per turn found
  /// Vertical angles: an explicit table, else linear (bottom + resolution, both given), else
  /// (both NaN = `auto`) the beam elevations found in the data.
  double elevation_bottom_deg = std::numeric_limits<double>::quiet_NaN();      ///< row 0
  double elevation_resolution_deg = std::numeric_limits<double>::quiet_NaN();  ///< row spacing
  /// Explicit per-row elevations (degrees, row 0 first); when non-empty it overrides the
  /// linear model and must have `rows` entries in increasing order.
  std::vector<double> elevation_table_deg;
  double min_range = 1.0;    ///< metres; closer returns (the vehicle itself) are dropped
  double max_range = 120.0;  ///< metres; farther returns are dropped
  double scan_period = 0.1;  ///< seconds per sweep, used when no time source is given
  /// Turning direction seen from above and where a sweep starts (degrees, counter-clockwise
  /// from +x in the sensor frame). They give each point its time in the sweep when the cloud
  /// has no per-point time, as LeGO-LOAM does from the azimuth. Velodyne heads turn
  /// clockwise; 180 starts the sweep behind the sensor, as the simulator does.
  std::string spin = "clockwise";
  double sweep_start_deg = 180.0;
  /// Where the LiDAR sits on the vehicle (vehicle frame: x forward, y left, z up, level when
  /// the vehicle is level). A tilted mount goes here so slopes are measured against gravity.
  ExtrinsicOptions mount;
  /// GPS antenna position in the vehicle frame, used to compare LiDAR poses with GPS fixes.
  LeverArmOptions gps_antenna;
};

template <class V>
void visit(V& v, SensorOptions& o) {
  v.field("name", o.name, "free text shown in reports");
  v.auto_field("rows", o.rows, "beams = range-image rows, auto = from the data", 1.0, 512.0);
  v.auto_field("columns", o.columns, "azimuth bins a turn, auto = the data's azimuth step", 16.0,
               16384.0);
  v.auto_field("elevation_bottom_deg", o.elevation_bottom_deg,
               "elevation of the lowest beam, auto = from the data", -90.0, 90.0);
  v.auto_field("elevation_resolution_deg", o.elevation_resolution_deg,
               "spacing between beams, auto = from the data", 0.01, 45.0);
  v.auto_field("elevation_table_deg", o.elevation_table_deg,
               "explicit per-row elevations, lowest first; overrides bottom + resolution");
  v.field("min_range", o.min_range, "metres", 0.0, 1000.0);
  v.field("max_range", o.max_range, "metres", 0.1, 10000.0);
  v.field("scan_period", o.scan_period, "seconds per sweep", 0.001, 10.0);
  v.choice("spin", o.spin, "clockwise | counter_clockwise (seen from above)",
           {"clockwise", "counter_clockwise"});
  v.field("sweep_start_deg", o.sweep_start_deg,
          "azimuth where a sweep starts, counter-clockwise from +x", -360.0, 360.0);
  v.section("mount", o.mount, "LiDAR-to-vehicle extrinsic");
  v.section("gps_antenna", o.gps_antenna, "GPS antenna lever arm in the vehicle frame");
}

}  // namespace lidar_slam
