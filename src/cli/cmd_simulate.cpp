#include <chrono>
#include <iomanip>
#include <iostream>

#include "commands.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/frame_range.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/simulation.h"

namespace lidar_slam::cli {
namespace {

/// The simulator renders from the scenario's start, so its range must begin at 0; 0 frames
/// (the old spelling of "the scenario's length") is refused with the spelling that says so.
int simulated_frames(const std::string& text) {
  if (text.empty()) return 0;
  if (text == "0") {
    throw_usage_error(
        "--frames 0 selects no frame (it no longer means the scenario's length): leave "
        "--frames out for the whole scenario, or give N or 0:N");
  }
  const FrameRange range = parse_frame_range(text);
  if (range.first != 0) {
    throw_usage_error("--frames '" + text +
                      "': simulate renders from the scenario's start; give 0:B or B");
  }
  if (range.end > 10000000) {  // also the open range "0:": the scenario's own length
    if (text.back() == ':') return 0;
    throw_usage_error("--frames '" + text + "' is more than 10000000 frames");
  }
  return static_cast<int>(range.end);
}

}  // namespace

Action add_simulate_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "simulate", "render a synthetic LiDAR sequence with ground truth, labels and RTK-GPS");
  struct Args {
    std::string scenario, out, format = "bin";
    std::string frames;  ///< --frames, empty: the scenario's length
    int seed = -1;
    bool force = false;
    bool no_traffic = false;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("--scenario", args->scenario, "scenario YAML (data_samples/scenarios/)")
      ->required();
  sub->add_option("--out", args->out, "output folder (created)")->required();
  sub->add_flag("--force", args->force, "replace an earlier simulator output in --out");
  sub->add_flag(
      "--no-traffic", args->no_traffic,
      "leave out every road user that is not parked (sets the scenario's traffic: false)");
  sub->add_option("--frames", args->frames,
                  "render frames 0:N (or N; default: the scenario's length)");
  sub->add_option("--format", args->format, "frame files: bin (KITTI) or pcd")
      ->check(CLI::IsMember({"bin", "pcd"}));
  sub->add_option("--seed", args->seed, "noise seed (default: the scenario's)")
      ->check(CLI::Range(0, 2147483647));
  return [args] {
    const auto begin = std::chrono::steady_clock::now();
    const int frames = simulated_frames(args->frames);
    sim::Scenario scenario = sim::load_scenario(args->scenario);
    if (args->no_traffic) scenario.traffic = false;
    sim::SimulateOptions options;
    options.out_dir = args->out;
    options.frames = frames;
    options.format = args->format;
    options.seed = args->seed;
    options.force = args->force;
    const sim::SimulateSummary s = sim::simulate_sequence(scenario, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    std::cout << "simulated " << s.frames << " frames of '" << scenario.name << "' (seed " << s.seed
              << ") into " << args->out << "\n"
              << std::fixed << std::setprecision(2) << "  path " << s.path_length << " m over "
              << s.duration << " s, " << s.points / std::max(s.frames, 1) << " points per frame, "
              << s.gps_fixes << " GPS epochs\n"
              << "  " << s.road_users << " road users (" << s.road_users - s.parked << " moving, "
              << s.parked << " parked)" << (scenario.traffic ? "" : ", traffic off") << "\n"
              << "  " << seconds << " s wall, " << s.frames / std::max(seconds, 1e-9)
              << " frames/s\n";
    return 0;
  };
}

}  // namespace lidar_slam::cli
