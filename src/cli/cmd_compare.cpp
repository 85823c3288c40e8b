#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "command_line.h"
#include "commands.h"
#include "config_arg.h"
#include "eval_option_args.h"
#include "json_output.h"
#include "lidar_slam/app/compare_backends.h"
#include "lidar_slam/app/compare_job.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/frame_range.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/config/eval_options.h"
#include "recording_args.h"

namespace lidar_slam::cli {
namespace {

struct CompareArgs {
  std::string config, methods = "lego,refined,gpf", frames;
  std::string backends;    ///< --backends: empty runs the config's own back end
  EvalOptionArgs scoring;  ///< the options eval shares
  double max_drift_pct = 0.0;
  CLI::Option* max_drift = nullptr;
  bool strict = false;  ///< exit 4 when a run is degraded or lost
  bool json = false;    ///< print table.json on stdout instead of the summary
  CompareRequest request;
};

std::vector<std::string> split_methods(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

Action add_compare_command(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CompareRequest& r = a->request;
  CLI::App* sub = app.add_subcommand(
      "compare", "run every ground extractor on a sequence and tabulate their drift");
  sub->add_option(
         "--config", a->config,
         "config YAML shared by every run; - reads standard input; default: INPUT/config.yaml")
      ->check(config_file_check());
  sub->add_option("--input", r.input, "sequence folder or recording (.pcap, .db3, .mcap)")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("--times", r.times_file, "explicit frame times")->check(CLI::ExistingFile);
  add_recording_options(sub, r.topic, r.stamp);
  sub->add_option("--gps-topic", r.reference.gps_topic,
                  "bag topic of the NavSatFix messages (default: the bag's only one)");
  auto* gps =
      sub->add_option("--gps", r.reference.gps,
                      "GPS log: KITTI OXTS folder (or drive), NMEA or CSV file, Velodyne .pcap");
  auto* gt = sub->add_option("--gt-poses", r.reference.gt_poses, "ground-truth poses (TUM/KITTI)");
  gps->excludes(gt);
  sub->add_option("--methods", a->methods, "comma-separated: lego,refined,gpf");
  sub->add_option("--out", r.out_dir, "results folder (OUT/<method>/ per run)")->required();
  sub->add_option("--backends", a->backends,
                  "comma-separated back-end presets: lego_loam,lidar_slam (OUT/<backend>/<method>/ "
                  "when several)");
  sub->add_option("--frames", a->frames, "frames A:B (A to B-1), A:, :B or N (= 0:N)");
  sub->add_option("--stride", r.stride, "use every N-th frame (10 Hz at 5: 2 Hz)")
      ->check(CLI::PositiveNumber);
  a->scoring.add_to(*sub);
  a->max_drift = sub->add_option("--max-drift-pct", a->max_drift_pct,
                                 "gate: a drift above this % is a regression (exit 3)")
                     ->default_str("");  // no gate unless given
  sub->add_option("--baseline", r.baseline, "gate: baseline YAML of expected drift %")
      ->check(CLI::ExistingFile);
  sub->add_option("--sequence", r.sequence, "baseline section (default: the input's folder name)");
  sub->add_flag("--force", r.force, "replace an earlier compare's results folder");
  sub->add_flag("--quiet", r.quiet, "no progress bars");
  sub->add_option("--jobs", r.jobs,
                  "threads for the methods and, once fewer are left, their frames (same results)")
      ->check(CLI::PositiveNumber)
      ->default_val(1);
  sub->add_flag("--strict", a->strict, "exit 4 when a run is degraded or lost (run.json status)");
  sub->add_flag("--json", a->json, "print table.json on stdout instead of the summary");
  return [a] {
    CompareRequest& req = a->request;
    if (req.reference.gps.empty() && req.reference.gt_poses.empty()) {
      throw_usage_error("compare needs a reference: --gps LOG or --gt-poses FILE");
    }
    req.methods = split_methods(a->methods);
    if (!a->frames.empty()) {
      const FrameRange range = parse_frame_range(a->frames);
      req.first_frame = range.first;
      req.end_frame = range.end;
    }
    const std::string config_file = config_path(a->config, req.input);
    Config config = load_config_arg(config_file);
    apply_eval_overrides(config, a->scoring.given());
    if (*a->max_drift) req.max_drift_pct = a->max_drift_pct;
    req.config_file = config_file;
    req.export_reference = a->scoring.export_reference;
    req.command_line = recorded_command();
    if (!a->backends.empty()) {
      const BackendCompareOutcome outcome =
          run_compare_backends(config, req, split_methods(a->backends));
      if (!outcome.interrupted.empty()) {
        std::cerr << "lidar_slam: " << outcome.summary;
        return exit_code::kInterrupted;
      }
      std::cout << outcome.summary;
      return outcome.passed ? exit_code::kOk : exit_code::kRegression;
    }
    const CompareOutcome outcome = run_compare(config, req);
    if (!outcome.interrupted_method.empty()) {
      std::cerr << "lidar_slam: " << outcome.summary;
      return exit_code::kInterrupted;
    }
    if (a->json) {
      print_json_file((std::filesystem::path(req.out_dir) / "table.json").string());
    } else {
      std::cout << outcome.summary;
    }
    const bool degraded = std::any_of(outcome.runs.begin(), outcome.runs.end(),
                                      [](const MethodRun& m) { return m.status != "ok"; });
    // A degraded run's drift is not a measurement of the method, so this comes first.
    if (a->strict && degraded) return exit_code::kDegraded;
    return outcome.gate.passed() ? exit_code::kOk : exit_code::kRegression;
  };
}

}  // namespace lidar_slam::cli
