#include "lidar_slam/backend/local_map.h"

#include <cmath>
#include <cstdint>
#include <unordered_set>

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

/// Appends the points of `cloud` whose voxel is not taken yet. Keyframes arrive newest first,
/// so the newest view of a voxel wins. Cheaper than re-running a voxel grid over the whole
/// concatenation (each keyframe is already voxel filtered); the set is only asked about
/// membership, so the output order is the deterministic input order.
void append_new_voxels(const std::vector<Eigen::Vector3f>& cloud, double leaf,
                       std::unordered_set<std::uint64_t>& taken,
                       std::vector<Eigen::Vector3f>& out) {
  if (leaf <= 0.0) {
    out.insert(out.end(), cloud.begin(), cloud.end());
    return;
  }
  const double inv = 1.0 / leaf;
  for (const Eigen::Vector3f& p : cloud) {
    const auto cell = [&](float v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) +
                                        (1 << 20)) &
             0x1FFFFF;
    };
    const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
    if (taken.insert(key).second) out.push_back(p);
  }
}

}  // namespace

bool LocalMap::wants_keyframe(const Eigen::Isometry3d& pose) const {
  return keyframes_.empty() || (pose.translation() - keyframes_.back().pose.translation()).norm() >=
                                   options_.keyframe_distance;
}

void LocalMap::add_keyframe(const Eigen::Isometry3d& pose,
                            const std::vector<Eigen::Vector3f>& edges,
                            const std::vector<Eigen::Vector3f>& surfaces,
                            const std::vector<Eigen::Vector3f>& ground) {
  // Stored in the world frame once, so a map rebuild only concatenates (LeGO caches the same).
  keyframes_.push_back(
      {pose, to_world(pose, edges), to_world(pose, surfaces), to_world(pose, ground)});
  dirty_ = true;
}

void LocalMap::update(const Eigen::Vector3d& position) {
  if (!dirty_) return;
  std::vector<Eigen::Vector3f> edges;
  std::vector<Eigen::Vector3f> surfaces;
  std::vector<Eigen::Vector3f> ground;
  std::unordered_set<std::uint64_t> edge_voxels;
  std::unordered_set<std::uint64_t> surface_voxels;
  std::unordered_set<std::uint64_t> ground_voxels;
  in_map_ = 0;
  const double radius_sq = options_.keyframe_radius * options_.keyframe_radius;
  // Newest first: the bound keeps the most recent keyframes, so the map never outgrows
  // max_keyframes whatever the sequence length.
  for (auto it = keyframes_.rbegin();
       it != keyframes_.rend() && in_map_ < static_cast<std::size_t>(options_.max_keyframes);
       ++it) {
    if ((it->pose.translation() - position).squaredNorm() > radius_sq) continue;
    append_new_voxels(it->edges, options_.corner_leaf, edge_voxels, edges);
    append_new_voxels(it->surfaces, options_.surf_leaf, surface_voxels, surfaces);
    append_new_voxels(it->ground, options_.surf_leaf, ground_voxels, ground);
    ++in_map_;
  }
  edge_index_ = FeatureIndex(edges);
  surface_index_ = FeatureIndex(surfaces);
  ground_index_ = FeatureIndex(ground);
  dirty_ = false;
}

std::vector<Eigen::Vector3f> LocalMap::whole_map(double leaf) const {
  std::vector<Eigen::Vector3f> all;
  for (const Keyframe& k : keyframes_) {
    all.insert(all.end(), k.surfaces.begin(), k.surfaces.end());
    all.insert(all.end(), k.edges.begin(), k.edges.end());
    all.insert(all.end(), k.ground.begin(), k.ground.end());
  }
  return voxel_filter(all, leaf);
}

}  // namespace lidar_slam
