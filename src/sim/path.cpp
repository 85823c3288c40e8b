#include "lidar_slam/sim/path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lidar_slam/common/error.h"

namespace lidar_slam::sim {
namespace {

constexpr double kTimeStep = 0.002;  // seconds; s(t) integration step
constexpr double kMinSpeed = 0.05;   // m/s; keeps a zero-speed waypoint from stalling time

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

Path::Path(const PathSpec& spec) {
  const auto& wps = spec.waypoints;
  if (wps.size() < 2) throw_input_error("", -1, "path.waypoints needs at least two points");
  std::vector<Eigen::Vector2d> p;
  for (const auto& w : wps) p.emplace_back(w.x, w.y);
  for (std::size_t i = 1; i < p.size(); ++i) {
    if ((p[i] - p[i - 1]).norm() < 1e-6) {
      throw_input_error("", -1,
                        "path.waypoints[" + std::to_string(i) + "] repeats the previous point");
    }
  }
  // Tangent length of the turn at each inner waypoint, limited so that neighbouring turns
  // never use more than half of a leg each.
  const std::size_t n = p.size();
  std::vector<double> tangent(n, 0.0), radius(n, 0.0), turn(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = (p[i] - p[i - 1]).normalized();
    const Eigen::Vector2d b = (p[i + 1] - p[i]).normalized();
    turn[i] = std::atan2(cross(a, b), a.dot(b));
    if (spec.turn_radius <= 0.0 || std::abs(turn[i]) < 1e-9) continue;
    const double half_leg = 0.5 * std::min((p[i] - p[i - 1]).norm(), (p[i + 1] - p[i]).norm());
    const double tan_half = std::tan(std::abs(turn[i]) / 2.0);
    tangent[i] = std::min(spec.turn_radius * tan_half, half_leg);
    radius[i] = tangent[i] / tan_half;
  }
  double s = 0.0;
  Eigen::Vector2d cursor = p[0];
  waypoint_s_.push_back(0.0);
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d dir = (p[i] - p[i - 1]).normalized();
    const Eigen::Vector2d line_end = p[i] - dir * tangent[i];
    Piece line;
    line.s0 = s;
    line.start = cursor;
    line.dir = dir;
    line.length = (line_end - cursor).norm();
    pieces_.push_back(line);
    s += line.length;
    if (i + 1 < n && radius[i] > 0.0) {
      Piece arc;
      arc.is_arc = true;
      arc.s0 = s;
      arc.radius = radius[i];
      arc.turn = turn[i];
      const Eigen::Vector2d left(-dir.y(), dir.x());
      const double side = turn[i] > 0.0 ? 1.0 : -1.0;
      arc.center = line_end + side * radius[i] * left;
      const Eigen::Vector2d from_center = line_end - arc.center;
      arc.angle0 = std::atan2(from_center.y(), from_center.x());
      arc.length = radius[i] * std::abs(turn[i]);
      pieces_.push_back(arc);
      waypoint_s_.push_back(s + arc.length / 2.0);
      s += arc.length;
      const Eigen::Vector2d next_dir = (p[i + 1] - p[i]).normalized();
      cursor = p[i] + next_dir * tangent[i];
    } else {
      waypoint_s_.push_back(s);
      cursor = p[i];
    }
  }
  length_ = s;
  for (const auto& w : wps) waypoint_speed_.push_back(w.speed >= 0.0 ? w.speed : spec.speed);
  constant_acceleration_ = spec.speed_change == "time";
  tabulate(wps);
}

void Path::tabulate(const std::vector<WaypointSpec>& wps) {
  // s(t): midpoint integration of ds/dt = v(s), fine enough that the tabulated motion is the
  // ground truth to well below a millimetre. The march stops exactly at each waypoint with a
  // wait, which is two samples at the same distance; elsewhere it runs straight through, so
  // paths without waits tabulate as they always did.
  double t = 0.0;
  double dist = 0.0;
  times_.push_back(0.0);
  distances_.push_back(0.0);
  auto dwell = [&](std::size_t i) {
    if (wps[i].wait <= 0.0) return;
    dwells_.push_back({t, t + wps[i].wait});
    t += wps[i].wait;
    times_.push_back(t);
    distances_.push_back(dist);
  };
  dwell(0);
  for (std::size_t i = 1; i < wps.size(); ++i) {
    const bool last = i + 1 == wps.size();
    if (!last && wps[i].wait <= 0.0) continue;
    const double target = last ? length_ : waypoint_s_[i];
    while (dist < target) {
      const double v_mid = speed_at(dist + 0.5 * kTimeStep * speed_at(dist));
      const double next = dist + kTimeStep * v_mid;
      if (next >= target) {
        t += kTimeStep * (target - dist) / (next - dist);
        dist = target;
      } else {
        t += kTimeStep;
        dist = next;
      }
      times_.push_back(t);
      distances_.push_back(dist);
    }
    dwell(i);
  }
}

bool Path::standing_at(double t) const {
  if (t <= 0.0 || t >= times_.back()) return true;
  for (const auto& [from, to] : dwells_) {
    if (t >= from && t < to) return true;
  }
  return false;
}

double Path::speed_at(double s) const {
  s = std::clamp(s, 0.0, length_);
  const auto it = std::upper_bound(waypoint_s_.begin(), waypoint_s_.end(), s);
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - waypoint_s_.begin(), 1)) - 1,
      waypoint_s_.size() - 2);
  const double span = waypoint_s_[i + 1] - waypoint_s_[i];
  const double f = span > 0.0 ? std::clamp((s - waypoint_s_[i]) / span, 0.0, 1.0) : 0.0;
  const double v0 = waypoint_speed_[i], v1 = waypoint_speed_[i + 1];
  // Constant acceleration makes v^2 linear in distance.
  const double v =
      constant_acceleration_ ? std::sqrt(v0 * v0 + f * (v1 * v1 - v0 * v0)) : v0 + f * (v1 - v0);
  return std::max(v, kMinSpeed);
}

