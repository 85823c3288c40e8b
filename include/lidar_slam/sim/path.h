#pragma once
// The horizontal route of the vehicle: straight legs joined by circular turns, walked with a
// speed that varies linearly with distance between waypoints.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "lidar_slam/sim/scenario.h"

namespace lidar_slam::sim {

/// A point of the route: position and heading (radians from east towards north).
struct PathPoint {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

class Path {
 public:
  /// Throws an input Error when the waypoints cannot make a path (fewer than two, repeats).
  explicit Path(const PathSpec& spec);

  /// Horizontal length in metres.
  double length() const { return length_; }
  /// Seconds from the first to the last waypoint.
  double duration() const { return times_.back(); }
  /// Distance along the route at time t (clamped to [0, duration]).
  double distance_at(double t) const;
  /// The route point at distance s (clamped to [0, length]).
  PathPoint at(double s) const;
  /// Speed in m/s at distance s.
  double speed_at(double s) const;
  /// Horizontal distance from xy to the nearest point of the route.
  double distance_to(const Eigen::Vector2d& xy) const;
  /// Distance along the route where waypoint i is passed (the middle of its turn).
  double waypoint_distance(std::size_t i) const { return waypoint_s_[i]; }
  /// True while the route is not being walked at time t: before it starts (t <= 0), during a
  /// waypoint's wait, and from the end of the route on.
  bool standing_at(double t) const;

 private:
  struct Piece {
    bool is_arc = false;
    double s0 = 0.0, length = 0.0;
    Eigen::Vector2d start = Eigen::Vector2d::Zero();   ///< line start
    Eigen::Vector2d dir = Eigen::Vector2d::UnitX();    ///< line direction
    Eigen::Vector2d center = Eigen::Vector2d::Zero();  ///< arc centre
    double radius = 0.0, angle0 = 0.0, turn = 0.0;     ///< arc; turn > 0 = to the left
  };
  PathPoint point_on(const Piece& piece, double ds) const;
  void tabulate(const std::vector<WaypointSpec>& waypoints);

  std::vector<Piece> pieces_;
  std::vector<double> waypoint_s_;
  std::vector<double> waypoint_speed_;
  bool constant_acceleration_ = false;             // speed_change: time
  std::vector<std::pair<double, double>> dwells_;  // [from, to) seconds of each wait
  double length_ = 0.0;
  // s(t) sampled every kTimeStep seconds by integrating the speed profile.
  std::vector<double> times_;
  std::vector<double> distances_;
};

}  // namespace lidar_slam::sim
