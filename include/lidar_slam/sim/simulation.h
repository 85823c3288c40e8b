#pragma once
// A scenario turned into everything needed to render it: sensor model, route, world and
// ego motion, plus the sequence writer behind `lidar_slam simulate`.
#include <memory>
#include <string>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/sim/ego_motion.h"
#include "lidar_slam/sim/lidar_simulator.h"
#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/sensor_model.h"
#include "lidar_slam/sim/world.h"

namespace lidar_slam::sim {

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const Scenario& scenario() const { return scenario_; }
  const SensorModel& sensor() const { return sensor_; }
  const Path& path() const { return *path_; }
  const World& world() const { return *world_; }
  const EgoMotion& motion() const { return *motion_; }
  const Eigen::Isometry3d& mount() const { return mount_; }

  /// Frames that fit on the path (the last one at or before its end).
  int max_frames() const;
  /// requested > 0: min(requested, max_frames()); else the scenario's count (0 = all).
  int frame_count(int requested) const;
  /// Sequence time of frame k (seconds after the first waypoint).
  double frame_time(int k) const { return k * sensor_.scan_period; }
  /// Ground truth T_world_vehicle of the first `frames` frames, epoch stamps.
  Trajectory ground_truth(int frames) const;
  /// Frame k, noise drawn from its own stream of `seed`.
  LidarFrame frame(int k, std::uint64_t seed) const;
  /// The GPS log covering the first `frames` frames.
  std::vector<GpsFix> gps(int frames, std::uint64_t seed) const;
  /// True antenna position (world ENU) at sequence time t.
  Eigen::Vector3d antenna_at(double t) const;
  /// A lidar_slam config describing this sensor, so `run` reads the sequence correctly.
  Config run_config() const;

 private:
  Scenario scenario_;
  SensorModel sensor_;
  Eigen::Isometry3d mount_;
  double epoch0_;
  std::unique_ptr<Path> path_;
  std::unique_ptr<World> world_;
  std::unique_ptr<EgoMotion> motion_;
  std::unique_ptr<LidarSimulator> lidar_;
};

struct SimulateOptions {
  std::string out_dir;
  int frames = 0;              ///< > 0 cuts the sequence; 0 = the scenario's count
  std::string format = "bin";  ///< bin | pcd
  int seed = -1;               ///< >= 0 overrides the scenario's seed
  bool force = false;          ///< replace an earlier simulator output in a non-empty out_dir
};

struct SimulateSummary {
  int frames = 0;
  std::size_t points = 0;  ///< over all frames
  std::size_t gps_fixes = 0;
  double path_length = 0.0;  ///< metres of the route covered by the frames (horizontal)
  double duration = 0.0;     ///< seconds from the first to the last frame
  int seed = 0;
  std::size_t road_users = 0;  ///< in the scene (without traffic: the parked ones)
  std::size_t parked = 0;      ///< of those, parked
};

/// Renders the sequence into out_dir (layout in docs/SIMULATOR.md). Everything is written
/// into a sibling folder and swapped in at the end (StagedFolder), so a folder named out_dir
/// is always complete. A non-empty out_dir is replaced only with force and only if it holds
/// a previous simulator output (scenario.yaml); anything else is a usage error.
SimulateSummary simulate_sequence(const Scenario& scenario, const SimulateOptions& options);

}  // namespace lidar_slam::sim
