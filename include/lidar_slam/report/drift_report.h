#pragma once
// The human-readable outputs of `eval` and `compare`: the top-view and error-over-distance
// plots and report.md. Text in, text out; writing files is the caller's business.
#include <string>
#include <utility>
#include <vector>

#include "lidar_slam/eval/drift_table.h"
#include "lidar_slam/eval/evaluate.h"
#include "lidar_slam/eval/regression_gate.h"

namespace lidar_slam {

struct NamedResult {
  NamedResult(std::string method_name, const EvalResult* eval, std::string note = {})
      : method(std::move(method_name)), result(eval), run_note(std::move(note)) {}
  std::string method;
  const EvalResult* result = nullptr;
  /// A line the report prints under the error-over-distance plot (empty: none), e.g. the
  /// share of points the run dropped as moving.
  std::string run_note;
};

/// Top view (x east / y north of the reference frame, metres) of the reference, taken from the
/// first result, and every aligned trajectory, with start and end marked.
std::string trajectories_svg(const std::vector<NamedResult>& results, const std::string& title);
/// 3-D position error of every method against the reference path length.
std::string error_over_distance_svg(const std::vector<NamedResult>& results,
                                    const std::string& title);

/// Top view of one trajectory, each segment coloured by the 3-D position error at its end
/// (evo's colour-mapped view), over the reference in grey, with a colour bar.
std::string error_along_path_svg(const NamedResult& result, const std::string& title);
/// Three stacked panels: the x, y and z error (estimate - reference, signed) of every method
/// over the reference path length.
std::string axis_error_svg(const std::vector<NamedResult>& results, const std::string& title);

/// What the report says about how it was made.
struct ReportContext {
  std::string title;
  std::string command_line;
  std::vector<std::pair<std::string, std::string>> settings;  ///< shown in order
  std::vector<std::pair<std::string, std::string>> files;     ///< name -> what it holds
};

/// report.md of one evaluation (`eval`).
std::string eval_report_markdown(const NamedResult& result, const GateResult& gate,
                                 const ReportContext& context);
/// report.md of a comparison: the table without the wall-clock column (so the report is
/// byte-identical between runs), the plots, and the per-method details.
std::string compare_report_markdown(const std::vector<NamedResult>& results,
                                    const std::vector<DriftRow>& rows, const GateResult& gate,
                                    const ReportContext& context);

}  // namespace lidar_slam
