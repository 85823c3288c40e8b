#include "lidar_slam/report/ground_metrics.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/labels.h"

namespace lidar_slam {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double ratio(std::size_t num, std::size_t den) {
  return den == 0 ? kNaN : static_cast<double>(num) / static_cast<double>(den);
}

/// Running sums for a least-squares plane.
struct PlaneSums {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::size_t n = 0;
  void add(const Eigen::Vector3d& p) {
    sum += p;
    outer.noalias() += p * p.transpose();
    ++n;
  }
  /// Mean and the normal (weakest covariance direction) with its variance along it.
  void solve(Eigen::Vector3d& mean, Eigen::Vector3d& normal, double& variance) const {
    mean = sum / static_cast<double>(n);
    const Eigen::Matrix3d covariance = outer / static_cast<double>(n) - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    normal = solver.eigenvectors().col(0);
    variance = std::max(0.0, solver.eigenvalues()(0));
  }
};

using CellKey = std::pair<long long, long long>;

CellKey cell_of(const Eigen::Vector3f& p, double size) {
  return {static_cast<long long>(std::floor(p.x() / size)),
          static_cast<long long>(std::floor(p.y() / size))};
}

/// RMS distance of the ground points to the plane of their cell, over the cells with at least
/// `min_cell_points` (and 3) points; NaN when there is none.
double plane_noise_rms(const std::map<CellKey, PlaneSums>& planes, int min_cell_points) {
  double squared = 0;
  std::size_t fitted = 0;
  for (const auto& [key, sums] : planes) {
    if (sums.n < static_cast<std::size_t>(std::max(3, min_cell_points))) continue;
    Eigen::Vector3d mean, normal;
    double variance = 0;
    sums.solve(mean, normal, variance);
    // The smallest eigenvalue is the mean squared distance to the fitted plane.
    squared += variance * static_cast<double>(sums.n);
    fitted += sums.n;
  }
  return fitted ? std::sqrt(squared / static_cast<double>(fitted)) : kNaN;
}

/// Ground points more than elevated_height above the local ground level: the 5th-percentile
/// height of all returns in their cell, lowest over the cell and its 8 neighbours. Reorders
/// each cell's `heights`.
std::size_t elevated_points(const RangeImage& image, const GroundLabels& ground,
                            std::map<CellKey, std::vector<float>>& heights,
                            const GeometryScoreOptions& options) {
  std::map<CellKey, float> level;
  for (auto& [key, z] : heights) {
    const auto k = static_cast<std::ptrdiff_t>(static_cast<double>(z.size() - 1) * 0.05);
    std::nth_element(z.begin(), z.begin() + k, z.end());
    level[key] = z[static_cast<std::size_t>(k)];
  }
  std::size_t elevated = 0;
  for (std::size_t cell = 0; cell < ground.cells.size(); ++cell) {
    if (ground.cells[cell] != GroundLabel::kGround) continue;
    const Eigen::Vector3f& p = image.point[cell];
    const CellKey key = cell_of(p, options.cell_size);
    float lowest = std::numeric_limits<float>::infinity();
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = level.find({key.first + dx, key.second + dy});
        if (it != level.end()) lowest = std::min(lowest, it->second);
      }
    }
    if (p.z() > lowest + options.elevated_height) ++elevated;
  }
  return elevated;
}

}  // namespace

void finish_scores(LabelScore& s) {
  s.precision = ratio(s.true_positive, s.true_positive + s.false_positive);
  s.recall = ratio(s.true_positive, s.true_positive + s.false_negative);
  s.f1 = ratio(2 * s.true_positive, 2 * s.true_positive + s.false_positive + s.false_negative);
}

LabelScore score_against_labels(const RangeImage& image, const GroundLabels& ground,
                                const std::vector<std::uint32_t>& labels) {
  LabelScore s;
  for (std::size_t cell = 0; cell < image.source_index.size(); ++cell) {
    const std::int32_t source = image.source_index[cell];
    if (source < 0) continue;
    if (static_cast<std::size_t>(source) >= labels.size()) {
      throw Error(ErrorKind::kInternal, "a range-image cell refers to point " +
                                            std::to_string(source) + " but there are only " +
                                            std::to_string(labels.size()) + " labels");
    }
    const std::uint32_t label = labels[static_cast<std::size_t>(source)];
    const bool truth = is_ground_label(label);
    const bool called = ground.cells[cell] == GroundLabel::kGround;
    if (is_moving_label(label)) {
      ++s.moving;
      if (called) ++s.moving_called_ground;
    }
    if (called && truth) ++s.true_positive;
    if (called && !truth) ++s.false_positive;
    if (!called && truth) ++s.false_negative;
    if (!called && !truth) ++s.true_negative;
  }
  finish_scores(s);
  return s;
}

GeometryScore score_geometry(const RangeImage& image, const GroundLabels& ground,
                             const GeometryScoreOptions& options) {
  GeometryScore score;
  // std::map keeps the cells in a fixed order, so sums (and the output) are reproducible.
  std::map<CellKey, PlaneSums> planes;
  std::map<CellKey, std::vector<float>> heights;
  PlaneSums annulus;
  for (std::size_t cell = 0; cell < ground.cells.size(); ++cell) {
    if (!image.valid(static_cast<int>(cell))) continue;
    const Eigen::Vector3f& p = image.point[cell];
    const CellKey key = cell_of(p, options.cell_size);
    heights[key].push_back(p.z());
    if (ground.cells[cell] != GroundLabel::kGround) continue;
    ++score.ground_points;
    planes[key].add(p.cast<double>());
    const double r = std::hypot(p.x(), p.y());
    if (r >= options.plane_min_range && r <= options.plane_max_range) annulus.add(p.cast<double>());
  }

  score.plane_noise_rms = plane_noise_rms(planes, options.min_cell_points);
  score.elevated_share =
      ratio(elevated_points(image, ground, heights, options), score.ground_points);

  score.plane_height = kNaN;
  if (annulus.n >= 3) {
    Eigen::Vector3d mean, normal;
    double variance = 0;
    annulus.solve(mean, normal, variance);
    if (std::abs(normal.z()) > 1e-6) score.plane_height = normal.dot(mean) / normal.z();
  }
  return score;
}

}  // namespace lidar_slam
