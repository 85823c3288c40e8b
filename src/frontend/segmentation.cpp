#include "lidar_slam/frontend/segmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace lidar_slam {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// LeGO-LOAM's join test beta > theta with beta = atan2(d2 sin a, d1 - d2 cos a), compared
/// through tangents so the BFS needs no atan2 per neighbour.
class BetaTest {
 public:
  BetaTest(double theta_deg) : theta_below_right_angle_(theta_deg < 90.0) {
    tan_theta_ = static_cast<float>(std::tan(theta_deg * kDegToRad));
  }
  bool joins(float range_a, float range_b, float sin_alpha, float cos_alpha) const {
    const float d1 = std::max(range_a, range_b);
    const float d2 = std::min(range_a, range_b);
    const float across = d2 * sin_alpha;
    const float along = d1 - d2 * cos_alpha;
    if (along <= 0.F) return along < 0.F || theta_below_right_angle_;  // beta >= 90 deg
    return across > tan_theta_ * along;
  }

 private:
  bool theta_below_right_angle_;
  float tan_theta_ = 0.F;
};

struct Step {
  float sin_alpha = 0.F;
  float cos_alpha = 0.F;
};

/// Angular steps between neighbours: the column spacing, and per pair of rows the spacing of
/// their nominal elevations (LeGO's constant ang_res_y when the table is linear).
struct JoinSteps {
  Step horizontal;
  std::vector<Step> vertical;  ///< [row]: between row and row + 1
};

JoinSteps join_steps(const RangeImage& image) {
  JoinSteps steps;
  const double alpha_x = 2.0 * 3.14159265358979323846 / image.cols;
  steps.horizontal = {static_cast<float>(std::sin(alpha_x)), static_cast<float>(std::cos(alpha_x))};
  steps.vertical.resize(static_cast<std::size_t>(std::max(image.rows - 1, 0)));
  for (int row = 0; row + 1 < image.rows; ++row) {
    const double alpha_y = (image.row_elevation_deg[static_cast<std::size_t>(row) + 1] -
                            image.row_elevation_deg[static_cast<std::size_t>(row)]) *
                           kDegToRad;
    steps.vertical[static_cast<std::size_t>(row)] = {static_cast<float>(std::sin(alpha_y)),
                                                     static_cast<float>(std::cos(alpha_y))};
  }
  return steps;
}

bool is_ground(const GroundLabels& ground, int cell) {
  return ground.cells[static_cast<std::size_t>(cell)] == GroundLabel::kGround;
}

/// Grows the segment of `seed` by BFS (4-neighbours, columns wrap) into `queue`, labelling
/// its cells `label_value`; returns how many rows its joined cells lie in (LeGO's
/// lineCountFlag: the seed itself flags no row).
int grow_segment(const RangeImage& image, const JoinSteps& steps, const BetaTest& beta, int seed,
                 int label_value, std::vector<int>& labels, std::vector<int>& queue,
                 std::vector<std::uint8_t>& row_flag) {
  const int rows = image.rows;
  const int cols = image.cols;
  queue.clear();
  std::fill(row_flag.begin(), row_flag.end(), 0);
  queue.push_back(seed);
  labels[static_cast<std::size_t>(seed)] = label_value;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int cell = queue[head];
    const int row = cell / cols;
    const int col = cell % cols;
    const float range = image.range[static_cast<std::size_t>(cell)];
    auto visit = [&](int to_row, int to_col, const Step& step) {
      const int to = to_row * cols + to_col;
      int& label = labels[static_cast<std::size_t>(to)];
      if (label != segment_label::kUnlabelled) return;
      if (!beta.joins(range, image.range[static_cast<std::size_t>(to)], step.sin_alpha,
                      step.cos_alpha)) {
        return;
      }
      label = label_value;
      row_flag[static_cast<std::size_t>(to_row)] = 1;
      queue.push_back(to);
    };
    if (row > 0) visit(row - 1, col, steps.vertical[static_cast<std::size_t>(row) - 1]);
    if (row + 1 < rows) visit(row + 1, col, steps.vertical[static_cast<std::size_t>(row)]);
    visit(row, col == 0 ? cols - 1 : col - 1, steps.horizontal);
    visit(row, col + 1 == cols ? 0 : col + 1, steps.horizontal);
  }
  int lines = 0;
  for (std::uint8_t flag : row_flag) lines += flag;
  return lines;
}

