#include "lidar_slam/backend/scan_to_map.h"

#include <cmath>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose_solver.h"

namespace lidar_slam {
namespace {

// LeGO-LOAM's scan-to-map convergence test: 0.05 deg and 0.05 cm.
constexpr double kAngleTolerance = 0.05 * M_PI / 180.0;
constexpr double kTranslationTolerance = 0.0005;
// LeGO-LOAM refuses to match against a map smaller than this.
constexpr std::size_t kMinMapEdges = 10;
constexpr std::size_t kMinMapSurfaces = 100;

}  // namespace

ScanToMapResult refine_against_map(const Eigen::Isometry3d& predicted,
                                   const std::vector<Eigen::Vector3f>& edges,
                                   const std::vector<Eigen::Vector3f>& surfaces,
                                   const LocalMap& map, const MappingOptions& mapping,
                                   const OdometryOptions& odometry) {
  ScanToMapResult result;
  result.pose = predicted;
  if (map.edges().size() < kMinMapEdges || map.surfaces().size() < kMinMapSurfaces) {
    return result;
  }
  PoseSolveOptions solve;
  solve.max_iterations = mapping.reassociate_every;
  solve.robust_loss = odometry.robust_loss;
  solve.robust_loss_scale = odometry.robust_loss_scale;
  solve.degeneracy_eigenvalue = mapping.degeneracy_eigenvalue;
  const MapMatchOptions match;
  const int rounds =
      (mapping.max_iterations + mapping.reassociate_every - 1) / mapping.reassociate_every;
  Pose6 x = to_pose6(predicted);
  for (int round = 0; round < rounds; ++round) {
    const std::vector<LineMatch> lines = match_edges_map(edges, x, map.edges(), match);
    const std::vector<PlaneMatch> planes = match_planes_map(surfaces, x, map.surfaces(), match);
    if (static_cast<int>(lines.size() + planes.size()) < mapping.min_residuals) break;
    const PoseSolveResult r = solve_pose(x, lines, planes, solve);
    if (!r.finite) break;
    result.edge_residuals = static_cast<int>(lines.size());
    result.plane_residuals = static_cast<int>(planes.size());
    result.weak_directions = r.weak_directions;
    result.updated = true;
    const Pose6 previous = x;
    x = r.pose;
    if ((x.head<3>() - previous.head<3>()).norm() < kAngleTolerance &&
        (x.tail<3>() - previous.tail<3>()).norm() < kTranslationTolerance) {
      break;
    }
  }
  if (result.updated) {
    const Eigen::Isometry3d refined = to_isometry(x);
    if (is_finite(refined)) {
      result.pose = refined;
    } else {
      result.updated = false;
    }
  }
  return result;
}

}  // namespace lidar_slam
