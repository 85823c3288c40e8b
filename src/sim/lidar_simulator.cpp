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

void LidarSimulator::collect_candidates(const Eigen::Isometry3d& pose, double inflate_m,
                                        double inflate_rad,
                                        std::vector<std::vector<Candidate>>& per_column) const {
  const int columns = model_.columns;
  const int rows = model_.rows();
  const Eigen::Matrix3d rt = pose.linear().transpose();
  const Eigen::Vector3d origin = pose.translation();
  const double per_rad = columns / (2.0 * M_PI);
  for (std::size_t k = 0; k < world_.primitives.size(); ++k) {
    const Primitive& p = world_.primitives[k];
    const Eigen::Vector3d rel = p.center - origin;
    const double dist = rel.norm();
    const double r = p.bound_radius + inflate_m;
    if (dist - r > spec_.max_range) continue;
    const Eigen::Vector3d c = rt * rel;
    const double rho = std::hypot(c.x(), c.y());
    // Rows: a ray can meet the bounding sphere only within its angular radius of the centre,
    // and the elevation difference never exceeds that angle.
    std::int16_t row_lo = 0, row_hi = static_cast<std::int16_t>(rows - 1);
    if (dist > r) {
      const double el = std::atan2(c.z(), rho);
      const double half = std::asin(r / dist) + inflate_rad;
      while (row_lo < rows && elevations_rad_[row_lo] < el - half) ++row_lo;
      while (row_hi >= 0 && elevations_rad_[row_hi] > el + half) --row_hi;
      if (row_lo > row_hi) continue;
    }
    const Candidate cand{static_cast<std::uint32_t>(k), row_lo, row_hi};
    double half_az = M_PI;
    if (rho > r) half_az = std::asin(r / rho) + inflate_rad;
    if (half_az >= M_PI) {
      for (auto& list : per_column) list.push_back(cand);
      continue;
    }
    // Columns grow as azimuth falls: azimuth a is column (pi - a) * columns / 2pi.
    const double az = std::atan2(c.y(), c.x());
    const int j_lo = static_cast<int>(std::floor((M_PI - (az + half_az)) * per_rad)) - 1;
    const int j_hi = static_cast<int>(std::ceil((M_PI - (az - half_az)) * per_rad)) + 1;
    for (int j = j_lo; j <= j_hi && j - j_lo < columns; ++j) {
      per_column[static_cast<std::size_t>(((j % columns) + columns) % columns)].push_back(cand);
    }
  }
}

LidarFrame LidarSimulator::scan(const PoseAt& sensor_pose, Rng& rng) const {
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
  std::vector<std::vector<Candidate>> per_column(static_cast<std::size_t>(columns));
  collect_candidates(start, inflate_m, inflate_rad, per_column);

  LidarFrame frame;
  frame.points.reserve(directions_.size());
  frame.labels.reserve(directions_.size());
  const Terrain& terrain = world_.terrain;
  for (int j = 0; j < columns; ++j) {
    const double tau = model_.scan_period * j / columns;
    const Eigen::Isometry3d pose = spec_.motion_distortion ? sensor_pose(tau) : start;
    const Eigen::Matrix3d rot = pose.linear();
    const Eigen::Vector3d origin = pose.translation();
    const auto& candidates = per_column[static_cast<std::size_t>(j)];
    for (int i = 0; i < rows; ++i) {
      const Eigen::Vector3d& dir_s = directions_[static_cast<std::size_t>(j) * rows + i];
      const Eigen::Vector3d dir = rot * dir_s;
      double best = spec_.max_range;
      std::uint32_t label = label_id::kUnlabelled;
      bool foliage = false;
      for (const Candidate& cand : candidates) {
        if (i < cand.row_lo || i > cand.row_hi) continue;
        const Primitive& p = world_.primitives[cand.primitive];
        const double t = intersect(p, origin, dir, best);
        if (t > 0.0) {
          best = t;
          label = p.label;
          foliage = p.shape == Shape::kSphere && p.label == label_id::kVegetation;
        }
      }
      const double t_ground = terrain.intersect(origin, dir, best);
      if (t_ground > 0.0) {
        best = t_ground;
        const Eigen::Vector3d hit = origin + t_ground * dir;
        label = terrain.label(hit.x(), hit.y());
        foliage = false;
      }
      if (label == label_id::kUnlabelled || best < spec_.min_range) continue;
      if (spec_.dropout > 0.0 && rng.uniform() < spec_.dropout) continue;
      double range = best + spec_.noise_sigma * rng.normal();
      if (foliage && spec_.foliage_depth > 0.0) range += spec_.foliage_depth * rng.uniform();
      if (range <= 0.0) continue;
      Point pt;
      pt.x = static_cast<float>(dir_s.x() * range);
      pt.y = static_cast<float>(dir_s.y() * range);
      pt.z = static_cast<float>(dir_s.z() * range);
      pt.intensity = reflectance(label);
      pt.time = static_cast<float>(tau);
      pt.ring = static_cast<std::int16_t>(i);
      frame.points.push_back(pt);
      frame.labels.push_back(label);
    }
  }
  return frame;
}

}  // namespace lidar_slam::sim
