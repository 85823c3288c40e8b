#pragma once
// A small ray caster for the reliability tests: a VLP-16-like sensor (16 beams from -15 deg
// in 2 deg steps, 1800 columns) moving along x through a scene of planes and boxes, written
// as a folder of KITTI .bin files with times.txt. The tests then damage single frames.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/io/point_cloud_io.h"

namespace lidar_slam::hostile {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNoHit = std::numeric_limits<double>::infinity();

/// An axis-aligned box; the sensor sees its outside (pillars) or its inside (a room).
struct Box {
  Eigen::Vector3d min, max;
};

/// Everything a ray can hit. Planes are horizontal (ground, ceiling) or vertical at constant y
/// (corridor walls), the shapes of the scenes under test.
struct Scene {
  bool ground = true;
  double ground_z = -1.8;  ///< the sensor rides 1.8 m above the ground
  bool ceiling = false;
  double ceiling_z = 1.2;
  std::vector<double> walls_y;  ///< infinite vertical planes y = const
  std::vector<Box> boxes;
};

/// Distance along the unit ray from `o` to the plane coordinate[axis] = value, or kNoHit.
inline double hit_plane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, int axis,
                        double value) {
  if (std::fabs(d[axis]) < 1e-12) return kNoHit;
  const double t = (value - o[axis]) / d[axis];
  return t > 0.0 ? t : kNoHit;
}

/// Slab test: distance to the first face of the box hit from outside, or kNoHit.
inline double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b) {
  double near = -kNoHit, far = kNoHit;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(d[k]) < 1e-12) {
      if (o[k] < b.min[k] || o[k] > b.max[k]) return kNoHit;
      continue;
    }
    double t0 = (b.min[k] - o[k]) / d[k], t1 = (b.max[k] - o[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
  }
  return near <= far && near > 0.0 ? near : kNoHit;
}

inline double cast(const Scene& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t = kNoHit;
  if (s.ground) t = std::min(t, hit_plane(o, d, 2, s.ground_z));
  if (s.ceiling) t = std::min(t, hit_plane(o, d, 2, s.ceiling_z));
  for (const double y : s.walls_y) t = std::min(t, hit_plane(o, d, 1, y));
  for (const Box& b : s.boxes) t = std::min(t, hit_box(o, d, b));
  return t;
}

/// One sweep from the sensor at `position` (level, looking along +x), in the sensor frame.
/// Returns beyond max_range are not returns, as on a real sensor.
inline std::vector<Point> sweep(const Scene& scene, const Eigen::Vector3d& position,
                                double max_range = 100.0) {
  std::vector<Point> points;
  for (int row = 0; row < 16; ++row) {
    const double elevation = (-15.0 + 2.0 * row) * kPi / 180.0;
    for (int col = 0; col < 1800; ++col) {
      const double azimuth = col * 2.0 * kPi / 1800.0;
      const Eigen::Vector3d d(std::cos(elevation) * std::cos(azimuth),
                              std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      const double t = cast(scene, position, d);
      if (!(t < max_range)) continue;
      Point p;
      p.x = static_cast<float>(t * d.x());
      p.y = static_cast<float>(t * d.y());
      p.z = static_cast<float>(t * d.z());
      p.intensity = 0.5F;
      points.push_back(p);
    }
  }
  return points;
}

/// A street: ground, building fronts 8 m to each side and pillars every few metres at
/// irregular spacing, so every direction of motion is observable.
inline Scene street() {
  Scene s;
  s.walls_y = {-8.0, 8.0};
  for (int i = -3; i < 14; ++i) {
    const double x = 6.0 * i + 1.7 * ((i * 7) % 3);
    const double y = (i % 2 == 0 ? 1.0 : -1.0) * (3.5 + 0.8 * ((i * 5) % 4));
    s.boxes.push_back({{x, y, -1.8}, {x + 0.6, y + 0.6, 2.5}});
  }
  return s;
}

struct Sequence {
  std::filesystem::path dir;
  std::vector<std::vector<Point>> frames;
  std::vector<double> times;
};

/// `frames` sweeps `step` metres apart along x, 0.1 s apart from t = 1000 s.
inline Sequence drive(const Scene& scene, int frames, double step) {
  Sequence seq;
  for (int i = 0; i < frames; ++i) {
    seq.frames.push_back(sweep(scene, Eigen::Vector3d(step * i, 0.0, 0.0)));
    seq.times.push_back(1000.0 + 0.1 * i);
  }
  return seq;
}

/// Writes frames/NNNNNN.bin and times.txt (17 significant digits) into dir.
inline void write_sequence(Sequence& seq, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  std::ofstream times(dir / "times.txt");
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.bin", i);
    write_kitti_bin((dir / "frames" / name).string(), seq.frames[i]);
    char line[64];
    std::snprintf(line, sizeof line, "%.17g\n", seq.times[i]);
    times << line;
  }
  seq.dir = dir;
}

/// 20 frames of the street 0.5 m apart, with their ground truth in dir/poses.tum (for the
/// commands that score a run: compare, eval).
inline std::filesystem::path street_sequence(const std::filesystem::path& dir) {
  Sequence seq = drive(street(), 20, 0.5);
  write_sequence(seq, dir);
  std::ofstream gt(dir / "poses.tum");
  for (std::size_t i = 0; i < seq.times.size(); ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g %.17g 0 0 0 0 0 1\n", seq.times[i], 0.5 * i);
    gt << line;
  }
  return dir;
}

}  // namespace lidar_slam::hostile
