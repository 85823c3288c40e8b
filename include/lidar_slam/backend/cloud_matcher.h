#pragma once
// The map correspondences of one scan cloud, kept from one association of a scan-to-map solve
// to the next. After the first solve the estimate moves by millimetres (measured on the
// simulated campus: median 13 mm in the first solve, 2.3 mm in the second), so most points
// would find the same k map neighbours again. Each search says how far its point may move
// with the same neighbours (MapSearch::stable_distance); a point that stays within that
// distance of where it searched keeps its result, match or no match, and a new search would
// have given the same. Only the gates that depend on where the point is (an edge's distance
// to its line) are checked again.
//
// `reuse_distance` adds an approximation on top: a matched point that has moved less than it
// keeps its match even where a new search might find other neighbours. 0 keeps only what is
// exact.
#include <Eigen/Core>
#include <algorithm>
#include <optional>
#include <vector>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose6.h"
#include "lidar_slam/backend/voxel_neighbours.h"

namespace lidar_slam {

template <class Match>
class CloudMatcher {
 public:
  /// search_edge_map or search_plane_map.
  using Search = MapSearch<Match> (*)(const Eigen::Vector3f& point, const Eigen::Vector3f& world,
                                      const VoxelNeighbours& map, const MapMatchOptions& options);
  /// A test of a found match at the point's current place (near_line), or null for none.
  using Gate = bool (*)(const Match& match, const Eigen::Vector3f& world,
                        const MapMatchOptions& options);

  /// Starts a new solve: nothing found yet. The buffers keep their capacity, so a matcher
  /// kept from frame to frame allocates nothing (per-frame buffers of this size cost a
  /// tenth of the run in page faults, measured on the simulated campus).
  void reset(Search search, Gate gate, const MapMatchOptions& options, double reuse_distance) {
    search_ = search;
    gate_ = gate;
    options_ = options;
    reuse_ = static_cast<float>(reuse_distance);
    searched_at_.clear();
    keep_sq_.clear();
    found_.clear();
  }

  /// The matches of `points` (vehicle frame) at `pose`. Within a solve the cloud must keep its
  /// points, in order (de-skew may move them a little); a cloud of another size starts afresh.
  const std::vector<Match>& match(const std::vector<Eigen::Vector3f>& points, const Pose6& pose,
                                  const VoxelNeighbours& map) {
    if (points.size() != searched_at_.size()) {
      searched_at_.assign(points.size(), Eigen::Vector3f::Zero());
      keep_sq_.assign(points.size(), -1.0F);  // below any squared distance: search
      found_.assign(points.size(), std::nullopt);
    }
    matches_.clear();
    const PoseTransform to_world(pose);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3f world = to_world(points[i]);
      if (!((world - searched_at_[i]).squaredNorm() < keep_sq_[i])) {
        MapSearch<Match> s = search_(points[i], world, map, options_);
        const float keep = s.match ? std::max(s.stable_distance, reuse_) : s.stable_distance;
        found_[i] = std::move(s.match);
        keep_sq_[i] = keep * keep;
        searched_at_[i] = world;
      } else if (found_[i]) {
        found_[i]->point = points[i].cast<double>();
      }
      if (found_[i] && (gate_ == nullptr || gate_(*found_[i], world, options_))) {
        matches_.push_back(*found_[i]);
      }
    }
    return matches_;
  }

 private:
  Search search_ = nullptr;
  Gate gate_ = nullptr;
  MapMatchOptions options_;
  float reuse_ = 0.0F;
  std::vector<Eigen::Vector3f> searched_at_;  ///< world position at each point's last search
  std::vector<float> keep_sq_;  ///< squared move within which that search's result holds
  std::vector<std::optional<Match>> found_;
  std::vector<Match> matches_;
};

}  // namespace lidar_slam
