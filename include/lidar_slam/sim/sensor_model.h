#pragma once
// Beam layouts of the simulated spinning LiDARs.
#include <string>
#include <vector>

namespace lidar_slam::sim {

struct SensorModel {
  std::string name;                    ///< display name, e.g. "VLP-16"
  std::vector<double> elevations_deg;  ///< per beam, lowest first (row 0 = lowest)
  int columns = 1800;                  ///< firings per revolution
  double scan_period = 0.1;            ///< seconds per revolution
  /// LeGO-LOAM's groundScanInd for this sensor (reference section 1).
  int ground_scan_index = 7;
  /// True when the beams are evenly spaced, so a config can give bottom + resolution.
  bool evenly_spaced = true;

  int rows() const { return static_cast<int>(elevations_deg.size()); }
};

/// vlp16 | hdl32e | hdl64e. `columns` > 0 overrides the model's firings per revolution,
/// `rate_hz` > 0 its 10 revolutions a second. Throws an input Error for an unknown name.
SensorModel make_sensor_model(const std::string& model, int columns = 0, double rate_hz = 0.0);

/// The names make_sensor_model accepts.
const std::vector<std::string>& sensor_model_names();

}  // namespace lidar_slam::sim
