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
/// ring within the window. `guess` maps the current scan into the previous one; `last` holds
/// the previous edges' k-d tree and the searches of `edges`' points (options.candidates each).
std::vector<LineMatch> match_edges_scan(const FeatureCloud& edges, const Pose6& guess,
                                        FeatureSearches& last, const ScanMatchOptions& options);
/// LOAM scan-to-scan planes: a = nearest previous surface point, b = nearest on the same ring,
/// c = nearest on a different ring within the window.
std::vector<PlaneMatch> match_planes_scan(const FeatureCloud& flats, const Pose6& guess,
                                          FeatureSearches& last, const ScanMatchOptions& options);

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

/// LOAM's scan-to-map edge of the scan point `point` (vehicle frame): the line through its k
/// nearest map points (`neighbours`, nearest first), when they form one. The gates on the
/// neighbourhood (k of them, within max_sq_dist) are CloudMatcher's; the max_line_distance
/// gate depends on where the point is and is `near_line`'s.
std::optional<LineMatch> fit_edge(const Eigen::Vector3f& point,
                                  const std::vector<Eigen::Vector3f>& neighbours,
                                  const MapMatchOptions& options);
/// Whether `world` lies within options.max_line_distance of the line (always, when 0).
bool near_line(const LineMatch& line, const Eigen::Vector3f& world, const MapMatchOptions& options);
/// LOAM's scan-to-map plane of `point`, the same way: when its neighbours fit a plane.
std::optional<PlaneMatch> fit_plane(const Eigen::Vector3f& point,
                                    const std::vector<Eigen::Vector3f>& neighbours,
                                    const MapMatchOptions& options);

}  // namespace lidar_slam
