#pragma once
// The map correspondences of one scan cloud, kept from one association of a scan-to-map solve
// to the next. After the first solve the estimate moves by millimetres (measured on the
// simulated campus: median 13 mm in the first solve, 2.3 mm in the second), so most points
// would find the same k map neighbours again. A matched point that has moved less than
// `reuse_distance` since its search keeps its line or plane; the others search again, and so
// does every point without a match (keeping "no match" too cost accuracy: the demo's
// rotation RPE rose by a sixth at 1 cm). At reuse_distance 0 every point searches every time.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "lidar_slam/backend/correspondences.h"
#include "lidar_slam/backend/pose6.h"
#include "lidar_slam/backend/voxel_neighbours.h"

namespace lidar_slam {

template <class Match>
class CloudMatcher {
 public:
  /// match_edge_map or match_plane_map.
  using Find = std::optional<Match> (*)(const Eigen::Vector3f& point, const Eigen::Vector3f& world,
                                        const VoxelNeighbours& map, const MapMatchOptions& options);

  /// Starts a new solve: nothing found yet. The buffers keep their capacity, so a matcher
  /// kept from frame to frame allocates nothing (per-frame buffers of this size cost a
  /// tenth of the run in page faults, measured on the simulated campus).
  void reset(Find find, const MapMatchOptions& options, double reuse_distance) {
    find_ = find;
    options_ = options;
    reuse_sq_ = static_cast<float>(reuse_distance * reuse_distance);
    searched_at_.clear();
    found_.clear();
  }

  /// The matches of `points` (vehicle frame) at `pose`. Within a solve the cloud must keep its
  /// points, in order (de-skew may move them a little); a cloud of another size starts afresh.
  const std::vector<Match>& match(const std::vector<Eigen::Vector3f>& points, const Pose6& pose,
                                  const VoxelNeighbours& map) {
    if (points.size() != searched_at_.size()) {
      searched_at_.assign(points.size(), Eigen::Vector3f::Constant(kNever));
      found_.assign(points.size(), std::nullopt);
    }
    matches_.clear();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector3f world = transformed(pose, points[i]);
      if (!found_[i] || !((world - searched_at_[i]).squaredNorm() < reuse_sq_)) {
        found_[i] = find_(points[i], world, map, options_);
        searched_at_[i] = world;
      } else if (found_[i]) {
        found_[i]->point = points[i].cast<double>();
      }
      if (found_[i]) matches_.push_back(*found_[i]);
    }
    return matches_;
  }

 private:
  static constexpr float kNever = 1e30F;  ///< far from any point: forces the first search

  Find find_ = nullptr;
  MapMatchOptions options_;
  float reuse_sq_ = 0.0F;
  std::vector<Eigen::Vector3f> searched_at_;  ///< world position at each point's last search
  std::vector<std::optional<Match>> found_;
  std::vector<Match> matches_;
};

}  // namespace lidar_slam
