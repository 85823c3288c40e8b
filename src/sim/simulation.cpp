#include "lidar_slam/sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "lidar_slam/sim/gps_simulator.h"

namespace lidar_slam::sim {

// The GPS log draws from its own stream, apart from every frame's.
constexpr std::uint64_t kGpsStream = 0xF1E1D0ULL;

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario),
      sensor_(
          make_sensor_model(scenario.sensor.model, scenario.sensor.columns, scenario.sensor.rate)),
      mount_(extrinsic_transform(scenario.sensor.mount)),
      epoch0_(start_epoch(scenario)) {
  path_ = std::make_unique<Path>(scenario_.path);
  world_ = std::make_unique<World>(build_world(scenario_, *path_));
  motion_ = std::make_unique<EgoMotion>(*path_, world_->terrain, scenario_.vehicle);
  lidar_ = std::make_unique<LidarSimulator>(*world_, sensor_, scenario_.sensor);
}

int Simulation::max_frames() const {
  return static_cast<int>(std::floor(path_->duration() / sensor_.scan_period + 1e-9)) + 1;
}

int Simulation::frame_count(int requested) const {
  const int wanted = requested > 0 ? requested : scenario_.frames;
  return wanted > 0 ? std::min(wanted, max_frames()) : max_frames();
}

Trajectory Simulation::ground_truth(int frames) const {
  Trajectory out;
  for (int k = 0; k < frames; ++k) {
    out.push_back({epoch0_ + frame_time(k), motion_->vehicle_pose(frame_time(k))});
  }
  return out;
}

LidarFrame Simulation::frame(int k, std::uint64_t seed) const {
  Rng rng(mix_seed(seed, static_cast<std::uint64_t>(k)));
  const double t0 = frame_time(k);
  return lidar_->scan([&](double tau) { return motion_->vehicle_pose(t0 + tau) * mount_; }, t0,
                      rng);
}

Eigen::Vector3d Simulation::antenna_at(double t) const {
  const LeverArmOptions& arm = scenario_.sensor.lever_arm;
  return motion_->vehicle_pose(t) * Eigen::Vector3d(arm.x, arm.y, arm.z);
}

std::vector<GpsFix> Simulation::gps(int frames, std::uint64_t seed) const {
  Rng rng(mix_seed(seed, kGpsStream));
  return simulate_gps(
      scenario_.gps, [&](double t) { return antenna_at(t); }, frame_time(std::max(frames, 1) - 1),
      epoch0_, rng);
}

Config Simulation::run_config() const {
  Config c;
  const SensorSpec& s = scenario_.sensor;
  c.sensor.name = sensor_.name + " (simulated)";
  c.sensor.rows = sensor_.rows();
  c.sensor.columns = sensor_.columns;
  c.sensor.elevation_bottom_deg = sensor_.elevations_deg.front();
  c.sensor.elevation_resolution_deg =
      (sensor_.elevations_deg.back() - sensor_.elevations_deg.front()) / (sensor_.rows() - 1);
  if (!sensor_.evenly_spaced) c.sensor.elevation_table_deg = sensor_.elevations_deg;
  c.sensor.min_range = s.min_range;
  c.sensor.max_range = s.max_range;
  c.sensor.scan_period = sensor_.scan_period;
  c.sensor.mount = s.mount;
  c.sensor.gps_antenna = s.lever_arm;
  c.ground.lego.ground_scan_index = sensor_.ground_scan_index;
  c.ground.gpf.sensor_height = s.mount.z;
  c.odometry.deskew = s.motion_distortion;
  return c;
}

}  // namespace lidar_slam::sim
