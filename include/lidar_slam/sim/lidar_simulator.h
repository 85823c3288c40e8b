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

  /// The sweep starting at sensor_pose(0), at sequence time t0 (where the road users are).
  /// With motion distortion off only sensor_pose(0) is used; road users are placed at each
  /// firing's own time either way. Noise and dropouts are drawn from rng in firing order.
  LidarFrame scan(const PoseAt& sensor_pose, double t0, Rng& rng) const;

  /// Azimuth (radians, sensor frame) of column j: firings start behind the sensor and turn
  /// clockwise seen from above, like a Velodyne.
  double column_azimuth(int column) const;

 private:
  struct Candidate {
    std::uint32_t primitive;  ///< index into world primitives, or into road users
    std::int16_t row_lo, row_hi;
  };
  using ColumnLists = std::vector<std::vector<Candidate>>;
  /// Enters `index` into the lists of the columns and rows that a sphere (world centre,
  /// radius) can cover, seen from pose.
  void cover(const Eigen::Isometry3d& pose, const Eigen::Vector3d& center, double radius,
             double inflate_rad, std::uint32_t index, ColumnLists& per_column) const;
  /// What one column's rays test: its candidate solids and road users, with the road
  /// users placed at the column's firing time.
  struct ColumnView {
    const std::vector<Candidate>* solids = nullptr;
    const std::vector<Candidate>* users = nullptr;
    std::vector<Placement> placed;  ///< one per entry of users
    double time = 0.0;              ///< sequence seconds of the column's firing
  };
  struct Hit {
    double range = 0.0;  ///< metres along the ray; max_range when nothing was hit
    std::uint32_t label = 0;
    bool foliage = false;  ///< a vegetation sphere, which scatters the return inside it
  };
  /// The nearest surface along one ray: solids, then road users, then the terrain up to it.
  Hit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, int row,
           const ColumnView& column) const;
  void collect_candidates(const Eigen::Isometry3d& pose, double inflate_m, double inflate_rad,
                          ColumnLists& per_column) const;
  /// Road users, each under a sphere that holds it over the whole sweep.
  void collect_road_users(const Eigen::Isometry3d& pose, double t0, double inflate_m,
                          double inflate_rad, ColumnLists& per_column) const;

  const World& world_;
  SensorModel model_;
  SensorSpec spec_;
  std::vector<Eigen::Vector3d> directions_;  // sensor frame, index column * rows + row
  std::vector<double> elevations_rad_;
};

}  // namespace lidar_slam::sim
