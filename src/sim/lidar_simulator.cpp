#include "lidar_slam/sim/lidar_simulator.h"

#include <algorithm>
#include <cmath>

#include "lidar_slam/io/labels.h"

namespace lidar_slam::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// A plausible reflectance per class, so intensity carries some structure.
float reflectance(std::uint32_t label) {
  switch (label) {
    case label_id::kRoad:
      return 0.08F;
    case label_id::kSidewalk:
      return 0.20F;
    case label_id::kTerrain:
      return 0.25F;
    case label_id::kBuilding:
      return 0.45F;
    case label_id::kVegetation:
      return 0.30F;
    case label_id::kPole:
      return 0.60F;
    case label_id::kCar:
      return 0.70F;
    case label_id::kCeiling:
      return 0.40F;
    case label_id::kTable:
      return 0.35F;
    default:
      return 0.15F;
  }
}

}  // namespace

LidarSimulator::LidarSimulator(const World& world, const SensorModel& model, const SensorSpec& spec)
    : world_(world), model_(model), spec_(spec) {
  const int rows = model_.rows();
  for (double e : model_.elevations_deg) elevations_rad_.push_back(e * kDeg);
  directions_.resize(static_cast<std::size_t>(model_.columns) * rows);
  for (int j = 0; j < model_.columns; ++j) {
    const double az = column_azimuth(j);
    for (int i = 0; i < rows; ++i) {
      const double el = elevations_rad_[i];
      directions_[static_cast<std::size_t>(j) * rows + i] =
          Eigen::Vector3d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    }
  }
}

double LidarSimulator::column_azimuth(int column) const {
  return M_PI - 2.0 * M_PI * column / model_.columns;
}

void LidarSimulator::cover(const Eigen::Isometry3d& pose, const Eigen::Vector3d& center, double r,
                           double inflate_rad, std::uint32_t index, ColumnLists& per_column) const {
  const int columns = model_.columns;
  const int rows = model_.rows();
  const Eigen::Vector3d rel = center - pose.translation();
  const double dist = rel.norm();
  if (dist - r > spec_.max_range) return;
  const Eigen::Vector3d c = pose.linear().transpose() * rel;
  const double rho = std::hypot(c.x(), c.y());
  // Rows: a ray can meet the bounding sphere only within its angular radius of the centre,
  // and the elevation difference never exceeds that angle.
  std::int16_t row_lo = 0, row_hi = static_cast<std::int16_t>(rows - 1);
  if (dist > r) {
    const double el = std::atan2(c.z(), rho);
    const double half = std::asin(r / dist) + inflate_rad;
    while (row_lo < rows && elevations_rad_[row_lo] < el - half) ++row_lo;
    while (row_hi >= 0 && elevations_rad_[row_hi] > el + half) --row_hi;
    if (row_lo > row_hi) return;
  }
  const Candidate cand{index, row_lo, row_hi};
  double half_az = M_PI;
  if (rho > r) half_az = std::asin(r / rho) + inflate_rad;
  if (half_az >= M_PI) {
    for (auto& list : per_column) list.push_back(cand);
    return;
  }
  // Columns grow as azimuth falls: azimuth a is column (pi - a) * columns / 2pi.
  const double per_rad = columns / (2.0 * M_PI);
  const double az = std::atan2(c.y(), c.x());
  const int j_lo = static_cast<int>(std::floor((M_PI - (az + half_az)) * per_rad)) - 1;
  const int j_hi = static_cast<int>(std::ceil((M_PI - (az - half_az)) * per_rad)) + 1;
  for (int j = j_lo; j <= j_hi && j - j_lo < columns; ++j) {
    per_column[static_cast<std::size_t>(((j % columns) + columns) % columns)].push_back(cand);
  }
}

void LidarSimulator::collect_candidates(const Eigen::Isometry3d& pose, double inflate_m,
                                        double inflate_rad, ColumnLists& per_column) const {
  for (std::size_t k = 0; k < world_.primitives.size(); ++k) {
    const Primitive& p = world_.primitives[k];
    cover(pose, p.center, p.bound_radius + inflate_m, inflate_rad, static_cast<std::uint32_t>(k),
          per_column);
  }
}

void LidarSimulator::collect_road_users(const Eigen::Isometry3d& pose, double t0, double inflate_m,
                                        double inflate_rad, ColumnLists& per_column) const {
  const double period = model_.scan_period;
  for (std::size_t k = 0; k < world_.road_users.size(); ++k) {
    const RoadUser& u = world_.road_users[k];
    // The sphere at mid-sweep, grown by how far its centre is at the start and the end; a
    // road user's route bends little in one sweep, and 5 cm covers that.
    auto centre_at = [&](double tau) {
      return u.place(t0 + tau, world_.terrain).to_world(u.bound_center());
    };
    const Eigen::Vector3d mid = centre_at(0.5 * period);
    const double travel =
        std::max((centre_at(0.0) - mid).norm(), (centre_at(period) - mid).norm()) + 0.05;
    cover(pose, mid, u.bound_radius() + travel + inflate_m, inflate_rad,
          static_cast<std::uint32_t>(k), per_column);
  }
}

