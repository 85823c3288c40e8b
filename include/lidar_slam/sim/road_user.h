#pragma once
// A road user of a scenario: its body, its own route and speeds, and where it is at any
// time. The lidar asks for its placement at each firing's own time, so a moving body's
// points and labels are exact for the instant they were measured.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "lidar_slam/sim/body_shapes.h"
#include "lidar_slam/sim/path.h"
#include "lidar_slam/sim/primitives.h"
#include "lidar_slam/sim/scenario.h"
#include "lidar_slam/sim/terrain.h"

namespace lidar_slam::sim {

/// The body frame in the world: origin (x, y, z) on the ground, turned by a yaw.
struct Placement {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double cos_yaw = 1.0, sin_yaw = 0.0;

  /// A world point (or, with translate false, a direction) in the body frame.
  Eigen::Vector3d to_body(const Eigen::Vector3d& world, bool translate = true) const;
  Eigen::Vector3d to_world(const Eigen::Vector3d& body) const;
};

class RoadUser {
 public:
  /// `instance` (1..65535) goes into the high 16 bits of every label of this road user.
  RoadUser(const RoadUserSpec& spec, std::size_t instance);

  /// Where the body is at sequence time t: on its route at t - start (at the first waypoint
  /// before that, at the last after), facing along it, on the lowest ground under it.
  Placement place(double t, const Terrain& terrain) const;
  /// True while it travels: after start, before the end of its route, not during a wait.
  bool moving_at(double t) const;
  /// SemanticKITTI label at time t: the moving class while moving, else the static class,
  /// with the instance id in the high 16 bits.
  std::uint32_t label_at(double t) const;
  bool parked() const { return spec_.parked; }
  const RoadUserSpec& spec() const { return spec_; }

  /// Entry distance of a world ray into the body placed at `at` (as intersect() in
  /// primitives.h), or a negative number.
  double intersect(const Placement& at, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                   double t_max) const;
  /// A sphere around the whole body, in the body frame.
  const Eigen::Vector3d& bound_center() const { return bound_center_; }
  double bound_radius() const { return bound_radius_; }
  /// The body's solids in its own frame (their label is unused).
  const std::vector<Primitive>& parts() const { return parts_; }

 private:
  RoadUserSpec spec_;
  Path path_;
  const Body* body_;
  std::vector<Primitive> parts_;
  std::uint32_t static_label_ = 0, moving_label_ = 0;
  Eigen::Vector3d bound_center_ = Eigen::Vector3d::Zero();
  double bound_radius_ = 0.0;
};

/// SemanticKITTI classes of a kind: {static, moving}, e.g. car {10, 252}.
std::pair<std::uint32_t, std::uint32_t> road_user_classes(const std::string& kind);

}  // namespace lidar_slam::sim
