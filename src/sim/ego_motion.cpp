#include "lidar_slam/sim/ego_motion.h"

#include <cmath>

namespace lidar_slam::sim {

Eigen::Isometry3d extrinsic_transform(const ExtrinsicOptions& e) {
  constexpr double kDeg = M_PI / 180.0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(e.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(e.pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(e.roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(e.x, e.y, e.z);
  return t;
}

Eigen::Isometry3d EgoMotion::vehicle_pose(double t) const {
  const PathPoint p = path_.at(path_.distance_at(t));
  const Eigen::Vector2d fwd(std::cos(p.heading), std::sin(p.heading));
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  // The body rests on its four wheel contacts: forward and left axes follow the ground
  // between front and rear axles and between left and right wheels.
  auto ground = [&](double along, double across) {
    const Eigen::Vector2d q = p.xy + along * fwd + across * left;
    return Eigen::Vector3d(q.x(), q.y(), terrain_.height(q.x(), q.y()));
  };
  const double hl = vehicle_.wheelbase / 2.0, hw = vehicle_.track / 2.0;
  const Eigen::Vector3d fl = ground(hl, hw), fr = ground(hl, -hw);
  const Eigen::Vector3d rl = ground(-hl, hw), rr = ground(-hl, -hw);
  const Eigen::Vector3d x_axis = (0.5 * (fl + fr) - 0.5 * (rl + rr)).normalized();
  const Eigen::Vector3d y_raw = (0.5 * (fl + rl) - 0.5 * (fr + rr)).normalized();
  const Eigen::Vector3d z_axis = x_axis.cross(y_raw).normalized();
  const Eigen::Vector3d y_axis = z_axis.cross(x_axis);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x_axis;
  pose.linear().col(1) = y_axis;
  pose.linear().col(2) = z_axis;
  // Origin on the ground below the body centre (mean of the contacts, so the body plane
  // passes through it).
  pose.translation() = Eigen::Vector3d(p.xy.x(), p.xy.y(), 0.25 * (fl + fr + rl + rr).z());
  return pose;
}

}  // namespace lidar_slam::sim
