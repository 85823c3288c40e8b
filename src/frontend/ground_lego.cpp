#include <algorithm>
#include <cmath>
#include <vector>

#include "lidar_slam/frontend/ground_methods.h"

namespace lidar_slam {

GroundLabels LegoGroundExtractor::extract(const RangeImage& image) const {
  // LeGO-LOAM's groundMat: 0 untested or not ground, 1 ground, -1 pair could not be tested.
  std::vector<std::int8_t> ground_mat(image.range.size(), 0);
  const int last_pair = std::min(options_.ground_scan_index, image.rows - 1);
  constexpr float kRadToDeg = 57.29577951308232F;
  const auto mount_angle = static_cast<float>(options_.sensor_mount_angle_deg);
  const auto threshold = static_cast<float>(options_.slope_threshold_deg);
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
      const float angle = std::atan2(d.z(), std::hypot(d.x(), d.y())) * kRadToDeg;
      if (std::abs(angle - mount_angle) <= threshold) {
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