double Path::distance_at(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= times_.back()) return length_;
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double f = (t - times_[i]) / (times_[i + 1] - times_[i]);
  return distances_[i] + f * (distances_[i + 1] - distances_[i]);
}

PathPoint Path::point_on(const Piece& piece, double ds) const {
  PathPoint out;
  if (!piece.is_arc) {
    out.xy = piece.start + ds * piece.dir;
    out.heading = std::atan2(piece.dir.y(), piece.dir.x());
    return out;
  }
  const double side = piece.turn > 0.0 ? 1.0 : -1.0;
  const double angle = piece.angle0 + side * ds / piece.radius;
  out.xy = piece.center + piece.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  out.heading = angle + side * M_PI / 2.0;
  return out;
}

PathPoint Path::at(double s) const {
  s = std::clamp(s, 0.0, length_);
  std::size_t i = 0;
  while (i + 1 < pieces_.size() && s >= pieces_[i + 1].s0) ++i;
  const Piece& piece = pieces_[i];
  return point_on(piece, std::min(s - piece.s0, piece.length));
}

double Path::distance_to(const Eigen::Vector2d& xy) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Piece& piece : pieces_) {
    if (!piece.is_arc) {
      const double u = std::clamp((xy - piece.start).dot(piece.dir), 0.0, piece.length);
      best = std::min(best, (xy - (piece.start + u * piece.dir)).norm());
      continue;
    }
    // Nearest point on the arc: the radial projection if it falls inside the arc's sweep,
    // else one of the two ends.
    const Eigen::Vector2d rel = xy - piece.center;
    const double side = piece.turn > 0.0 ? 1.0 : -1.0;
    double swept = side * (std::atan2(rel.y(), rel.x()) - piece.angle0);
    swept = std::remainder(swept, 2.0 * M_PI);
    if (swept < 0.0) swept += 2.0 * M_PI;
    if (swept <= std::abs(piece.turn)) {
      best = std::min(best, std::abs(rel.norm() - piece.radius));
    }
    best = std::min(best, (xy - point_on(piece, 0.0).xy).norm());
    best = std::min(best, (xy - point_on(piece, piece.length).xy).norm());
  }
  return best;
}

}  // namespace lidar_slam::sim
