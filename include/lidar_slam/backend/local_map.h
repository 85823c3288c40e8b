#pragma once
// The keyframe map that scan-to-map matching runs against (reference section 6): keyframes
// every keyframe_distance metres; the local map holds the most recent max_keyframes keyframes
// within keyframe_radius, voxel filtered, so its size (and the time per frame) stays bounded
// however long the sequence is. Keyframes enter and leave the map one at a time
// (VoxelNeighbours), so keeping it current costs one keyframe's points, not the whole map's.
#include <Eigen/Geometry>
#include <vector>

#include "lidar_slam/backend/voxel_neighbours.h"
#include "lidar_slam/config/backend_options.h"

namespace lidar_slam {

struct Keyframe {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< T_world_vehicle
  std::vector<Eigen::Vector3f> edges;                      ///< world frame, voxel filtered
  std::vector<Eigen::Vector3f> surfaces;                   ///< world frame, voxel filtered
  std::vector<Eigen::Vector3f> ground;                     ///< world frame, voxel filtered
  bool in_map = false;
};

class LocalMap {
 public:
  explicit LocalMap(const MappingOptions& options);

  /// True for the first pose and whenever it is keyframe_distance from the last keyframe.
  bool wants_keyframe(const Eigen::Isometry3d& pose) const;
  /// Clouds in the vehicle frame (already voxel filtered by the caller). Ground surfaces are
  /// kept apart from the others: they are matched with wider neighbourhoods (see
  /// refine_against_map).
  void add_keyframe(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3f>& edges,
                    const std::vector<Eigen::Vector3f>& surfaces,
                    const std::vector<Eigen::Vector3f>& ground);
  /// Brings the map to the newest max_keyframes keyframes within keyframe_radius of
  /// `position`.
  void update(const Eigen::Vector3d& position);

  const VoxelNeighbours& edges() const { return edges_; }
  const VoxelNeighbours& surfaces() const { return surfaces_; }
  const VoxelNeighbours& ground() const { return ground_; }
  std::size_t keyframe_count() const { return keyframes_.size(); }
  std::size_t keyframes_in_map() const { return in_map_; }
  std::size_t map_points() const { return edges_.size() + surfaces_.size() + ground_.size(); }

  /// Every keyframe's clouds, voxel filtered at `leaf` (for map.pcd).
  std::vector<Eigen::Vector3f> whole_map(double leaf) const;

 private:
  /// Puts keyframe k's points into the map or takes them out.
  void set_in_map(std::size_t k, bool in);

  MappingOptions options_;
  std::vector<Keyframe> keyframes_;
  std::size_t in_map_ = 0;
  VoxelNeighbours edges_;
  VoxelNeighbours surfaces_;
  VoxelNeighbours ground_;
};

}  // namespace lidar_slam