/// Labels every unlabelled cell with its segment; segments too small to keep become outliers.
void label_segments(const RangeImage& image, const SegmentationOptions& options,
                    std::vector<int>& labels, std::vector<int>& queue) {
  const JoinSteps steps = join_steps(image);
  const BetaTest beta(options.theta_deg);
  queue.reserve(image.range.size());
  std::vector<std::uint8_t> row_flag(static_cast<std::size_t>(image.rows));
  int next_label = 1;
  for (int seed = 0; seed < static_cast<int>(image.range.size()); ++seed) {
    if (labels[static_cast<std::size_t>(seed)] != segment_label::kUnlabelled) continue;
    const int lines = grow_segment(image, steps, beta, seed, next_label, labels, queue, row_flag);
    const int size = static_cast<int>(queue.size());
    const bool keep = size >= options.large_segment_size ||
                      (size >= options.valid_point_num && lines >= options.valid_line_num);
    if (keep) {
      ++next_label;
    } else {
      for (int cell : queue) labels[static_cast<std::size_t>(cell)] = segment_label::kOutlier;
    }
  }
}

/// The segmented cloud, row by row; ground thinned to every 5th column plus the seam.
void collect_cloud(const RangeImage& image, const GroundLabels& ground, int ground_scan_index,
                   SegmentedCloud& out) {
  const int rows = image.rows;
  const int cols = image.cols;
  out.start_ring_index.assign(static_cast<std::size_t>(rows), 0);
  out.end_ring_index.assign(static_cast<std::size_t>(rows), 0);
  out.points.clear();
  out.outlier_cells.clear();
  int size = 0;
  for (int row = 0; row < rows; ++row) {
    out.start_ring_index[static_cast<std::size_t>(row)] = size - 1 + 5;
    for (int col = 0; col < cols; ++col) {
      const int cell = row * cols + col;
      const int label = out.labels[static_cast<std::size_t>(cell)];
      const bool ground_cell = is_ground(ground, cell);
      if (label <= 0 && !ground_cell) continue;
      if (label == segment_label::kOutlier) {
        if (row > ground_scan_index && col % 5 == 0) out.outlier_cells.push_back(cell);
        continue;
      }
      if (ground_cell && col % 5 != 0 && col > 5 && col < cols - 5) continue;
      // Written field by field into place: a point built on the stack and copied in was
      // read back with a load wider than its stores, which stalled on store forwarding.
      SegmentedPoint& p = out.points.emplace_back();
      p.cell = cell;
      p.row = row;
      p.col = col;
      p.range = image.range[static_cast<std::size_t>(cell)];
      p.ground = ground_cell;
      ++size;
    }
    out.end_ring_index[static_cast<std::size_t>(row)] = size - 1 - 5;
  }
}

}  // namespace

SegmentedCloud segment_image(const RangeImage& image, const GroundLabels& ground,
                             const SegmentationOptions& options, int ground_scan_index) {
  SegmentedCloud out;
  std::vector<int> queue;
  segment_image(image, ground, options, ground_scan_index, out, queue);
  return out;
}

void segment_image(const RangeImage& image, const GroundLabels& ground,
                   const SegmentationOptions& options, int ground_scan_index, SegmentedCloud& out,
                   std::vector<int>& queue) {
  out.labels.assign(image.range.size(), segment_label::kUnlabelled);
  for (int cell = 0; cell < static_cast<int>(image.range.size()); ++cell) {
    if (is_ground(ground, cell) || !image.valid(cell)) {
      out.labels[static_cast<std::size_t>(cell)] = segment_label::kGroundOrEmpty;
    }
  }
  label_segments(image, options, out.labels, queue);
  collect_cloud(image, ground, ground_scan_index, out);
}

}  // namespace lidar_slam
