#include "lidar_slam/sim/sensor_model.h"

#include "lidar_slam/common/error.h"

namespace lidar_slam::sim {
namespace {

std::vector<double> evenly_spaced(double bottom, double top, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(bottom + (top - bottom) * i / (count - 1));
  return out;
}

// HDL-64E: the lower block (32 lasers, 1/2 deg apart) below the upper block (32 lasers,
// 1/3 deg apart), lowest first.
std::vector<double> hdl64e_table() {
  std::vector<double> out = evenly_spaced(-24.33, -8.83, 32);
  for (double e : evenly_spaced(-8.33, 2.0, 32)) out.push_back(e);
  return out;
}

}  // namespace

const std::vector<std::string>& sensor_model_names() {
  static const std::vector<std::string> names{"vlp16", "hdl32e", "hdl64e"};
  return names;
}

SensorModel make_sensor_model(const std::string& model, int columns, double rate_hz) {
  SensorModel m;
  if (model == "vlp16") {
    m.name = "VLP-16";
    m.elevations_deg = evenly_spaced(-15.0, 15.0, 16);
    m.ground_scan_index = 7;
  } else if (model == "hdl32e") {
    m.name = "HDL-32E";
    m.elevations_deg = evenly_spaced(-30.67, 10.67, 32);
    m.ground_scan_index = 20;
  } else if (model == "hdl64e") {
    m.name = "HDL-64E";
    m.elevations_deg = hdl64e_table();
    m.ground_scan_index = 50;
    m.evenly_spaced = false;
  } else {
    throw_input_error("", -1, "unknown sensor model '" + model + "' (vlp16, hdl32e, hdl64e)");
  }
  m.columns = 1800;
  if (columns > 0) m.columns = columns;
  if (rate_hz > 0.0) m.scan_period = 1.0 / rate_hz;
  return m;
}

}  // namespace lidar_slam::sim
