#include "lidar_slam/backend/moving_points.h"

#include <algorithm>

namespace lidar_slam {
namespace {

/// The non-ground points of the clouds the back end uses (less_sharp holds sharp, less_flat
/// holds flat).
template <class F>
void for_each_cloud(Features& f, F fn) {
  fn(f.sharp);
  fn(f.less_sharp);
  fn(f.flat);
  fn(f.less_flat);
  fn(f.outliers);
}

std::vector<Eigen::Vector3f> non_ground(const Features& f) {
  std::vector<Eigen::Vector3f> out;
  for (const FeatureCloud* c : {&f.less_sharp, &f.less_flat, &f.outliers}) {
    for (const FeaturePoint& p : *c) {
      if (!p.ground) out.push_back(p.p);
    }
  }
  return out;
}

}  // namespace

bool MovingPointFilter::moved_with_vehicle(const KdTree3& last, const Eigen::Vector3f& p,
                                           const Eigen::Isometry3f& motion) const {
  const auto gate = static_cast<float>(options_.match_distance);
  const Eigen::Vector3f predicted = motion * p;
  const auto min_shift = static_cast<float>(options_.min_shift_ratio) * gate;
  if ((predicted - p).squaredNorm() < min_shift * min_shift) return false;
  thread_local std::vector<int> index;
  thread_local std::vector<float> sq;
  last.nearest(p, 1, index, sq);
  if (sq.empty() || sq[0] > gate * gate) return false;
  last.nearest(predicted, 1, index, sq);
  return sq.empty() || sq[0] > gate * gate;
}

const MovingPointFilter::Reference* MovingPointFilter::reference_for(
    const Eigen::Isometry3d& predicted) const {
  // The newest scan the prediction has moved far enough from: older ones differ from this
  // one by more occlusion and resampling, which a static point can fail by chance.
  const double min_shift = options_.min_shift_ratio * options_.match_distance;
  for (auto it = kept_.rbegin(); it != kept_.rend(); ++it) {
    if ((it->pose.inverse() * predicted).translation().norm() >= min_shift) return &*it;
  }
  return nullptr;
}

double MovingPointFilter::remove_moving(Features& features,
                                        const Eigen::Isometry3d& predicted) const {
  const Reference* ref = options_.enabled ? reference_for(predicted) : nullptr;
  if (ref == nullptr || ref->points.size() == 0) return 0.0;
  const Eigen::Isometry3f m = (ref->pose.inverse() * predicted).cast<float>();
  std::size_t seen = 0;
  std::size_t removed = 0;
  // sharp and flat are subsets of less_sharp and less_flat: counted once, from the latter.
  for_each_cloud(features, [&](FeatureCloud& cloud) {
    const bool counted = &cloud != &features.sharp && &cloud != &features.flat;
    const auto end = std::remove_if(cloud.begin(), cloud.end(), [&](const FeaturePoint& f) {
      if (f.ground) return false;
      const bool moving = moved_with_vehicle(ref->points, f.p, m);
      seen += counted ? 1 : 0;
      removed += counted && moving ? 1 : 0;
      return moving;
    });
    cloud.erase(end, cloud.end());
  });
  return seen == 0 ? 0.0 : static_cast<double>(removed) / static_cast<double>(seen);
}

void MovingPointFilter::keep_as_reference(const Features& features, const Eigen::Isometry3d& pose) {
  if (!options_.enabled) return;
  kept_.push_back({KdTree3(non_ground(features)), pose});
  while (kept_.size() > static_cast<std::size_t>(options_.window)) kept_.pop_front();
}

}  // namespace lidar_slam
