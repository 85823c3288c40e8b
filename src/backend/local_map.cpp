#include "lidar_slam/backend/local_map.h"

#include "lidar_slam/backend/voxel_filter.h"

namespace lidar_slam {
namespace {

std::vector<Eigen::Vector3f> to_world(const Eigen::Isometry3d& pose,
                                      const std::vector<Eigen::Vector3f>& points) {
  const Eigen::Isometry3f t = pose.cast<float>();
  std::vector<Eigen::Vector3f> out;
  out.reserve(points.size());
  for (const Eigen::Vector3f& p : points) out.push_back(t * p);
  return out;
}

}  // namespace

bool LocalMap::wants_keyframe(const Eigen::Isometry3d& pose) const {
  return keyframes_.empty() || (pose.translation() - keyframes_.back().pose.translation()).norm() >=
                                   options_.keyframe_distance;
}

void LocalMap::add_keyframe(const Eigen::Isometry3d& pose,
                            const std::vector<Eigen::Vector3f>& edges,
                            const std::vector<Eigen::Vector3f>& surfaces) {
  // Stored in the world frame once, so a map rebuild only concatenates (LeGO caches the same).
  keyframes_.push_back({pose, to_world(pose, edges), to_world(pose, surfaces)});
  dirty_ = true;
}

void LocalMap::update(const Eigen::Vector3d& position) {
  if (!dirty_) return;
  std::vector<Eigen::Vector3f> edges;
  std::vector<Eigen::Vector3f> surfaces;
  in_map_ = 0;
  const double radius_sq = options_.keyframe_radius * options_.keyframe_radius;
  // Newest first: the bound keeps the most recent keyframes, so the map never outgrows
  // max_keyframes whatever the sequence length.
  for (auto it = keyframes_.rbegin();
       it != keyframes_.rend() && in_map_ < static_cast<std::size_t>(options_.max_keyframes);
       ++it) {
    if ((it->pose.translation() - position).squaredNorm() > radius_sq) continue;
    edges.insert(edges.end(), it->edges.begin(), it->edges.end());
    surfaces.insert(surfaces.end(), it->surfaces.begin(), it->surfaces.end());
    ++in_map_;
  }
  edge_index_ = FeatureIndex(voxel_filter(edges, options_.corner_leaf));
  surface_index_ = FeatureIndex(voxel_filter(surfaces, options_.surf_leaf));
  dirty_ = false;
}

std::vector<Eigen::Vector3f> LocalMap::whole_map(double leaf) const {
  std::vector<Eigen::Vector3f> all;
  for (const Keyframe& k : keyframes_) {
    all.insert(all.end(), k.surfaces.begin(), k.surfaces.end());
    all.insert(all.end(), k.edges.begin(), k.edges.end());
  }
  return voxel_filter(all, leaf);
}

}  // namespace lidar_slam
