#include <chrono>
#include <iomanip>
#include <iostream>

#include "commands.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/simulation.h"

namespace lidar_slam::cli {

Action add_simulate_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "simulate", "render a synthetic LiDAR sequence with ground truth, labels and RTK-GPS");
  struct Args {
    std::string scenario, out, format = "bin";
    int frames = 0;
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
  sub->add_option("--frames", args->frames, "cut the sequence to N frames (0 = scenario's)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--format", args->format, "frame files: bin (KITTI) or pcd")
      ->check(CLI::IsMember({"bin", "pcd"}));
  sub->add_option("--seed", args->seed, "noise seed (default: the scenario's)")
      ->check(CLI::Range(0, 2147483647));
  return [args] {
    const auto begin = std::chrono::steady_clock::now();
    sim::Scenario scenario = sim::load_scenario(args->scenario);
    if (args->no_traffic) scenario.traffic = false;
    sim::SimulateOptions options;
    options.out_dir = args->out;
    options.frames = args->frames;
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
