#pragma once
// LOAM features of one sweep, the hand-off from the front end to the back end.
#include <Eigen/Core>
#include <vector>

namespace lidar_slam {

/// A feature point in the vehicle frame with the range-image cell it came from.
struct FeaturePoint {
  Eigen::Vector3f p = Eigen::Vector3f::Zero();
  int row = 0;  ///< beam, used by LOAM's scan-line correspondence rules
  int col = 0;
  float time = 0.F;  ///< fraction of the sweep in [0, 1) (for de-skew); 0 = at its start
  float curvature = 0.F;
  bool ground = false;
};

using FeatureCloud = std::vector<FeaturePoint>;

struct Features {
  FeatureCloud sharp;       ///< strongest edges (never ground)
  FeatureCloud less_sharp;  ///< includes sharp
  FeatureCloud flat;        ///< flattest ground points
  FeatureCloud less_flat;   ///< includes flat; voxel means per row (features.less_flat_leaf)
  FeatureCloud outliers;    ///< small segments kept for the map (LeGO's outlier cloud)
};

}  // namespace lidar_slam
