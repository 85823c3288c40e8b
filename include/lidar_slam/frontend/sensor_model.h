#pragma once
// The beam layout of a spinning LiDAR read from its first scans: what `auto` in the sensor
// config becomes, and the check of explicit values against the same scans (a config written
// for another sensor, or for another rate of the same one, leaves the range image striped or
// rows empty without any error).
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/sensor_options.h"
#include "lidar_slam/io/frame_source.h"

namespace lidar_slam {

/// What the scans show, whatever the config says.
struct SensorEstimate {
  int rows = 0;                        ///< beams found; 0 when the scans had no return
  int columns = 0;                     ///< firings a turn: 360 deg / azimuth_step_deg, rounded
  double azimuth_step_deg = 0.0;       ///< median step between azimuth-neighbours of a beam
  std::size_t azimuth_steps = 0;       ///< steps the median is over
  std::vector<double> elevations_deg;  ///< per beam, lowest first: median of its returns
  std::string rows_from;               ///< "ring" or "elevation clusters"
  std::size_t scans = 0;               ///< scans read
  std::size_t returns = 0;             ///< returns within [min_range, max_range] used
};

/// Beams from the ring field when the scans carry it, else from clusters of the returns'
/// elevations (gaps over kClusterGapDeg); the azimuth step is the median, over every beam of
/// every scan, of the gaps between azimuth-sorted returns, so dropouts and sky (longer gaps)
/// do not move it while they stay under half the firings.
SensorEstimate estimate_sensor(const std::vector<Scan>& scans, double min_range, double max_range);

/// The configured sensor with every `auto` replaced from the data, and what was found.
struct ResolvedSensor {
  SensorOptions sensor;          ///< no auto left; validate_config holds
  SensorEstimate found;          ///< from the scans
  std::string rows_source;       ///< "config" or "data (<rows_from>)"
  std::string columns_source;    ///< "config" or "data"
  std::string elevation_source;  ///< "config table", "config linear" or "data"
  /// Explicit values the data contradicts, each naming the value to use.
  std::vector<std::string> warnings;
};

/// Throws an input Error naming `what` when a value is auto and the scans cannot give it.
ResolvedSensor resolve_sensor(const SensorOptions& configured, const std::vector<Scan>& scans,
                              const std::string& what);

/// Scans a run reads first to find the sensor: enough returns per beam for a stable median
/// (a VLP-16 scan gives ~1800 per beam), few enough to cost well under a frame's time each.
constexpr std::size_t kSensorSampleScans = 3;

/// resolve_sensor over frames [first, first + kSensorSampleScans) of `source` (fewer when
/// the range ends before).
ResolvedSensor resolve_sensor(const SensorOptions& configured, const FrameSource& source,
                              std::size_t first, std::size_t end);

/// The describe() line and one "warning: " line per warning.
void report_sensor(const ResolvedSensor& resolved, std::ostream& out);

/// One line for the terminal: rows, columns, elevations and where each came from.
std::string describe(const ResolvedSensor& resolved);

}  // namespace lidar_slam
