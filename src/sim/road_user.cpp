#include "lidar_slam/sim/road_user.h"

#include <algorithm>
#include <cmath>

#include "lidar_slam/io/labels.h"

namespace lidar_slam::sim {

Eigen::Vector3d Placement::to_body(const Eigen::Vector3d& world, bool translate) const {
  const Eigen::Vector3d rel = translate ? Eigen::Vector3d(world - origin) : world;
  return {cos_yaw * rel.x() + sin_yaw * rel.y(), -sin_yaw * rel.x() + cos_yaw * rel.y(), rel.z()};
}

Eigen::Vector3d Placement::to_world(const Eigen::Vector3d& body) const {
  return origin + Eigen::Vector3d(cos_yaw * body.x() - sin_yaw * body.y(),
                                  sin_yaw * body.x() + cos_yaw * body.y(), body.z());
}

std::pair<std::uint32_t, std::uint32_t> road_user_classes(const std::string& kind) {
  if (kind == "truck") return {label_id::kTruck, label_id::kMovingTruck};
  if (kind == "bus") return {label_id::kBus, label_id::kMovingBus};
  if (kind == "pedestrian") return {label_id::kPerson, label_id::kMovingPerson};
  if (kind == "cyclist") return {label_id::kBicyclist, label_id::kMovingBicyclist};
  return {label_id::kCar, label_id::kMovingCar};
}

RoadUser::RoadUser(const RoadUserSpec& spec, std::size_t instance)
    : spec_(spec), path_(spec.path), body_(&body_of(spec.kind)) {
  const std::uint32_t id = static_cast<std::uint32_t>(instance & 0xFFFFU) << 16U;
  const auto [still, moving] = road_user_classes(spec.kind);
  static_label_ = still | id;
  moving_label_ = moving | id;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const BodyPart& part : body_->parts) {
    parts_.push_back(place_part(part, 0.0, 0.0, 0.0, 0.0, 0));
    const Primitive& p = parts_.back();
    lo = lo.cwiseMin(p.center - Eigen::Vector3d::Constant(p.bound_radius));
    hi = hi.cwiseMax(p.center + Eigen::Vector3d::Constant(p.bound_radius));
  }
  bound_center_ = 0.5 * (lo + hi);
  for (const Primitive& p : parts_) {
    bound_radius_ = std::max(bound_radius_, (p.center - bound_center_).norm() + p.bound_radius);
  }
}

Placement RoadUser::place(double t, const Terrain& terrain) const {
  const double local = spec_.parked ? 0.0 : t - spec_.start;
  const PathPoint p = path_.at(path_.distance_at(local));
  Placement out;
  out.cos_yaw = std::cos(p.heading);
  out.sin_yaw = std::sin(p.heading);
  const double base =
      lowest_ground(terrain, p.xy.x(), p.xy.y(), body_->half_length, body_->half_width, p.heading);
  out.origin = Eigen::Vector3d(p.xy.x(), p.xy.y(), base);
  return out;
}

bool RoadUser::moving_at(double t) const {
  return !spec_.parked && !path_.standing_at(t - spec_.start);
}

std::uint32_t RoadUser::label_at(double t) const {
  return moving_at(t) ? moving_label_ : static_label_;
}

double RoadUser::intersect(const Placement& at, const Eigen::Vector3d& origin,
                           const Eigen::Vector3d& dir, double t_max) const {
  // A rigid move keeps distances along the ray, so the body frame gives the same t.
  const Eigen::Vector3d o = at.to_body(origin);
  const Eigen::Vector3d d = at.to_body(dir, false);
  double best = t_max;
  bool found = false;
  for (const Primitive& p : parts_) {
    const double t = sim::intersect(p, o, d, best);
    if (t > 0.0) {
      best = t;
      found = true;
    }
  }
  return found ? best : -1.0;
}

}  // namespace lidar_slam::sim
