#pragma once
// `lidar_slam eval`: score one trajectory file against a GPS log or ground-truth poses and
// write the results folder. Also the pieces `compare` shares: reference loading (lever arm,
// mount, KITTI IMU-to-LiDAR calib) and the per-result files.
#include <optional>
#include <string>

#include "lidar_slam/config/config.h"
#include "lidar_slam/eval/clock_offset.h"
#include "lidar_slam/eval/evaluate.h"
#include "lidar_slam/eval/regression_gate.h"
#include "lidar_slam/report/drift_report.h"

namespace lidar_slam {

struct ReferenceRequest {
  std::string gps;        ///< GPS log: OXTS folder (or drive folder), NMEA or CSV file
  std::string gps_topic;  ///< bag topic of the NavSatFix messages; empty: the only one
  std::string gt_poses;   ///< or ground-truth poses (TUM, or KITTI with gt_times)
  std::string gt_times;
  /// Extra folders searched for calib_imu_to_velo.txt (the sequence folder); the log's own
  /// drive folder is always searched first.
  std::vector<std::string> calib_search;
};

/// Reads the reference and places it at the vehicle: OXTS poses are the IMU's, moved by the
/// KITTI IMU-to-LiDAR calib (when found) and sensor.mount, else by sensor.gps_antenna;
/// position-only logs keep the antenna point and the lever arm goes into the settings.
/// config.eval.reference picks ins or gps for OXTS.
Reference load_reference(const Config& config, const ReferenceRequest& request,
                         EvalSettings& settings);

/// Command-line values that replace the config's eval section when set.
struct EvalOverrides {
  std::optional<std::string> reference, align, start_attitude;
  std::optional<double> first_metres, clock_offset_s, max_gap_s, rpe_delta_m;
};
/// Applies and validates (usage Error on a bad value).
void apply_eval_overrides(Config& config, const EvalOverrides& overrides);

/// The evaluation settings a config describes.
EvalSettings eval_settings(const Config& config);

struct EvalRequest {
  std::string trajectory;  ///< TUM or KITTI poses
  std::string times;       ///< frame times for a KITTI pose file
  ReferenceRequest reference;
  std::string out_dir;                ///< results folder; empty writes nothing
  bool force = false;                 ///< replace an earlier eval's non-empty out_dir
  std::string method = "trajectory";  ///< label in tables and the gate
  std::string sequence;               ///< baseline section
  std::string baseline;               ///< baseline file, empty for none
  std::optional<double> max_drift_pct;
  bool estimate_clock_offset = false;
  ClockOffsetSearch clock_search;
  std::string config_file;       ///< for the report
  std::string command_line;      ///< for the report
  std::string export_reference;  ///< TUM file for the reference as associated; empty: none
};

struct EvalOutcome {
  EvalResult result;
  GateResult gate;
  std::optional<ClockOffsetEstimate> clock;
  std::string summary;  ///< a few lines for the terminal
  std::string json;     ///< result.json's text (also when no --out was given), for --json
};

EvalOutcome run_eval(const Config& config, const EvalRequest& request);

/// result.json (with the gate and any extra fields), errors.csv, trajectories.svg,
/// error_along_path.svg, axis_error.svg,
/// error_over_distance.svg into `dir` (created when missing).
/// result.json's text: the metrics, the method's name and the gate when it ran.
std::string result_json_text(const NamedResult& result, const GateResult& gate);

void write_result_files(const std::string& dir, const NamedResult& result, const GateResult& gate,
                        const std::string& title);

/// The terminal lines of one result.
std::string summarize(const std::string& method, const EvalResult& result);
/// "ok: ..." / "REGRESSION: ..." lines, empty when the gate is off.
std::string summarize_gate(const GateResult& gate);

}  // namespace lidar_slam
