#pragma once
// The paper's drift table (DISTANCE, DRIFT, PERCENTAGE) with the extra columns that make it
// comparable across runs: horizontal/vertical drift, ATE, rate, frames.
#include <cstddef>
#include <string>
#include <vector>

#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {

struct DriftRow {
  std::string method;
  double distance_m = 0.0;
  double drift_m = 0.0;
  double drift_pct = 0.0;
  double horizontal_m = 0.0;
  double vertical_m = 0.0;
  double ate_rmse_m = 0.0;
  double hz = -1.0;         ///< wall-clock frames per second; < 0 when unknown
  std::size_t frames = 0;   ///< trajectory frames
  std::size_t matched = 0;  ///< frames scored
};

DriftRow make_drift_row(const std::string& method, const EvalResult& result, double hz);

/// with_hz = false leaves out the one wall-clock column, for files that must be byte-identical
/// between runs.
std::string drift_table_markdown(const std::vector<DriftRow>& rows, bool with_hz);
std::string drift_table_csv(const std::vector<DriftRow>& rows, bool with_hz);
std::string drift_table_json(const std::vector<DriftRow>& rows, bool with_hz);

}  // namespace lidar_slam
