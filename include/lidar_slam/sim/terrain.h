#pragma once
// The ground of a scenario as a heightfield: the procedural height (base, ramps, swells) is
// sampled on a regular grid and interpolated bilinearly, and that interpolant *is* the
// ground, so rays, labels and tests all agree on one height function.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/scenario.h"

namespace lidar_slam::sim {

/// Base height + ramps + swells at (x, y), before gridding.
double procedural_height(const TerrainSpec& spec, double x, double y);

class Terrain {
 public:
  /// Grids the area `margin` metres around the path. A terrain without ramps and swells
  /// stays an exact plane.
  Terrain(const TerrainSpec& spec, const Path& path, double margin);

  double height(double x, double y) const;
  /// SemanticKITTI class of the ground at (x, y): road/sidewalk along the path, else the
  /// terrain's surface class.
  std::uint32_t label(double x, double y) const;
  /// First t in (0, t_max] where origin + t * dir meets the ground, or a negative number.
  /// dir must be a unit vector.
  double intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max) const;

  double min_height() const { return min_h_; }
  double max_height() const { return max_h_; }
  /// Bound on the horizontal gradient (rise over run) of the ground.
  double max_gradient() const { return max_gradient_; }

 private:
  static constexpr int kBlock = 4;   // cells per side of a skip block
  static constexpr int kSuper = 32;  // cells per side of a coarse skip block

  double grid_height(double x, double y) const;
  /// First t in [ta, tb] where the ray meets the bilinear patch of cell (i, j), or -1.
  double cell_root(int i, int j, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double ta,
                   double tb) const;
  std::size_t cell_index(double x, double y) const;

  bool flat_ = true;
  double base_ = 0.0;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 0.5;
  int nx_ = 0, ny_ = 0;
  std::vector<float> heights_;        // nx * ny nodes
  std::vector<std::uint8_t> labels_;  // nx * ny cells (label index into label_ids_)
  std::vector<float> block_max_;      // nbx * nby blocks
  int nbx_ = 0, nby_ = 0;
  std::vector<float> super_max_;  // nsx * nsy coarse blocks
  int nsx_ = 0, nsy_ = 0;
  std::vector<std::uint32_t> label_ids_;
  double min_h_ = 0.0, max_h_ = 0.0, max_gradient_ = 0.0;
};

/// Lowest ground under a footprint (its corners and centre; half sizes along and across a
/// heading of yaw radians): where a solid standing there has its base.
double lowest_ground(const Terrain& terrain, double x, double y, double half_l, double half_w,
                     double yaw);

}  // namespace lidar_slam::sim
