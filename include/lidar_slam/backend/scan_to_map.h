#pragma once
// Scan-to-map 6-DoF refinement of a predicted pose (reference section 6).
#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "lidar_slam/backend/local_map.h"
#include "lidar_slam/config/backend_options.h"

namespace lidar_slam {

struct ScanToMapResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< T_world_vehicle
  int edge_residuals = 0;
  int plane_residuals = 0;
  int weak_directions = 0;
  bool updated = false;  ///< false: too few residuals or a bad solve, the prediction was kept
};

/// The current scan's clouds matched against the map, in the vehicle frame.
struct MapQuery {
  std::vector<Eigen::Vector3f> edges;
  std::vector<Eigen::Vector3f> surfaces;  ///< non-ground: segments and outliers
  std::vector<Eigen::Vector3f> ground;
};

/// The map must have been updated.
ScanToMapResult refine_against_map(const Eigen::Isometry3d& predicted, const MapQuery& scan,
                                   const LocalMap& map, const MappingOptions& mapping);

/// The scan's clouds at a pose estimate, asked for before every association. With de-skew
/// they depend on it: the sweep's motion is the step from the previous pose to this one.
using QueryAtPose = std::function<const MapQuery&(const Eigen::Isometry3d& pose)>;

/// The same with the query re-made at every association from the current estimate, so the
/// pose and the de-skew that depends on it converge together.
ScanToMapResult refine_against_map(const Eigen::Isometry3d& predicted, const QueryAtPose& query_at,
                                   const LocalMap& map, const MappingOptions& mapping);

}  // namespace lidar_slam
