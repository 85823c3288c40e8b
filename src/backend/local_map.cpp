#include "lidar_slam/backend/local_map.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lidar_slam/backend/correspondences.h"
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

/// A search radius: the gate of the matches run against a cloud (scan_to_map.cpp) and a
/// margin beyond it. A point without k map points inside the gate has, after a search, all
/// those within gate + margin; when it has moved less than the margin at the next
/// association, they still include every map point inside its gate, so CloudMatcher knows
/// it has no match without a search.
double search_radius(double gate_sq) {
  // Estimates move by millimetres to a few centimetres between associations (cloud_matcher.h).
  // Measured on the simulated campus, 200 frames: 0.1 m saves 13 % of the searches; 0.05 and
  // 0.15 m ran as fast.
  constexpr double kMargin = 0.1;  // metres
  return std::sqrt(gate_sq) + kMargin;
}

}  // namespace

LocalMap::LocalMap(const MappingOptions& options)
    : options_(options),
      edges_(options.corner_leaf, search_radius(MapMatchOptions{}.max_sq_dist)),
      surfaces_(options.surf_leaf, search_radius(MapMatchOptions{}.max_sq_dist)),
      ground_(options.surf_leaf, search_radius(std::max(options.ground_max_sq_dist, 1.0))) {}

bool LocalMap::wants_keyframe(const Eigen::Isometry3d& pose) const {
  return keyframes_.empty() || (pose.translation() - keyframes_.back().pose.translation()).norm() >=
                                   options_.keyframe_distance;
}

void LocalMap::add_keyframe(const Eigen::Isometry3d& pose,
                            const std::vector<Eigen::Vector3f>& edges,
                            const std::vector<Eigen::Vector3f>& surfaces,
                            const std::vector<Eigen::Vector3f>& ground) {
  // Stored in the world frame once (LeGO caches the same).
  keyframes_.push_back(
      {pose, to_world(pose, edges), to_world(pose, surfaces), to_world(pose, ground), false});
}

void LocalMap::set_in_map(std::size_t k, bool in) {
  Keyframe& f = keyframes_[k];
  const int id = static_cast<int>(k);
  const std::pair<const std::vector<Eigen::Vector3f>*, VoxelNeighbours*> clouds[] = {
      {&f.edges, &edges_}, {&f.surfaces, &surfaces_}, {&f.ground, &ground_}};
  for (const auto& [points, map] : clouds) {
    if (in) {
      map->insert(*points, id);
    } else {
      map->remove(*points, id);
    }
  }
  f.in_map = in;
  in_map_ = in ? in_map_ + 1 : in_map_ - 1;
}

void LocalMap::update(const Eigen::Vector3d& position) {
  const double radius_sq = options_.keyframe_radius * options_.keyframe_radius;
  const auto near = [&](const Keyframe& f) {
    return (f.pose.translation() - position).squaredNorm() <= radius_sq;
  };
  // The newest max_keyframes keyframes within the radius belong in the map, as before the
  // map became incremental; walking newest first decides which.
  const auto bound = static_cast<std::size_t>(options_.max_keyframes);
  std::vector<bool> wanted(keyframes_.size(), false);
  std::size_t chosen = 0;
  for (std::size_t k = keyframes_.size(); k-- > 0 && chosen < bound;) {
    if (near(keyframes_[k])) {
      wanted[k] = true;
      ++chosen;
    }
  }
  // Leaving first, oldest first, then entering oldest first: a voxel ends up with the
  // newest wanted keyframe's point, whatever the history.
  for (std::size_t k = 0; k < keyframes_.size(); ++k) {
    if (keyframes_[k].in_map && !wanted[k]) set_in_map(k, false);
  }
  for (std::size_t k = 0; k < keyframes_.size(); ++k) {
    if (!keyframes_[k].in_map && wanted[k]) set_in_map(k, true);
  }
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
