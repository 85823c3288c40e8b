#include "lidar_slam/backend/scan_to_map.h"

#include <cmath>

#include "lidar_slam/backend/cloud_matcher.h"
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

MapMatchOptions surface_matching(const MappingOptions& m) {
  MapMatchOptions o;
  o.min_plane_spread = m.plane_min_spread;
  return o;
}

/// Ground is smooth and wide, so its planes are fitted over more neighbours than LOAM's five:
/// enough to reach beyond one ring of a 16-beam sensor.
MapMatchOptions ground_matching(const MappingOptions& m) {
  MapMatchOptions o;
  o.neighbours = m.ground_neighbours;
  o.max_sq_dist = m.ground_max_sq_dist;
  o.min_plane_spread = m.plane_min_spread;
  return o;
}

}  // namespace

ScanToMapResult refine_against_map(const Eigen::Isometry3d& predicted, const MapQuery& scan,
                                   const LocalMap& map, const MappingOptions& mapping) {
  return refine_against_map(
      predicted, [&scan](const Eigen::Isometry3d&) -> const MapQuery& { return scan; }, map,
      mapping);
}

ScanToMapResult refine_against_map(const Eigen::Isometry3d& predicted, const QueryAtPose& query_at,
                                   const LocalMap& map, const MappingOptions& mapping) {
  ScanToMapResult result;
  result.pose = predicted;
  if (map.edges().size() < kMinMapEdges ||
      map.surfaces().size() + map.ground().size() < kMinMapSurfaces) {
    return result;
  }
  PoseSolveOptions solve;
  solve.max_iterations = mapping.reassociate_every;
  solve.robust_loss = mapping.robust_loss;
  solve.robust_loss_scale = mapping.robust_loss_scale;
  solve.degeneracy_eigenvalue = mapping.degeneracy_eigenvalue;
  solve.solver = mapping.solver;
  MapMatchOptions edge_match;
  edge_match.max_line_distance = mapping.max_line_distance;
  const MapMatchOptions surface_match = surface_matching(mapping);
  const MapMatchOptions ground_match = ground_matching(mapping);
  const int rounds =
      (mapping.max_iterations + mapping.reassociate_every - 1) / mapping.reassociate_every;
  Pose6 x = to_pose6(predicted);
  const bool reuse = mapping.reuse_searches;
  // Kept from frame to frame for their buffers only (see CloudMatcher::reset).
  thread_local CloudMatcher<LineMatch> edges;
  thread_local CloudMatcher<PlaneMatch> surfaces;
  thread_local CloudMatcher<PlaneMatch> ground;
  thread_local std::vector<PlaneMatch> planes;
  edges.reset(fit_edge, near_line, edge_match, reuse);
  surfaces.reset(fit_plane, nullptr, surface_match, reuse);
  ground.reset(fit_plane, nullptr, ground_match, reuse);
  for (int round = 0; round < rounds; ++round) {
    const MapQuery& scan = query_at(to_isometry(x));
    const std::vector<LineMatch>& lines = edges.match(scan.edges, x, map.edges());
    planes = surfaces.match(scan.surfaces, x, map.surfaces());
    const std::size_t first_ground = planes.size();
    const std::vector<PlaneMatch>& ground_planes = ground.match(scan.ground, x, map.ground());
    planes.insert(planes.end(), ground_planes.begin(), ground_planes.end());
    for (std::size_t i = first_ground; i < planes.size(); ++i)
      planes[i].weight = mapping.ground_weight;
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
