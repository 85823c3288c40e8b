#pragma once
// A made-up world of a flat road (ground at z = -1.7 m) and vertical poles, observed from any
// pose as LOAM features with ring numbers, so back-end tests have exact known answers.
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "lidar_slam/backend/pose6.h"
#include "lidar_slam/frontend/features.h"

namespace lidar_slam::testing {

inline Eigen::Isometry3d make_pose(double x, double y, double z, double roll_deg, double pitch_deg,
                                   double yaw_deg) {
  const double d = M_PI / 180.0;
  Pose6 p;
  p << roll_deg * d, pitch_deg * d, yaw_deg * d, x, y, z;
  return to_isometry(p);
}

inline FeaturePoint feature(const Eigen::Vector3d& p, int row, bool ground) {
  FeaturePoint f;
  f.p = p.cast<float>();
  f.row = row;
  f.ground = ground;
  return f;
}

struct SyntheticScene {
  double ground_z = -1.7;
  std::vector<Eigen::Vector2d> poles;

  /// Poles every `spacing` metres along x on both sides, with uneven lateral offsets so yaw
  /// and y are well constrained.
  static SyntheticScene road(double length, double spacing = 6.0) {
    SyntheticScene s;
    int i = 0;
    for (double x = -30.0; x <= length + 30.0; x += spacing, ++i) {
      s.poles.emplace_back(x, 4.0 + (i % 3) * 1.3);
      s.poles.emplace_back(x + spacing / 2, -5.0 - (i % 2) * 1.7);
    }
    return s;
  }

  Features observe(const Eigen::Isometry3d& world_sensor) const {
    const Eigen::Isometry3d to_sensor = world_sensor.inverse();
    const Eigen::Vector3d c = world_sensor.translation();
    Features f;
    // Ground: rings of growing radius, 1 degree apart.
    for (int ring = 0; ring < 12; ++ring) {
      const double r = 4.0 + 1.0 * ring;
      for (int k = 0; k < 360; ++k) {
        const double a = k * M_PI / 180.0;
        const Eigen::Vector3d w(c.x() + r * std::cos(a), c.y() + r * std::sin(a), ground_z);
        const FeaturePoint p = feature(to_sensor * w, ring, true);
        if (k % 12 == 0) f.flat.push_back(p);
        if (k % 2 == 0) f.less_flat.push_back(p);
      }
    }
    // Poles: one point per ring.
    for (const Eigen::Vector2d& pole : poles) {
      if ((pole - c.head<2>()).norm() > 25.0) continue;
      for (int level = 0; level < 16; ++level) {
        const Eigen::Vector3d w(pole.x(), pole.y(), ground_z + 0.3 + 0.15 * level);
        const FeaturePoint p = feature(to_sensor * w, 12 + level, false);
        if (level % 3 == 0) f.sharp.push_back(p);
        f.less_sharp.push_back(p);
      }
    }
    return f;
  }
};

inline double angle_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

}  // namespace lidar_slam::testing
