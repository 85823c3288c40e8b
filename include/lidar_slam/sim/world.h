#pragma once
// The scene of a scenario: terrain, solids placed on it, and road users moving over it.
#include <vector>

#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/primitives.h"
#include "lidar_slam/sim/road_user.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/terrain.h"

namespace lidar_slam::sim {

struct World {
  Terrain terrain;
  std::vector<Primitive> primitives;
  std::vector<RoadUser> road_users;  ///< all of them, or only the parked ones without traffic
};

/// Places every object of the scenario (scattered ones with world_seed) on the terrain.
World build_world(const Scenario& scenario, const Path& path);

}  // namespace lidar_slam::sim
