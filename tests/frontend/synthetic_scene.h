#pragma once
// Ray-cast scenes for front-end tests: a spinning LiDAR over a floor with boxes, so the true
// surface behind every range-image cell is known exactly.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/config/sensor_options.h"
#include "lidar_slam/frontend/elevation_table.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam::test {

/// Axis-aligned box in the vehicle frame.
struct Box {
  Eigen::Vector3f min;
  Eigen::Vector3f max;
};

/// A floor at z = 0 of the vehicle frame (when `floor` is set) and some boxes.
struct Scene {
  bool floor = true;
  std::vector<Box> boxes;
};

/// What a ray hit: -1 nothing, 0 the floor, k + 1 box k.
struct Hit {
  float range = std::numeric_limits<float>::infinity();
  int surface = -1;
};

inline std::optional<float> ray_box(const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                                    const Box& box) {
  float near = 0.F;
  float far = std::numeric_limits<float>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-9F) {
      if (o[axis] < box.min[axis] || o[axis] > box.max[axis]) return std::nullopt;
      continue;
    }
    float t0 = (box.min[axis] - o[axis]) / d[axis];
    float t1 = (box.max[axis] - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    near = std::max(near, t0);
    far = std::min(far, t1);
    if (near > far) return std::nullopt;
  }
  return near > 0.F ? std::optional<float>(near) : std::nullopt;
}

inline Hit cast(const Scene& scene, const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
  Hit hit;
  if (scene.floor && d.z() < 0.F) {
    hit.range = -o.z() / d.z();
    hit.surface = 0;
  }
  for (std::size_t k = 0; k < scene.boxes.size(); ++k) {
    const auto t = ray_box(o, d, scene.boxes[k]);
    if (t && *t < hit.range) {
      hit.range = *t;
      hit.surface = static_cast<int>(k) + 1;
    }
  }
  return hit;
}

/// One sweep: a ray per range-image cell centre (sensor-frame beams, mount applied to cast),
/// points returned in the sensor frame with their ring, and per point the surface it hit.
struct SyntheticScan {
  Scan scan;
  std::vector<int> surface;  ///< per point
};

inline SyntheticScan simulate(const SensorOptions& sensor, const Scene& scene,
                              bool with_ring = true) {
  SyntheticScan out;
  out.scan.has_ring = with_ring;
  const std::vector<double> table = elevation_table(sensor);
  const Eigen::Isometry3f mount = mount_transform(sensor.mount);
  constexpr double kPi = 3.14159265358979323846;
  for (int row = 0; row < sensor.rows; ++row) {
    const double elevation = table[static_cast<std::size_t>(row)] * kPi / 180.0;
    for (int col = 0; col < sensor.columns; ++col) {
      const double yaw = (col - sensor.columns / 2) * 2.0 * kPi / sensor.columns;
      const Eigen::Vector3f d_sensor(static_cast<float>(std::cos(elevation) * std::cos(yaw)),
                                     static_cast<float>(std::cos(elevation) * std::sin(yaw)),
                                     static_cast<float>(std::sin(elevation)));
      const Hit hit = cast(scene, mount.translation(), mount.linear() * d_sensor);
      if (hit.surface < 0 || hit.range > sensor.max_range) continue;
      Point p;
      p.x = d_sensor.x() * hit.range;
      p.y = d_sensor.y() * hit.range;
      p.z = d_sensor.z() * hit.range;
      p.ring = with_ring ? static_cast<std::int16_t>(row) : std::int16_t{-1};
      out.scan.points.push_back(p);
      out.surface.push_back(hit.surface);
    }
  }
  return out;
}

/// A VLP-16 at 10 Hz given explicitly (the defaults are `auto`): 16 x 1800, -15 deg + 2 deg
/// steps.
inline SensorOptions vlp16() {
  SensorOptions sensor;
  sensor.name = "VLP-16";
  sensor.rows = 16;
  sensor.columns = 1800;
  sensor.elevation_bottom_deg = -15.0;
  sensor.elevation_resolution_deg = 2.0;
  return sensor;
}

/// A VLP-16 on a mast: 0.7 m above the floor of the vehicle frame.
inline SensorOptions vlp16_on_mast(double pitch_deg = 0.0) {
  SensorOptions sensor = vlp16();
  sensor.mount.z = 0.7;
  sensor.mount.pitch_deg = pitch_deg;
  return sensor;
}

/// A 20 x 12 m room with walls up to 3 m (floor at z = 0) and two boxes: a whole sweep with
/// floor, walls, corners and occlusions, for benchmarks and output-pinning tests.
inline Scene room_scene() {
  Scene scene;
  scene.boxes = {{{-10.F, -6.F, -1.F}, {10.F, -5.9F, 3.F}},  // walls
                 {{-10.F, 5.9F, -1.F}, {10.F, 6.F, 3.F}},   {{9.9F, -6.F, -1.F}, {10.F, 6.F, 3.F}},
                 {{-10.F, -6.F, -1.F}, {-9.9F, 6.F, 3.F}},  {{3.F, 1.F, 0.F}, {4.F, 2.F, 0.8F}},
                 {{-5.F, -3.F, 0.F}, {-3.F, -2.F, 1.5F}}};
  return scene;
}

/// The surface behind each range-image cell (-1 where the cell is empty).
inline std::vector<int> cell_surfaces(const RangeImage& image, const SyntheticScan& s) {
  std::vector<int> out(image.range.size(), -1);
  for (std::size_t cell = 0; cell < out.size(); ++cell) {
    const std::int32_t src = image.source_index[cell];
    if (src >= 0) out[cell] = s.surface[static_cast<std::size_t>(src)];
  }
  return out;
}

}  // namespace lidar_slam::test
