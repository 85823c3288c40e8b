#pragma once
// The keyframe map that scan-to-map matching runs against (reference section 6): keyframes
// every keyframe_distance metres; the local map is the most recent max_keyframes keyframes
// within keyframe_radius, voxel filtered, so its size (and the time per frame) stays bounded
// however long the sequence is.
#include <Eigen/Geometry>
#include <vector>

#include "lidar_slam/backend/feature_index.h"
#include "lidar_slam/config/backend_options.h"

namespace lidar_slam {

struct Keyframe {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< T_world_vehicle
  std::vector<Eigen::Vector3f> edges;                      ///< world frame, voxel filtered
  std::vector<Eigen::Vector3f> surfaces;                   ///< world frame, voxel filtered
  std::vector<Eigen::Vector3f> ground;                     ///< world frame, voxel filtered
};

class LocalMap {
 public:
  explicit LocalMap(const MappingOptions& options) : options_(options) {}

  /// True for the first pose and whenever it is keyframe_distance from the last keyframe.
  bool wants_keyframe(const Eigen::Isometry3d& pose) const;
  /// Clouds in the vehicle frame (already voxel filtered by the caller). Ground surfaces are
  /// kept apart from the others: they are matched with wider neighbourhoods (see
  /// refine_against_map).
  void add_keyframe(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3f>& edges,
                    const std::vector<Eigen::Vector3f>& surfaces,
                    const std::vector<Eigen::Vector3f>& ground);
  /// Rebuilds the k-d trees if keyframes were added since the last call.
  void update(const Eigen::Vector3d& position);

  const FeatureIndex& edges() const { return edge_index_; }
  const FeatureIndex& surfaces() const { return surface_index_; }
  const FeatureIndex& ground() const { return ground_index_; }
  std::size_t keyframe_count() const { return keyframes_.size(); }
  std::size_t keyframes_in_map() const { return in_map_; }
  std::size_t map_points() const {
    return edge_index_.size() + surface_index_.size() + ground_index_.size();
  }

  /// Every keyframe's clouds, voxel filtered at `leaf` (for map.pcd).
  std::vector<Eigen::Vector3f> whole_map(double leaf) const;

 private:
  MappingOptions options_;
  std::vector<Keyframe> keyframes_;
  bool dirty_ = false;
  std::size_t in_map_ = 0;
  FeatureIndex edge_index_;
  FeatureIndex surface_index_;
  FeatureIndex ground_index_;
};

}  // namespace lidar_slam
