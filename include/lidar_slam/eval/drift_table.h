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
  double drift_sigma_m = -1.0;    ///< 1-sigma of drift_m; < 0 when not stated
  double drift_sigma_pct = -1.0;  ///< the same in percentage points
  double horizontal_m = 0.0;
  double horizontal_sigma_m = -1.0;  ///< 1-sigma of horizontal_m; < 0 when not stated
  double vertical_m = 0.0;
  double vertical_sigma_m = -1.0;  ///< 1-sigma of vertical_m; < 0 when not stated
  double ate_rmse_m = 0.0;
  double hz = -1.0;         ///< wall-clock frames per second; < 0 when unknown
  std::size_t frames = 0;   ///< trajectory frames
  std::size_t matched = 0;  ///< frames scored
};

/// "0.456 ± 0.050" (1-sigma), or "0.456" when sigma <= 0 (unknown, or an exact reference).
std::string with_uncertainty(double value, double sigma, int digits);

/// The start attitude in one line: "roll 8.12 ± 0.03, pitch ..., yaw ... deg (estimated ...)".
std::string start_attitude_text(const StartAttitude& attitude);

DriftRow make_drift_row(const std::string& method, const EvalResult& result, double hz);

/// with_hz = false leaves out the one wall-clock column, for files that must be byte-identical
/// between runs.
std::string drift_table_markdown(const std::vector<DriftRow>& rows, bool with_hz);
std::string drift_table_csv(const std::vector<DriftRow>& rows, bool with_hz);
std::string drift_table_json(const std::vector<DriftRow>& rows, bool with_hz);

}  // namespace lidar_slam
