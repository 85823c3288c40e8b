#pragma once
// `lidar_slam compare`: run the pipeline once per ground extractor with the same config,
// score every run against the same reference with the same alignment, and write the drift
// table, the plots and report.md.
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lidar_slam/app/eval_job.h"
#include "lidar_slam/app/run_job.h"
#include "lidar_slam/eval/drift_table.h"

namespace lidar_slam {

struct CompareRequest {
  std::string input;  ///< sequence folder
  std::string times_file;
  std::string topic;                       ///< bag topic of the frames (RunRequest::topic)
  FrameStamp stamp = FrameStamp::kHeader;  ///< a bag frame's time (RunRequest::stamp)
  ReferenceRequest reference;
  std::vector<std::string> methods{"lego", "refined", "gpf"};
  std::string out_dir;  ///< OUT/<method>/ per run, tables and plots in OUT/
  std::size_t first_frame = 0;
  std::size_t end_frame = std::numeric_limits<std::size_t>::max();
  std::size_t stride = 1;  ///< every N-th frame of the input (RunRequest::stride)
  std::optional<double> max_drift_pct;
  std::string baseline;
  std::string sequence;  ///< baseline section; default: the input folder's name
  bool force = false;
  bool quiet = false;
  /// Methods run at once, on threads (1 = one after the other); the files are the same bytes.
  std::size_t jobs = 1;
  std::string config_file;
  std::string command_line;
  /// TUM file for the reference as associated with the first method's frames; empty: none.
  std::string export_reference;
};

struct MethodRun {
  std::string method;
  double hz = 0.0;
  std::size_t frames = 0;
  std::string status = "ok";  ///< the run's health (RunSummary::status)
  std::string moving_note;    ///< RunSummary::moving_note
  EvalResult result;
};

struct CompareOutcome {
  std::vector<MethodRun> runs;
  std::vector<DriftRow> rows;
  GateResult gate;
  std::string sequence;
  std::string summary;
  /// The method whose run a SIGINT/SIGTERM cut short, empty when the compare finished; then
  /// runs holds only the methods before it and no table or report was written.
  std::string interrupted_method;
};

CompareOutcome run_compare(const Config& config, const CompareRequest& request);

/// "demo" for /runs/demo/ : the name a baseline section is looked up by.
std::string sequence_name(const std::string& input);

}  // namespace lidar_slam
