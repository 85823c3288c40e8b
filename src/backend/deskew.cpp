#include "lidar_slam/backend/deskew.h"

#include <cmath>

namespace lidar_slam {

float azimuth_fraction(const Eigen::Vector3f& p) {
  // atan2 is in (-pi, pi]: -pi just past "behind", 0 forward, growing counter-clockwise.
  const float a = std::atan2(p.y(), p.x());
  const float f = (a + static_cast<float>(M_PI)) / static_cast<float>(2.0 * M_PI);
  return f >= 1.F ? 0.F : f;
}

void deskew(FeatureCloud& cloud, const Eigen::Isometry3d& sweep_motion, bool time_from_azimuth) {
  const Eigen::AngleAxisd rotation(sweep_motion.linear());
  const Eigen::Vector3d translation = sweep_motion.translation();
  for (FeaturePoint& f : cloud) {
    const double s = (f.time == 0.F && time_from_azimuth) ? azimuth_fraction(f.p) : f.time;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(s * rotation.angle(), rotation.axis()).toRotationMatrix();
    f.p = (r * f.p.cast<double>() + s * translation).cast<float>();
  }
}

void deskew(Features& features, const Eigen::Isometry3d& sweep_motion, bool time_from_azimuth) {
  for (FeatureCloud* c : {&features.sharp, &features.less_sharp, &features.flat,
                          &features.less_flat, &features.outliers}) {
    deskew(*c, sweep_motion, time_from_azimuth);
  }
}

}  // namespace lidar_slam
