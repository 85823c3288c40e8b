#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lidar_slam/frontend/ground_methods.h"

namespace lidar_slam {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// std::hypot(d.x(), d.y()) bit for bit (glibc's hypotf is this double square root for finite
/// input, and NaN stays NaN), without the library call: it was 1.4 % of a VLP-16 run.
float horizontal_length(const Eigen::Vector3f& d) {
  const auto x = static_cast<double>(d.x());
  const auto y = static_cast<double>(d.y());
  return static_cast<float>(std::sqrt(x * x + y * y));
}

/// The join tests of one extraction, with the thresholds pre-computed.
class JoinRule {
 public:
  JoinRule(const RangeImage& image, const RefinedGroundOptions& options)
      : image_(image),
        tan_threshold_(static_cast<float>(std::tan(options.angle_threshold_deg * kDegToRad))),
        max_height_step_(static_cast<float>(options.max_height_step)),
        max_row_step_(static_cast<float>(options.max_row_step)),
        tan_wall_(static_cast<float>(std::tan(options.wall_angle_deg * kDegToRad))) {}

  /// The segment between two cells rises less than the angle threshold from the horizontal.
  bool flat(int a, int b) const {
    const Eigen::Vector3f d = point(b) - point(a);
    return std::abs(d.z()) < tan_threshold_ * horizontal_length(d);
  }

  /// Moving up one row: the paper's vertical angle between the two neighbours, and a bounded
  /// height step.
  bool join_vertical(int from, int to) const {
    return std::abs(point(to).z() - point(from).z()) <= max_row_step_ && flat(from, to);
  }

  /// Moving along a row: the height step is small, and the cell stepped onto does not rise
  /// steeply from the cell below it. A ring is level along walls too, so the height step alone
  /// would let the ground leak sideways onto the base ring of every wall; the cell below a
  /// wall's base ring is the floor in front of it.
  bool join_same_row(int from, int to, int row, int col) const {
    // No angle test between the two: neighbours in a row can be millimetres apart, where
    // range noise alone makes any angle.
    if (std::abs(point(to).z() - point(from).z()) > max_height_step_) return false;
    if (row > 0 && image_.valid(image_.index(row - 1, col))) {
      return flat(image_.index(row - 1, col), to);
    }
    return true;
  }

  /// The cell above (next row, same column) rises from this one more steeply than the wall
  /// angle: this cell is the foot of a vertical surface. The lowest centimetres of a wall are
  /// level with the floor in front of it, so every join test from the floor accepts them
  /// (measured on indoor_corridor: 99 % of refined's false ground had such a cell above it);
  /// the beam above, landing on the wall almost straight above, is what tells them apart.
  bool foot_of_wall(int cell, int row, int col) const {
    if (row + 1 >= image_.rows) return false;
    const int above = image_.index(row + 1, col);
    if (!image_.valid(above)) return false;
    const Eigen::Vector3f up = point(above) - point(cell);
    return up.z() > tan_wall_ * horizontal_length(up);
  }

 private:
  const Eigen::Vector3f& point(int cell) const {
    return image_.point[static_cast<std::size_t>(cell)];
  }

  const RangeImage& image_;
  float tan_threshold_;
  float max_height_step_;
  float max_row_step_;
  float tan_wall_;
};

}  // namespace

GroundLabels RefinedGroundExtractor::extract(const RangeImage& image) const {
  GroundLabels labels = empty_ground_labels(image);
  if (image.rows == 0 || image.cols == 0) return labels;
  const JoinRule rule(image, options_);
  const int seed_rows = std::min(
      image.rows, static_cast<int>(std::ceil(image.rows * options_.seed_row_fraction - 1e-9)));
  // Marked when queued, so every cell belongs to one cluster at most (the paper's pseudo-code
  // has no visited mark and would queue cells forever).
  std::vector<std::uint8_t> visited(image.range.size(), 0);
  std::vector<int> cluster;
  cluster.reserve(image.range.size());

  // Seeds nearest first: row 0 before row 1, so clusters grow from near to far.
  for (int seed_row = 0; seed_row < seed_rows; ++seed_row) {
    for (int seed_col = 0; seed_col < image.cols; ++seed_col) {
      const int seed = image.index(seed_row, seed_col);
      if (!image.valid(seed) || visited[static_cast<std::size_t>(seed)]) continue;
      if (rule.foot_of_wall(seed, seed_row, seed_col)) continue;
      visited[static_cast<std::size_t>(seed)] = 1;
      cluster.clear();
      cluster.push_back(seed);
      // The cluster vector doubles as the FIFO queue: cells are appended once and read in order.
      for (std::size_t head = 0; head < cluster.size(); ++head) {
        const int cell = cluster[head];
        const int row = cell / image.cols;
        const int col = cell % image.cols;
        auto try_join = [&](int to_row, int to_col, bool vertical) {
          const int to = image.index(to_row, to_col);
          if (visited[static_cast<std::size_t>(to)] || !image.valid(to)) return;
          // Never ground, whichever neighbour reaches it.
          if (rule.foot_of_wall(to, to_row, to_col)) {
            visited[static_cast<std::size_t>(to)] = 1;
            return;
          }
          const bool joined = vertical ? rule.join_vertical(cell, to)
                                       : rule.join_same_row(cell, to, to_row, to_col);
          if (!joined) return;
          visited[static_cast<std::size_t>(to)] = 1;
          cluster.push_back(to);
        };
        // Up and sideways only, never back down: ground is grown away from the sensor, so a
        // table top seen above the seed rows is never entered from the floor behind it.
        if (row + 1 < image.rows) try_join(row + 1, col, true);
        try_join(row, col == 0 ? image.cols - 1 : col - 1, false);
        try_join(row, col + 1 == image.cols ? 0 : col + 1, false);
      }
      if (cluster.size() > static_cast<std::size_t>(options_.min_cluster_size)) {
        for (int cell : cluster)
          labels.cells[static_cast<std::size_t>(cell)] = GroundLabel::kGround;
      }
    }
  }
  return labels;
}

}  // namespace lidar_slam
