#include "lidar_slam/frontend/elevation_table.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lidar_slam {

std::vector<double> elevation_table(const SensorOptions& sensor) {
  if (!sensor.elevation_table_deg.empty()) return sensor.elevation_table_deg;
  std::vector<double> table(static_cast<std::size_t>(sensor.rows));
  for (int row = 0; row < sensor.rows; ++row) {
    table[static_cast<std::size_t>(row)] =
        sensor.elevation_bottom_deg + row * sensor.elevation_resolution_deg;
  }
  return table;
}

int nearest_row(const std::vector<double>& table_deg, double elevation_deg) {
  if (table_deg.empty()) return -1;
  const std::size_t n = table_deg.size();
  if (n == 1) return 0;
  // Beyond the ends only half a spacing is tolerated: farther means a beam we do not model.
  if (elevation_deg < table_deg[0] - 0.5 * (table_deg[1] - table_deg[0])) return -1;
  if (elevation_deg > table_deg[n - 1] + 0.5 * (table_deg[n - 1] - table_deg[n - 2])) return -1;
  const auto upper = std::lower_bound(table_deg.begin(), table_deg.end(), elevation_deg);
  if (upper == table_deg.begin()) return 0;
  if (upper == table_deg.end()) return static_cast<int>(n - 1);
  const auto lower = upper - 1;
  const bool take_upper = (*upper - elevation_deg) < (elevation_deg - *lower);
  return static_cast<int>((take_upper ? upper : lower) - table_deg.begin());
}

namespace {

constexpr float kTwoPi = 6.28318530717958647692F;

/// Azimuth in [0, 2 pi) measured in the turning direction (+1 counter-clockwise).
float turned(float azimuth_rad, int direction) {
  float a = direction > 0 ? azimuth_rad : -azimuth_rad;
  if (a < 0.F) a += kTwoPi;
  return a;
}

/// Indices where a new sweep starts: the turned azimuth drops by more than half a turn.
std::vector<std::size_t> sweep_starts(const std::vector<float>& azimuth_rad, int direction) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 1; i < azimuth_rad.size(); ++i) {
    if (turned(azimuth_rad[i], direction) - turned(azimuth_rad[i - 1], direction) <
        -0.5F * kTwoPi) {
      starts.push_back(i);
    }
  }
  return starts;
}

double mean_elevation(const std::vector<Point>& points, std::size_t begin, std::size_t end) {
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const Point& p = points[i];
    sum += std::atan2(p.z, std::hypot(p.x, p.y));
  }
  return end > begin ? sum / static_cast<double>(end - begin) : 0.0;
}

}  // namespace

std::vector<std::int16_t> rows_from_scan_order(const std::vector<Point>& points,
                                               const std::vector<float>& azimuth_rad, int rows) {
  if (rows < 2 || points.size() < static_cast<std::size_t>(rows)) return {};
  int direction = +1;
  std::vector<std::size_t> starts = sweep_starts(azimuth_rad, +1);
  std::vector<std::size_t> clockwise = sweep_starts(azimuth_rad, -1);
  if (clockwise.size() > starts.size()) {
    direction = -1;
    starts = std::move(clockwise);
  }
  starts.push_back(points.size());

  // A handful of points after the last wrap is no laser (KITTI frame 42 ends with one point at
  // azimuth 0 exactly): such sweeps get row -1 and are dropped.
  const std::size_t tiny =
      std::max<std::size_t>(2, points.size() / (20 * static_cast<std::size_t>(rows)));
  std::vector<std::size_t> lasers;  // sweep numbers that are real lasers
  for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
    if (starts[k + 1] - starts[k] >= tiny) lasers.push_back(k);
  }
  // Fewer sweeps than rows is a truncated file (KITTI frame 153 lacks its last 11 lasers);
  // fewer than half is not a laser-by-laser cloud at all.
  if (lasers.size() > static_cast<std::size_t>(rows) ||
      lasers.size() * 2 < static_cast<std::size_t>(rows)) {
    return {};
  }
  // Each laser turns from just after the wrap to just before it (the last one may be cut
  // short); a cloud stored row by row but starting elsewhere would split rows in two.
  const float eighth = kTwoPi / 8.F;
  for (std::size_t k = 0; k < lasers.size(); ++k) {
    const std::size_t begin = starts[lasers[k]];
    const std::size_t end = starts[lasers[k] + 1];
    if (turned(azimuth_rad[begin], direction) > eighth) return {};
    if (k + 1 < lasers.size() && turned(azimuth_rad[end - 1], direction) < kTwoPi - eighth) {
      return {};
    }
  }
  const std::size_t first = lasers.front();
  const std::size_t last = lasers.back();
  const bool top_down = mean_elevation(points, starts[first], starts[first + 1]) >
                        mean_elevation(points, starts[last], starts[last + 1]);
  // The file's start is complete, so the first laser is the top (or bottom) row.
  std::vector<std::int16_t> row_of(points.size(), -1);
  for (std::size_t k = 0; k < lasers.size(); ++k) {
    const auto n = static_cast<int>(k);
    const auto row = static_cast<std::int16_t>(top_down ? rows - 1 - n : n);
    for (std::size_t i = starts[lasers[k]]; i < starts[lasers[k] + 1]; ++i) row_of[i] = row;
  }
  return row_of;
}

}  // namespace lidar_slam
