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

/// Indices where a new sweep starts: the azimuth, unwrapped to [0, 2 pi), jumps by more than
/// half a turn against the running direction. `direction` is +1 for counter-clockwise order.
std::vector<std::size_t> sweep_starts(const std::vector<float>& azimuth_rad, int direction) {
  std::vector<std::size_t> starts{0};
  const float half_turn = 0.5F * kTwoPi;
  float previous = 0.F;
  for (std::size_t i = 0; i < azimuth_rad.size(); ++i) {
    float a = azimuth_rad[i];
    if (a < 0.F) a += kTwoPi;
    if (i > 0 && direction * (a - previous) < -half_turn) starts.push_back(i);
    previous = a;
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
  std::vector<std::size_t> starts;
  for (int direction : {+1, -1}) {
    starts = sweep_starts(azimuth_rad, direction);
    if (starts.size() == static_cast<std::size_t>(rows)) break;
  }
  if (starts.size() != static_cast<std::size_t>(rows)) return {};
  starts.push_back(points.size());
  const bool top_down = mean_elevation(points, starts[0], starts[1]) >
                        mean_elevation(points, starts[starts.size() - 2], starts.back());
  std::vector<std::int16_t> row_of(points.size());
  for (int sweep = 0; sweep < rows; ++sweep) {
    const auto row = static_cast<std::int16_t>(top_down ? rows - 1 - sweep : sweep);
    const std::size_t end = starts[static_cast<std::size_t>(sweep) + 1];
    for (std::size_t i = starts[static_cast<std::size_t>(sweep)]; i < end; ++i) row_of[i] = row;
  }
  return row_of;
}

}  // namespace lidar_slam
