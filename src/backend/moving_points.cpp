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

bool MovingPointFilter::moved_with_vehicle(const Eigen::Vector3f& p,
                                           const Eigen::Isometry3f& motion) const {
  const auto gate = static_cast<float>(options_.match_distance);
  const Eigen::Vector3f predicted = motion * p;
  const auto min_shift = static_cast<float>(options_.min_shift_ratio) * gate;
  if ((predicted - p).squaredNorm() < min_shift * min_shift) return false;
  thread_local std::vector<int> index;
  thread_local std::vector<float> sq;
  last_.nearest(p, 1, index, sq);
  if (sq.empty() || sq[0] > gate * gate) return false;
  last_.nearest(predicted, 1, index, sq);
  return sq.empty() || sq[0] > gate * gate;
}

double MovingPointFilter::remove_moving(Features& features, const Eigen::Isometry3d& motion) const {
  if (!options_.enabled || !has_last_ || last_.size() == 0) return 0.0;
  const Eigen::Isometry3f m = motion.cast<float>();
  std::size_t seen = 0;
  std::size_t removed = 0;
  // sharp and flat are subsets of less_sharp and less_flat: counted once, from the latter.
  for_each_cloud(features, [&](FeatureCloud& cloud) {
    const bool counted = &cloud != &features.sharp && &cloud != &features.flat;
    const auto end = std::remove_if(cloud.begin(), cloud.end(), [&](const FeaturePoint& f) {
      if (f.ground) return false;
      const bool moving = moved_with_vehicle(f.p, m);
      seen += counted ? 1 : 0;
      removed += counted && moving ? 1 : 0;
      return moving;
    });
    cloud.erase(end, cloud.end());
  });
  return seen == 0 ? 0.0 : static_cast<double>(removed) / static_cast<double>(seen);
}

void MovingPointFilter::keep_as_reference(const Features& features) {
  if (!options_.enabled) return;
  last_ = KdTree3(non_ground(features));
  has_last_ = true;
}

}  // namespace lidar_slam
