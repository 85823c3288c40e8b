// simulate_sequence: renders a scenario into the folder layout of docs/SIMULATOR.md.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_writer.h"
#include "lidar_slam/io/labels.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "lidar_slam/io/trajectory_io.h"
#include "lidar_slam/sim/simulation.h"

namespace lidar_slam::sim {
namespace {

namespace fs = std::filesystem;

std::string frame_name(int k, const char* extension) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d%s", k, extension);
  return name;
}

}  // namespace

SimulateSummary simulate_sequence(const Scenario& input, const SimulateOptions& options) {
  if (options.format != "bin" && options.format != "pcd") {
    throw_usage_error("--format must be bin or pcd, not '" + options.format + "'");
  }
  if (options.out_dir.empty()) throw_usage_error("--out is required");
  Scenario scenario = input;
  if (options.seed >= 0) scenario.seed = options.seed;
  const Simulation sim(scenario);
  const int frames = sim.frame_count(options.frames);
  const auto seed = static_cast<std::uint64_t>(scenario.seed);

  // Written beside --out and swapped in when whole: a failure anywhere below (a full disk,
  // say) leaves the previous output, if any, as it was, and no partial folder.
  StagedFolder staged(options.out_dir, options.force, "scenario.yaml", UnfinishedFolder::kDiscard);
  const fs::path partial(staged.dir());
  std::error_code ec;
  fs::create_directories(partial / "frames", ec);
  if (!ec) fs::create_directories(partial / "labels", ec);
  if (ec) throw_input_error(partial.string(), -1, "cannot create folder: " + ec.message());

  SimulateSummary summary;
  summary.frames = frames;
  summary.seed = scenario.seed;
  summary.road_users = sim.world().road_users.size();
  for (const RoadUser& u : sim.world().road_users) summary.parked += u.parked() ? 1 : 0;
  const char* extension = options.format == "pcd" ? ".pcd" : ".bin";
  for (int k = 0; k < frames; ++k) {
    const LidarFrame frame = sim.frame(k, seed);
    const std::string points_path = (partial / "frames" / frame_name(k, extension)).string();
    if (options.format == "pcd") {
      write_pcd(points_path, frame.points);
    } else {
      write_kitti_bin(points_path, frame.points);
    }
    write_labels((partial / "labels" / frame_name(k, ".label")).string(), frame.labels);
    summary.points += frame.points.size();
  }

  const Trajectory truth = sim.ground_truth(frames);
  write_times((partial / "times.txt").string(), truth);
  write_tum((partial / "poses.tum").string(), truth);
  write_kitti_poses((partial / "poses.kitti").string(), truth);
  const std::vector<GpsFix> fixes = sim.gps(frames, seed);
  write_nmea((partial / "gps.nmea").string(), fixes);
  write_gps_csv((partial / "gps.csv").string(), fixes);
  summary.gps_fixes = fixes.size();
  write_text_atomically((partial / "config.yaml").string(), dump_config(sim.run_config()));
  scenario.frames = frames;
  // scenario.yaml last: its presence marks a finished sequence.
  write_text_atomically((partial / "scenario.yaml").string(), dump_scenario(scenario));

  staged.commit();

  summary.duration = sim.frame_time(frames - 1);
  summary.path_length = sim.path().distance_at(summary.duration);
  return summary;
}

}  // namespace lidar_slam::sim