LidarSimulator::Hit LidarSimulator::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                         int row, const ColumnView& column) const {
  Hit hit;
  hit.range = spec_.max_range;
  for (const Candidate& cand : *column.solids) {
    if (row < cand.row_lo || row > cand.row_hi) continue;
    const Primitive& p = world_.primitives[cand.primitive];
    const double t = intersect(p, origin, dir, hit.range);
    if (t > 0.0) {
      hit.range = t;
      hit.label = p.label;
      hit.foliage = p.shape == Shape::kSphere && p.label == label_id::kVegetation;
    }
  }
  for (std::size_t u = 0; u < column.users->size(); ++u) {
    const Candidate& cand = (*column.users)[u];
    if (row < cand.row_lo || row > cand.row_hi) continue;
    const RoadUser& user = world_.road_users[cand.primitive];
    const double t = user.intersect(column.placed[u], origin, dir, hit.range);
    if (t > 0.0) {
      hit.range = t;
      hit.label = user.label_at(column.time);
      hit.foliage = false;
    }
  }
  const double t_ground = world_.terrain.intersect(origin, dir, hit.range);
  if (t_ground > 0.0) {
    hit.range = t_ground;
    const Eigen::Vector3d at = origin + t_ground * dir;
    hit.label = world_.terrain.label(at.x(), at.y());
    hit.foliage = false;
  }
  return hit;
}

LidarFrame LidarSimulator::scan(const PoseAt& sensor_pose, double t0, Rng& rng) const {
  const int columns = model_.columns;
  const int rows = model_.rows();
  const Eigen::Isometry3d start = sensor_pose(0.0);
  double inflate_m = 0.0, inflate_rad = 0.0;
  if (spec_.motion_distortion) {
    // Cull once for the whole sweep, widened by how far the sensor moves and turns in it.
    const Eigen::Isometry3d end = sensor_pose(model_.scan_period);
    inflate_m = (end.translation() - start.translation()).norm();
    inflate_rad = Eigen::AngleAxisd(start.linear().transpose() * end.linear()).angle();
  }
  ColumnLists per_column(static_cast<std::size_t>(columns));
  collect_candidates(start, inflate_m, inflate_rad, per_column);
  ColumnLists users_per_column(static_cast<std::size_t>(columns));
  collect_road_users(start, t0, inflate_m, inflate_rad, users_per_column);

  LidarFrame frame;
  frame.points.reserve(directions_.size());
  frame.labels.reserve(directions_.size());
  ColumnView column;
  for (int j = 0; j < columns; ++j) {
    const double tau = model_.scan_period * j / columns;
    const Eigen::Isometry3d pose = spec_.motion_distortion ? sensor_pose(tau) : start;
    column.solids = &per_column[static_cast<std::size_t>(j)];
    column.users = &users_per_column[static_cast<std::size_t>(j)];
    // Every firing of a column has the column's time: road users are placed there.
    column.time = t0 + tau;
    column.placed.clear();
    for (const Candidate& cand : *column.users) {
      column.placed.push_back(world_.road_users[cand.primitive].place(column.time, world_.terrain));
    }
    for (int i = 0; i < rows; ++i) {
      const Eigen::Vector3d& dir_s = directions_[static_cast<std::size_t>(j) * rows + i];
      const Hit hit = cast(pose.translation(), pose.linear() * dir_s, i, column);
      if (hit.label == label_id::kUnlabelled || hit.range < spec_.min_range) continue;
      if (spec_.dropout > 0.0 && rng.uniform() < spec_.dropout) continue;
      double range = hit.range + spec_.noise_sigma * rng.normal();
      if (hit.foliage && spec_.foliage_depth > 0.0) range += spec_.foliage_depth * rng.uniform();
      if (range <= 0.0) continue;
      Point pt;
      pt.x = static_cast<float>(dir_s.x() * range);
      pt.y = static_cast<float>(dir_s.y() * range);
      pt.z = static_cast<float>(dir_s.z() * range);
      pt.intensity = reflectance(hit.label & 0xFFFFU);
      pt.time = static_cast<float>(tau);
      pt.ring = static_cast<std::int16_t>(i);
      frame.points.push_back(pt);
      frame.labels.push_back(hit.label);
    }
  }
  return frame;
}

}  // namespace lidar_slam::sim
