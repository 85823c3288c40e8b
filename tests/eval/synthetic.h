#pragma once
// Synthetic trajectories with known answers, shared by the eval tests.
#include <Eigen/Geometry>
#include <cmath>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/eval/reference.h"

namespace lidar_slam::testing {

/// A drive at `speed` m/s, sampled at 10 Hz from t0: straight for `straight_s` seconds, then a
/// left turn of constant yaw rate, with a gentle climb so that z is exercised too.
inline Trajectory curved_drive(std::size_t frames, double t0 = 100.0, double speed = 5.0,
                               double straight_s = 3.0, double yaw_rate = 0.15) {
  Trajectory out;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  for (std::size_t i = 0; i < frames; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    StampedPose sp;
    sp.stamp = t0 + t;
    sp.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    sp.pose.translation() = p;
    out.push_back(sp);
    if (t >= straight_s) yaw += yaw_rate * 0.1;
    p += 0.1 * speed * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.02);
  }
  return out;
}

/// Straight along x at `speed`, 10 Hz.
inline Trajectory straight_drive(std::size_t frames, double t0 = 0.0, double speed = 5.0) {
  Trajectory out;
  for (std::size_t i = 0; i < frames; ++i) {
    StampedPose sp;
    sp.stamp = t0 + 0.1 * static_cast<double>(i);
    sp.pose.translation() = Eigen::Vector3d(speed * 0.1 * static_cast<double>(i), 0.0, 0.0);
    out.push_back(sp);
  }
  return out;
}

/// `t` applied on the left of every pose: the same trajectory seen from another world frame.
inline Trajectory transformed(const Trajectory& in, const Eigen::Isometry3d& t) {
  Trajectory out = in;
  for (auto& sp : out) sp.pose = t * sp.pose;
  return out;
}

inline Eigen::Isometry3d some_transform() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-0.03, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(120.0, -45.0, 3.0);
  return t;
}

/// Positions only, as an NMEA log would give them.
inline Reference positions_of(const Trajectory& poses) {
  Reference ref = pose_reference(poses, "synthetic.nmea");
  ref.kind = "nmea";
  ref.has_orientation = false;
  for (auto& s : ref.samples) s.orientation = Eigen::Quaterniond::Identity();
  return ref;
}

/// A drive as SLAM would report it: its heading drifts by 1e-4 rad per metre and it climbs 0.2 %
/// too much.
inline Trajectory drifting(const Trajectory& level) {
  Trajectory out = level;
  Eigen::Vector3d p = level.front().pose.translation();
  double s = 0.0;
  for (std::size_t k = 1; k < level.size(); ++k) {
    const Eigen::Vector3d step = level[k].pose.translation() - level[k - 1].pose.translation();
    s += step.norm();
    p += Eigen::AngleAxisd(1e-4 * s, Eigen::Vector3d::UnitZ()) * step +
         Eigen::Vector3d(0.0, 0.0, 0.002 * step.norm());
    out[k].pose.translation() = p;
  }
  return out;
}

}  // namespace lidar_slam::testing
