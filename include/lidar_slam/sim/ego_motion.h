#pragma once
// The vehicle's exact pose over time: the route gives x, y and heading, the terrain under
// the four wheel contacts gives height, pitch and roll.
#include <Eigen/Geometry>

#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/terrain.h"

namespace lidar_slam::sim {

class EgoMotion {
 public:
  EgoMotion(const Path& path, const Terrain& terrain, const VehicleSpec& vehicle)
      : path_(path), terrain_(terrain), vehicle_(vehicle) {}

  /// T_world_vehicle at t seconds after the first waypoint (clamped to the path's end).
  Eigen::Isometry3d vehicle_pose(double t) const;
  double duration() const { return path_.duration(); }

 private:
  const Path& path_;
  const Terrain& terrain_;
  VehicleSpec vehicle_;
};

/// R = Rz(yaw) Ry(pitch) Rx(roll) with translation, as in config/sensor_options.h.
Eigen::Isometry3d extrinsic_transform(const ExtrinsicOptions& e);

}  // namespace lidar_slam::sim
