#pragma once
// The machine-readable forms of an evaluation: result.json and the per-frame errors.csv.
#include <nlohmann/json.hpp>
#include <string>

#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {

/// distance_m, final_drift_m, drift_pct, horizontal_drift_m, vertical_drift_m, ate_rmse_m,
/// alignment, reference {kind, file, frames matched / unmatched with reasons}, ...
nlohmann::ordered_json result_to_json(const EvalResult& result);
/// One row per matched frame: frame, stamp, distance, error components, reference accuracy.
std::string errors_csv(const EvalResult& result);

}  // namespace lidar_slam
