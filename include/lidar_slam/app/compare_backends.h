#pragma once
// `lidar_slam compare --backends lego_loam,lidar_slam`: the ablation of ground method x back
// end. Each back end is one ordinary compare (the config under that back-end preset, every
// method, the same reference and evaluation) into OUT/<backend>/, with its own table, plots
// and report; OUT/ gets the table of every (back end, method) and refined/lego per back end.
#include <string>
#include <utility>
#include <vector>

#include "lidar_slam/app/compare_job.h"

namespace lidar_slam {

struct BackendRatio {
  std::string backend;
  double refined_over_lego = 0.0;  ///< drift % of refined over drift % of lego
};

struct BackendCompareOutcome {
  std::vector<std::pair<std::string, CompareOutcome>> backends;  ///< in the order asked
  std::vector<DriftRow> rows;        ///< one per (back end, method), labelled "<backend>/<method>"
  std::vector<BackendRatio> ratios;  ///< back ends that ran both lego and refined
  bool passed = true;                ///< every back end's gate passed
  std::string summary;
  /// "<backend>/<method>" whose run a SIGINT/SIGTERM cut short, empty when all finished; then
  /// the back ends after it did not run and OUT/ got no table or report.
  std::string interrupted;
};

/// Several back ends: the layout above. One back end: the plain compare layout (OUT/<method>/)
/// under that preset. A baseline holds one back end's figures, so it needs a single one.
BackendCompareOutcome run_compare_backends(const Config& config, const CompareRequest& request,
                                           const std::vector<std::string>& backends);

/// refined/lego per back end, for the back ends with both and a lego drift above zero.
std::vector<BackendRatio> refined_over_lego(
    const std::vector<std::pair<std::string, CompareOutcome>>& backends);

/// The ratio table in markdown ("| BACK END | REFINED / LEGO |"); empty without ratios.
std::string ratio_table_markdown(const std::vector<BackendRatio>& ratios);

}  // namespace lidar_slam
