#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "command_line.h"
#include "commands.h"
#include "config_arg.h"
#include "json_output.h"
#include "lidar_slam/app/run_job.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/frame_range.h"
#include "recording_args.h"

namespace lidar_slam::cli {
namespace {

struct RunArgs {
  std::string config;
  std::string frames;
  bool strict = false;  ///< exit 4 on a degraded or lost run
  bool json = false;    ///< print run.json on stdout instead of the summary line
  RunRequest request;
};

}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "run SLAM over a sequence and write a results folder");
  sub->add_option("--config", args->config,
                  "YAML config (see configs/; - reads standard input; default: INPUT/config.yaml)")
      ->check(config_file_check());
  sub->add_option("--input", args->request.input,
                  "sequence folder or recording (.pcap, .db3, .mcap)")
      ->required();
  sub->add_option("--ground", args->request.ground_method, "ground method: lego | refined | gpf")
      ->check(CLI::IsMember({"lego", "refined", "gpf"}));
  sub->add_option("--out", args->request.out_dir, "results folder (created)")->default_val("run");
  sub->add_option("--frames", args->frames, "frames A:B (A to B-1), A:, :B or N (= 0:N)");
  sub->add_option("--times", args->request.times_file, "explicit frame times file");
  add_recording_options(sub, args->request.topic, args->request.stamp);
  sub->add_option("--stride", args->request.stride, "use every N-th frame (10 Hz at 5: 2 Hz)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--force", args->request.force, "replace an earlier run's results folder");
  sub->add_flag("--save-map", args->request.save_map, "also write map.pcd (voxel filtered)");
  sub->add_flag("--quiet", args->request.quiet, "no progress bar");
  sub->add_option("--jobs", args->request.jobs,
                  "threads: frames read and front-ended while the back end works (same results)")
      ->check(CLI::PositiveNumber)
      ->default_val(1);
  sub->add_flag("--strict", args->strict,
                "exit 4 when the run is degraded or lost (run.json status)");
  sub->add_flag("--json", args->json, "print run.json on stdout instead of the summary line");
  return [args, &app] {
    RunRequest request = args->request;
    if (!args->frames.empty()) {
      const FrameRange range = parse_frame_range(args->frames);
      request.first_frame = range.first;
      request.end_frame = range.end;
    }
    request.command_line = recorded_command();
    (void)app;
    const Config config = load_config_arg(config_path(args->config, request.input));
    const RunSummary s = run_slam(config, request);
    char line[256];
    std::snprintf(line, sizeof line,
                  "lidar_slam run: %zu frames in %.1f s (%.1f frames/s), path %.2f m, "
                  "%zu degenerate, %zu skipped, status %s, ground %s%s -> %s",
                  s.frames, s.seconds, s.hz, s.path_length_m, s.degenerate_frames, s.skipped_frames,
                  s.status.c_str(), s.ground_method.c_str(),
                  s.complete ? "" : " (INTERRUPTED, partial results)", s.out_dir.c_str());
    // The result on stdout; a cut run's line is a diagnostic (its figures are partial).
    if (!s.complete) {
      std::cerr << line << "\n";
      return exit_code::kInterrupted;
    }
    if (args->json) {
      print_json_file((std::filesystem::path(s.out_dir) / "run.json").string());
    } else {
      std::cout << line << "\n";
    }
    return args->strict && s.status != "ok" ? exit_code::kDegraded : exit_code::kOk;
  };
}

}  // namespace lidar_slam::cli
