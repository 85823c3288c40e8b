#include "lidar_slam/backend/deskew.h"

namespace lidar_slam {

void deskew(FeatureCloud& cloud, const Eigen::Isometry3d& sweep_motion) {
  const Eigen::AngleAxisd rotation(sweep_motion.linear());
  const Eigen::Vector3d translation = sweep_motion.translation();
  for (FeaturePoint& f : cloud) {
    const double s = f.time;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(s * rotation.angle(), rotation.axis()).toRotationMatrix();
    f.p = (r * f.p.cast<double>() + s * translation).cast<float>();
  }
}

void deskew(Features& features, const Eigen::Isometry3d& sweep_motion) {
  for (FeatureCloud* c : {&features.sharp, &features.less_sharp, &features.flat,
                          &features.less_flat, &features.outliers}) {
    deskew(*c, sweep_motion);
  }
}

}  // namespace lidar_slam
