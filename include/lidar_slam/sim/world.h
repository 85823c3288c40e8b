#pragma once
// The scene of a scenario: terrain plus solids placed on it.
#include <vector>

#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/primitives.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/terrain.h"

namespace lidar_slam::sim {

struct World {
  Terrain terrain;
  std::vector<Primitive> primitives;
};

/// Places every object of the scenario (scattered ones with world_seed) on the terrain.
World build_world(const Scenario& scenario, const Path& path);

}  // namespace lidar_slam::sim
