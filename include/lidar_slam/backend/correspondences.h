#pragma once
// Point-to-line and point-to-plane correspondences, the residuals of odometry and mapping.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "lidar_slam/backend/feature_index.h"
#include "lidar_slam/backend/pose6.h"
#include "lidar_slam/backend/voxel_neighbours.h"
#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

/// `point` (source frame) should lie on the line through `on_line` along unit `direction`.
struct LineMatch {
  Eigen::Vector3d point;
  Eigen::Vector3d on_line;
  Eigen::Vector3d direction;
};

/// `point` (source frame) should satisfy normal . q + offset = 0 with unit `normal`.
struct PlaneMatch {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  double offset = 0.0;
  double weight = 1.0;  ///< the residual is scaled by this
};

struct ScanMatchOptions {
  double max_sq_dist = 25.0;  ///< m^2, LOAM's nearestFeatureSearchSqDist
  int ring_window = 2;        ///< second (third) point within +-this many rings
  int candidates = 10;        ///< k of the k-NN search the ring rules pick from
};

/// LOAM scan-to-scan edges: a = nearest previous edge point, b = nearest one on a different
/// ring within the window. `guess` maps the current scan into the previous one.
std::vector<LineMatch> match_edges_scan(const FeatureCloud& edges, const Pose6& guess,
                                        const FeatureIndex& last_edges,
                                        const ScanMatchOptions& options);
/// LOAM scan-to-scan planes: a = nearest previous surface point, b = nearest on the same ring,
/// c = nearest on a different ring within the window.
std::vector<PlaneMatch> match_planes_scan(const FeatureCloud& flats, const Pose6& guess,
                                          const FeatureIndex& last_surfaces,
                                          const ScanMatchOptions& options);

struct MapMatchOptions {
  int neighbours = 5;            ///< k of the k-NN search (LOAM: 5)
  double max_sq_dist = 1.0;      ///< m^2, the k-th neighbour must be closer than this
  double line_ratio = 3.0;       ///< largest covariance eigenvalue over the second
  double plane_tolerance = 0.2;  ///< metres, every neighbour must be this close to the plane
  /// A plane needs neighbours spread in two directions: the middle covariance eigenvalue at
  /// least this share of the largest. On a 16-beam sensor the k nearest map points often lie
  /// on one ring; their "normal" is then any direction across the ring, often near vertical on
  /// a wall, and pulls z and pitch (measured: the simulator's z drift). 0 accepts all.
  double min_plane_spread = 0.0;
  /// Metres; a point farther than this from its line at the current estimate is not matched
  /// (0: no gate). Edge points of a spinning sensor gather along its rings, so the nearest map
  /// "line" is often another ring's trace on a wall, a ring spacing away; left in, such
  /// matches pull the pose vertically (measured: the simulator's z drift).
  double max_line_distance = 0.0;
};

/// What one map search found for a scan point: the match its k nearest map points give (none
/// when they lie beyond the gate or form no line or plane), and how far the point may move
/// before a new search could find other neighbours. Within `stable_distance` of the place
/// searched, the same k points are the nearest and pass the gate, so a new search would fit
/// the same line or plane: the match can be kept exactly (CloudMatcher). 0 when there was no
/// full neighbourhood.
template <class Match>
struct MapSearch {
  std::optional<Match> match;
  float stable_distance = 0.0F;
};

/// LOAM scan-to-map edge of the scan point `point` (vehicle frame), placed at `world` by the
/// current estimate: its k nearest map points, accepted when they form a line. The
/// max_line_distance gate depends on where the point is and is left to `near_line`.
MapSearch<LineMatch> search_edge_map(const Eigen::Vector3f& point, const Eigen::Vector3f& world,
                                     const VoxelNeighbours& map, const MapMatchOptions& options);
/// Whether `world` lies within options.max_line_distance of the line (always, when 0).
bool near_line(const LineMatch& line, const Eigen::Vector3f& world, const MapMatchOptions& options);
/// LOAM scan-to-map plane of `point`, the same way: accepted when its neighbours fit a plane.
MapSearch<PlaneMatch> search_plane_map(const Eigen::Vector3f& point, const Eigen::Vector3f& world,
                                       const VoxelNeighbours& map, const MapMatchOptions& options);

}  // namespace lidar_slam
