#include <iostream>
#include <memory>

#include "command_line.h"
#include "commands.h"
#include "config_arg.h"
#include "lidar_slam/app/eval_job.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/config/eval_options.h"

namespace lidar_slam::cli {
namespace {

struct EvalArgs {
  std::string config;
  // Each starts at the built-in eval option, so that --help shows the real default; a
  // config's eval section replaces it unless the option is given.
  std::string reference = EvalOptions{}.reference, align = EvalOptions{}.align;
  double first_metres = EvalOptions{}.first_metres;    ///< m
  double clock_offset = EvalOptions{}.clock_offset_s;  ///< s
  double max_gap = EvalOptions{}.max_gap_s;            ///< s
  double rpe_delta = EvalOptions{}.rpe_delta_m;        ///< m
  double max_drift_pct = 0.0;
  CLI::Option* options[6] = {};  // reference, align, first-metres, clock-offset, max-gap, rpe
  CLI::Option* max_drift = nullptr;
  std::string attitude;
  CLI::Option* start_attitude = nullptr;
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
  a->options[0] = sub->add_option("--reference", a->reference, "OXTS: ins (velocities) | gps")
                      ->check(CLI::IsMember({"ins", "gps"}));
  a->options[1] =
      sub->add_option(
             "--align", a->align,
             "auto | origin | start-attitude | first-metres | se3 | sim3 | none (as given)")
          ->check(CLI::IsMember(
              {"auto", "origin", "start-attitude", "first-metres", "se3", "sim3", "none"}));
  a->options[2] = sub->add_option(
      "--first-metres", a->first_metres,
      "path length fitted by first-metres alignment (m; default: the config's eval.first_metres)");
  a->start_attitude = sub->add_option(
      "--start-attitude", a->attitude,
      "roll,pitch[,yaw] of the vehicle at the start (deg), for a position-only reference");
  a->options[3] =
      sub->add_option("--clock-offset", a->clock_offset,
                      "added to trajectory times (s; default: the config's eval.clock_offset_s)");
  a->options[4] = sub->add_option(
      "--max-gap", a->max_gap,
      "reject frames between fixes farther apart (s; default: the config's eval.max_gap_s)");
  a->options[5] = sub->add_option("--rpe-delta", a->rpe_delta,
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
    EvalOverrides o;
    if (*a->options[0]) o.reference = a->reference;
    if (*a->options[1]) o.align = a->align;
    if (*a->options[2]) o.first_metres = a->first_metres;
    if (*a->start_attitude) o.start_attitude = a->attitude;
    if (*a->options[3]) o.clock_offset_s = a->clock_offset;
    if (*a->options[4]) o.max_gap_s = a->max_gap;
    if (*a->options[5]) o.rpe_delta_m = a->rpe_delta;
    apply_eval_overrides(config, o);
    if (*a->max_drift) req.max_drift_pct = a->max_drift_pct;
    req.config_file = a->config;
    req.command_line = recorded_command();
    const EvalOutcome outcome = run_eval(config, req);
    std::cout << (a->json ? outcome.json : outcome.summary);
    return outcome.gate.passed() ? exit_code::kOk : exit_code::kRegression;
  };
}

}  // namespace lidar_slam::cli
