#pragma once
// How sure a final drift is: the first-order propagation of the reference's noise at the fixes
// that set the alignment (the start fix and the start-attitude window) and at the end fix into
// the drift read at the end. The trajectory's own error is what is measured, so it is not in it.
#include <Eigen/Core>
#include <string>

#include "lidar_slam/eval/start_attitude.h"

namespace lidar_slam {

struct DriftUncertainty {
  double sigma_m = -1.0;    ///< 1-sigma of the final drift, m; -1 when it cannot be stated
  double sigma_pct = -1.0;  ///< the same as a percentage of the distance
  /// 1-sigma of the horizontal and of the vertical drift, m; -1 when not stated. A start tilt
  /// the reference cannot fix (a roll before the first turn) shows here: it moves the end up or
  /// down by the angle times the path's horizontal extent, so this can be far above sigma_m's
  /// share of it.
  double horizontal_sigma_m = -1.0;
  double vertical_sigma_m = -1.0;
  std::string note;  ///< what went into it
};

/// With a start-attitude fit: `start_to_end` is the aligned estimate's displacement from the
/// first to the last matched frame, `drift` the aligned end minus the reference end (ENU),
/// `end_noise` the reference covariance at the end fix (m^2).
DriftUncertainty drift_uncertainty(const StartAttitude& attitude,
                                   const Eigen::Vector3d& start_to_end,
                                   const Eigen::Vector3d& drift, const Eigen::Matrix3d& end_noise,
                                   double distance_m);

/// Without a fit (an oriented reference, origin alignment): the start and end fix noises only;
/// both zero for ground-truth poses.
DriftUncertainty drift_uncertainty_fixed(const Eigen::Matrix3d& start_noise,
                                         const Eigen::Matrix3d& end_noise,
                                         const Eigen::Vector3d& drift, double distance_m);

}  // namespace lidar_slam
