#include <algorithm>
#include <cmath>
#include <vector>

#include "lidar_slam/frontend/ground_methods.h"

namespace lidar_slam {

GroundLabels LegoGroundExtractor::extract(const RangeImage& image) const {
  // LeGO-LOAM's groundMat: 0 untested or not ground, 1 ground, -1 pair could not be tested.
  std::vector<std::int8_t> ground_mat(image.range.size(), 0);
  const int last_pair = std::min(options_.ground_scan_index, image.rows - 1);
  // |atan2(dz, dxy) - mount| <= threshold, tested as dz against tan(bound) * dxy so the hot
  // loop needs no atan2; bounds at or beyond +-90 deg always pass.
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  const double low_deg = options_.sensor_mount_angle_deg - options_.slope_threshold_deg;
  const double high_deg = options_.sensor_mount_angle_deg + options_.slope_threshold_deg;
  const bool no_low = low_deg <= -90.0;
  const bool no_high = high_deg >= 90.0;
  const auto tan_low = static_cast<float>(no_low ? 0.0 : std::tan(low_deg * kDegToRad));
  const auto tan_high = static_cast<float>(no_high ? 0.0 : std::tan(high_deg * kDegToRad));
  for (int col = 0; col < image.cols; ++col) {
    for (int row = 0; row < last_pair; ++row) {
      const int lower = image.index(row, col);
      const int upper = image.index(row + 1, col);
      if (!image.valid(lower) || !image.valid(upper)) {
        // The quirk: this can undo the ground mark the pair below just gave the lower cell.
        ground_mat[static_cast<std::size_t>(lower)] = -1;
        continue;
      }
      const Eigen::Vector3f d = image.point[static_cast<std::size_t>(upper)] -
                                image.point[static_cast<std::size_t>(lower)];
      const float horizontal = std::sqrt(d.x() * d.x() + d.y() * d.y());
      if ((no_low || d.z() >= tan_low * horizontal) &&
          (no_high || d.z() <= tan_high * horizontal)) {
        ground_mat[static_cast<std::size_t>(lower)] = 1;
        ground_mat[static_cast<std::size_t>(upper)] = 1;
      }
    }
  }
  GroundLabels labels = empty_ground_labels(image);
  for (std::size_t cell = 0; cell < ground_mat.size(); ++cell) {
    if (ground_mat[cell] == 1) labels.cells[cell] = GroundLabel::kGround;
  }
  return labels;
}

}  // namespace lidar_slam
