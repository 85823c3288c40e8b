#pragma once
// LeGO-LOAM scan-to-scan odometry (shared/reference/lego_loam.md section 5) in the vehicle
// frame: step 1 ground flats vs previous planes -> [z, roll, pitch]; step 2 sharp edges vs
// previous lines -> [x, y, yaw] with step 1 held.
#include <Eigen/Geometry>

#include "lidar_slam/backend/feature_index.h"
#include "lidar_slam/backend/pose6.h"
#include "lidar_slam/config/backend_options.h"
#include "lidar_slam/frontend/features.h"

namespace lidar_slam {

struct OdometryResult {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  ///< T_previous_current
  int plane_residuals = 0;
  int edge_residuals = 0;
  int weak_directions = 0;  ///< over both steps
  bool kept_prior = false;  ///< a step had too few residuals: its prior was kept
  bool fell_back = false;   ///< non-finite solution replaced by the prior
  bool degenerate() const { return weak_directions > 0; }
};

class TwoStepOdometry {
 public:
  explicit TwoStepOdometry(const OdometryOptions& options) : options_(options) {}

  /// estimate() then keep_as_reference(): the first call only stores the scan and returns
  /// identity. `prior` = T_previous_current guess (the constant-velocity one when Identity is
  /// not better known).
  OdometryResult register_scan(const Features& features, const Eigen::Isometry3d& prior);

  /// The motion from the reference scan to `features`, without changing the reference;
  /// identity (and nothing matched) before the first reference.
  OdometryResult estimate(const Features& features, const Eigen::Isometry3d& prior) const;
  /// Makes `features` the scan the next one is matched against. De-skew passes the scan
  /// corrected with its own estimated motion here, not the one matched with the prior.
  void keep_as_reference(const Features& features);

 private:
  OdometryOptions options_;
  bool has_last_ = false;
  FeatureIndex last_edges_;
  FeatureIndex last_surfaces_;
};

}  // namespace lidar_slam
