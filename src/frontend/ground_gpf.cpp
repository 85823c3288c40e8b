#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lidar_slam/frontend/ground_methods.h"

namespace lidar_slam {
namespace {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  // normal . p + offset = 0 on the plane
};

/// Least-squares plane: the normal is the covariance's weakest direction, pointing up.
bool fit_plane(const RangeImage& image, const std::vector<int>& cells, Plane& plane) {
  if (cells.size() < 3) return false;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  for (int cell : cells) {
    const Eigen::Vector3d p = image.point[static_cast<std::size_t>(cell)].cast<double>();
    sum += p;
    outer.noalias() += p * p.transpose();
  }
  const double n = static_cast<double>(cells.size());
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d covariance = outer / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  plane.normal = solver.eigenvectors().col(0);
  // The SVD sign is arbitrary; a downward normal would flip every one-sided test.
  if (plane.normal.z() < 0.0) plane.normal = -plane.normal;
  plane.offset = -plane.normal.dot(mean);
  return true;
}

/// The valid cells in `segments` slices of equal width along x, with inclusive edges, so no
/// point is lost on a boundary. Empty when the image has no valid cell.
std::vector<std::vector<int>> slices_along_x(const RangeImage& image, int segments) {
  std::vector<int> valid;
  valid.reserve(image.range.size());
  float min_x = std::numeric_limits<float>::infinity();
  float max_x = -min_x;
  for (int cell = 0; cell < static_cast<int>(image.range.size()); ++cell) {
    if (!image.valid(cell)) continue;
    valid.push_back(cell);
    min_x = std::min(min_x, image.point[static_cast<std::size_t>(cell)].x());
    max_x = std::max(max_x, image.point[static_cast<std::size_t>(cell)].x());
  }
  if (valid.empty()) return {};
  const float width = (max_x - min_x) / static_cast<float>(segments);
  std::vector<std::vector<int>> slices(static_cast<std::size_t>(segments));
  for (int cell : valid) {
    const float x = image.point[static_cast<std::size_t>(cell)].x();
    int s = width > 0.F ? static_cast<int>((x - min_x) / width) : 0;
    s = std::clamp(s, 0, segments - 1);
    slices[static_cast<std::size_t>(s)].push_back(cell);
  }
  return slices;
}

/// The ground cells of one slice into `ground`: seeds below the lowest point representative
/// plus seed_threshold, then `iterations` plane fits each reclassifying the whole slice.
/// Points below `reflection_z` stay out of the LPR and the seeds.
void slice_ground(const RangeImage& image, const std::vector<int>& cells,
                  const GpfGroundOptions& options, double reflection_z, std::vector<float>& heights,
                  std::vector<int>& ground) {
  ground.clear();
  heights.clear();
  for (int cell : cells) {
    const float z = image.point[static_cast<std::size_t>(cell)].z();
    if (z >= reflection_z) heights.push_back(z);
  }
  if (heights.empty()) return;
  const std::size_t k =
      std::min(heights.size(), static_cast<std::size_t>(std::max(1, options.num_lpr)));
  std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(k - 1),
                   heights.end());
  double lpr = 0.0;
  for (std::size_t i = 0; i < k; ++i) lpr += heights[i];
  lpr /= static_cast<double>(k);

  for (int cell : cells) {
    const float z = image.point[static_cast<std::size_t>(cell)].z();
    if (z >= reflection_z && z < lpr + options.seed_threshold) ground.push_back(cell);
  }
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    Plane plane;
    if (!fit_plane(image, ground, plane)) break;
    ground.clear();
    for (int cell : cells) {
      const Eigen::Vector3d p = image.point[static_cast<std::size_t>(cell)].cast<double>();
      // Two-sided: the reference implementations' one-sided test calls everything below the
      // plane ground.
      if (std::abs(plane.normal.dot(p) + plane.offset) < options.distance_threshold) {
        ground.push_back(cell);
      }
    }
  }
}

}  // namespace

GroundLabels GpfGroundExtractor::extract(const RangeImage& image) const {
  GroundLabels labels = empty_ground_labels(image);
  const std::vector<std::vector<int>> slices =
      slices_along_x(image, std::max(1, options_.segments));
  // Mirror reflections show up far below the ground and would drag the lowest points down.
  const double reflection_z = mount_height_ - 1.5 * options_.sensor_height;
  std::vector<float> heights;
  std::vector<int> ground;
  for (const std::vector<int>& cells : slices) {
    slice_ground(image, cells, options_, reflection_z, heights, ground);
    for (int cell : ground) labels.cells[static_cast<std::size_t>(cell)] = GroundLabel::kGround;
  }
  return labels;
}

}  // namespace lidar_slam
