#include <iostream>
#include <memory>

#include "command_line.h"
#include "commands.h"
#include "config_arg.h"
#include "eval_option_args.h"
#include "lidar_slam/app/eval_job.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/config/eval_options.h"

namespace lidar_slam::cli {
namespace {

struct EvalArgs {
  std::string config;
  EvalOptionArgs scoring;                        ///< the options compare shares
  double rpe_delta = EvalOptions{}.rpe_delta_m;  ///< m (the built-in default, shown by --help)
  CLI::Option* rpe_delta_option = nullptr;
  double max_drift_pct = 0.0;
  CLI::Option* max_drift = nullptr;
  bool json = false;  ///< print result.json on stdout instead of the summary
  EvalRequest request;
};

}  // namespace

Action add_eval_command(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  EvalRequest& r = a->request;
  CLI::App* sub =
      app.add_subcommand("eval", "score a trajectory against a GPS log or ground-truth poses");
  sub->add_option("--config", a->config,
                  "config YAML (eval section, lever arm, mount; - reads standard input)")
      ->check(config_file_check());
  sub->add_option("--trajectory", r.trajectory, "trajectory: TUM or KITTI poses")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--times", r.times, "frame times for a KITTI pose file")
      ->check(CLI::ExistingFile);
  auto* gps = sub->add_option("--gps", r.reference.gps,
                              "GPS log: KITTI OXTS folder (or drive), NMEA or CSV file");
  sub->add_option("--gps-topic", r.reference.gps_topic,
                  "bag topic of the NavSatFix messages (default: the bag's only one)");
  auto* gt = sub->add_option("--gt-poses", r.reference.gt_poses, "ground-truth poses (TUM/KITTI)");
  gps->excludes(gt);
  sub->add_option("--gt-times", r.reference.gt_times, "times for a KITTI ground-truth file");
  a->scoring.add_to(*sub);
  a->rpe_delta_option =
      sub->add_option("--rpe-delta", a->rpe_delta,
                      "RPE segment length (m; default: the config's eval.rpe_delta_m)");
  sub->add_flag("--estimate-clock-offset", r.estimate_clock_offset,
                "search the clock offset minimising the ATE, around --clock-offset");
  sub->add_option("--clock-search-range", r.clock_search.range_s,
                  "half-width of that search (s, default 1)");
  a->max_drift = sub->add_option("--max-drift-pct", a->max_drift_pct,
                                 "gate: a drift above this % is a regression (exit 3)")
                     ->default_str("");  // no gate unless given
  sub->add_option("--baseline", r.baseline, "gate: baseline YAML of expected drift %")
      ->check(CLI::ExistingFile);
  sub->add_option("--method", r.method, "name of the trajectory in tables and the baseline");
  sub->add_option("--sequence", r.sequence, "baseline section (when it holds several)");
  sub->add_option("--out", r.out_dir, "results folder");
  sub->add_flag("--force", r.force, "replace an earlier eval's results folder");
  sub->add_flag("--json", a->json, "print result.json on stdout instead of the summary");
  return [a] {
    EvalRequest& req = a->request;
    if (req.reference.gps.empty() && req.reference.gt_poses.empty()) {
      throw_usage_error("eval needs a reference: --gps LOG or --gt-poses FILE");
    }
    Config config = a->config.empty() ? Config{} : load_config_arg(a->config);
    EvalOverrides o = a->scoring.given();
    if (*a->rpe_delta_option) o.rpe_delta_m = a->rpe_delta;
    apply_eval_overrides(config, o);
    if (*a->max_drift) req.max_drift_pct = a->max_drift_pct;
    req.config_file = a->config;
    req.export_reference = a->scoring.export_reference;
    req.command_line = recorded_command();
    const EvalOutcome outcome = run_eval(config, req);
    std::cout << (a->json ? outcome.json : outcome.summary);
    return outcome.gate.passed() ? exit_code::kOk : exit_code::kRegression;
  };
}

}  // namespace lidar_slam::cli
