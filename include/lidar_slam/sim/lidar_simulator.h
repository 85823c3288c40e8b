#pragma once
// Casts the rays of one sweep into the world. Per sweep, each solid in range is entered
// into the lists of the columns (azimuths) and rows its bounding sphere can cover, so a ray
// tests only the few solids in its direction; the terrain is marched last, up to the
// nearest solid hit.
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/sim/random.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/sensor_model.h"
#include "lidar_slam/sim/world.h"

namespace lidar_slam::sim {

/// One sweep in the sensor frame, in firing order (column by column, lowest beam first),
/// with the class of each point.
struct LidarFrame {
  std::vector<Point> points;
  std::vector<std::uint32_t> labels;
};

class LidarSimulator {
 public:
  LidarSimulator(const World& world, const SensorModel& model, const SensorSpec& spec);

  /// T_world_sensor at `tau` seconds into the sweep.
  using PoseAt = std::function<Eigen::Isometry3d(double tau)>;

  /// The sweep starting at sensor_pose(0). With motion distortion off only sensor_pose(0)
  /// is used. Noise and dropouts are drawn from rng in firing order.
  LidarFrame scan(const PoseAt& sensor_pose, Rng& rng) const;

  /// Azimuth (radians, sensor frame) of column j: firings start behind the sensor and turn
  /// clockwise seen from above, like a Velodyne.
  double column_azimuth(int column) const;

 private:
  struct Candidate {
    std::uint32_t primitive;
    std::int16_t row_lo, row_hi;
  };
  void collect_candidates(const Eigen::Isometry3d& pose, double inflate_m, double inflate_rad,
                          std::vector<std::vector<Candidate>>& per_column) const;

  const World& world_;
  SensorModel model_;
  SensorSpec spec_;
  std::vector<Eigen::Vector3d> directions_;  // sensor frame, index column * rows + row
  std::vector<double> elevations_rad_;
};

}  // namespace lidar_slam::sim
