#include "lidar_slam/frontend/elevation_table.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lidar_slam {

std::vector<double> elevation_table(const SensorOptions& sensor) {
  if (!sensor.elevation_table_deg.empty()) return sensor.elevation_table_deg;
  if (std::isnan(sensor.elevation_bottom_deg) || sensor.rows < 1) return {};  // auto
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

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// What projection computes: the nearest row of the float elevation, in degrees.
int row_of(const std::vector<double>& table_deg, float elevation_rad) {
  return nearest_row(table_deg, elevation_rad * kRadToDeg);
}

/// Floats in their numeric order as unsigned integers, and back.
std::uint32_t ordered(float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return (bits & 0x80000000U) != 0 ? ~bits : bits | 0x80000000U;
}

float from_ordered(std::uint32_t key) {
  const std::uint32_t bits = (key & 0x80000000U) != 0 ? key & 0x7FFFFFFFU : ~key;
  float f = 0.F;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

/// The smallest float in (below, above] where `reached` holds, given that it fails at `below`,
/// holds at `above` and changes once in between: bisection over the floats themselves, so the
/// boundary is exact (a float-by-float walk near 0 would cross billions of tiny floats).
template <class Predicate>
float first_float_where(float below, float above, Predicate reached) {
  std::uint32_t low = ordered(below);
  std::uint32_t high = ordered(above);
  while (high - low > 1) {
    const std::uint32_t mid = low + (high - low) / 2;
    if (reached(from_ordered(mid))) {
      high = mid;
    } else {
      low = mid;
    }
  }
  return from_ordered(high);
}

}  // namespace

ElevationRows::ElevationRows(const std::vector<double>& table_deg) : table_deg_(table_deg) {
  const std::size_t n = table_deg.size();
  for (std::size_t k = 1; k < n; ++k) sorted_ = sorted_ && table_deg[k] > table_deg[k - 1];
  if (n < 2 || !sorted_) {
    sorted_ = false;
    return;
  }
  const double half_low = 0.5 * (table_deg[1] - table_deg[0]);
  const double half_high = 0.5 * (table_deg[n - 1] - table_deg[n - 2]);
  auto rad = [](double deg) { return static_cast<float>(deg / kRadToDeg); };
  // row_of is -1 below the lowest row, then non-decreasing, then -1 above the highest row;
  // each bracket below holds exactly one change (row centres are inside their own row).
  boundary_.push_back(first_float_where(rad(table_deg[0] - 2.0 * half_low), rad(table_deg[0]),
                                        [&](float a) { return row_of(table_deg, a) >= 0; }));
  for (std::size_t k = 1; k < n; ++k) {
    const int row = static_cast<int>(k);
    boundary_.push_back(first_float_where(rad(table_deg[k - 1]), rad(table_deg[k]),
                                          [&](float a) { return row_of(table_deg, a) >= row; }));
  }
  boundary_.push_back(first_float_where(rad(table_deg[n - 1]),
                                        rad(table_deg[n - 1] + 2.0 * half_high),
                                        [&](float a) { return row_of(table_deg, a) == -1; }));
  const float low = boundary_.front();
  const float high = boundary_.back();
  constexpr double kMargin = 1e-5;  // rad; atan2f is within a few 1e-7 rad
  constexpr double kRightAngle = 1.5707963267948966;
  if (std::abs(low) + kMargin >= kRightAngle || std::abs(high) + kMargin >= kRightAngle) {
    sorted_ = false;  // tangents would wrap: angles only
    return;
  }
  for (float b : boundary_) {
    tan_low_.push_back(std::tan(static_cast<double>(b) - kMargin));
    tan_high_.push_back(std::tan(static_cast<double>(b) + kMargin));
  }
  build_slope_bins();
}

int ElevationRows::row_of_slope(double slope) const {
  const auto passed = static_cast<std::size_t>(
      std::upper_bound(tan_high_.begin(), tan_high_.end(), slope) - tan_high_.begin());
  // Clear of the next boundary too: the slope alone decides.
  if (passed == tan_low_.size() || slope < tan_low_[passed]) {
    return passed >= 1 && passed < boundary_.size() ? static_cast<int>(passed) - 1 : -1;
  }
  return kNeedsAngle;
}

void ElevationRows::build_slope_bins() {
  // Equal bins over the slopes of the rows; a bin gets the row_of_slope of its middle when
  // no tangent of a boundary lies in it or within a margin of it (the margin covers the
  // rounding of the bin index computed in row()), which is then that of every slope in it.
  bins_low_ = tan_low_.front();
  const double high = tan_high_.back();
  const double width = (high - bins_low_) / kSlopeBins;
  if (!(width > 0.0) || !std::isfinite(width)) return;
  bins_scale_ = 1.0 / width;
  const double margin = 1e-9 * (high - bins_low_);
  bins_.assign(kSlopeBins, kNeedsAngle);
  for (int b = 0; b < kSlopeBins; ++b) {
    const double lo = bins_low_ + b * width - margin;
    const double hi = bins_low_ + (b + 1) * width + margin;
    const auto inside = [&](const std::vector<double>& tangents) {
      const auto first = std::lower_bound(tangents.begin(), tangents.end(), lo);
      return first != tangents.end() && *first <= hi;
    };
    if (inside(tan_low_) || inside(tan_high_)) continue;
    bins_[static_cast<std::size_t>(b)] =
        static_cast<std::int16_t>(row_of_slope(bins_low_ + (b + 0.5) * width));
  }
}

int ElevationRows::row_of_angle(float elevation_rad) const {
  const auto passed = static_cast<int>(
      std::upper_bound(boundary_.begin(), boundary_.end(), elevation_rad) - boundary_.begin());
  return passed >= 1 && passed < static_cast<int>(boundary_.size()) ? passed - 1 : -1;
}

int ElevationRows::row(float z, float horizontal) const {
  if (!sorted_) return row_of(table_deg_, std::atan2(z, horizontal));
  if (horizontal > 0.F) {
    const double slope = static_cast<double>(z) / static_cast<double>(horizontal);
    // Most returns: one bin lookup instead of a binary search over the tangents.
    const double bin = (slope - bins_low_) * bins_scale_;
    if (bin >= 0.0 && bin < static_cast<double>(bins_.size())) {
      const int row = bins_[static_cast<std::size_t>(bin)];
      if (row != kNeedsAngle) return row;
    }
    const int row = row_of_slope(slope);
    if (row != kNeedsAngle) return row;
  }
  return row_of_angle(std::atan2(z, horizontal));
}

namespace {

constexpr float kTwoPi = 6.28318530717958647692F;

/// Azimuth in [0, 2 pi) measured in the turning direction (+1 counter-clockwise).
float turned(float azimuth_rad, int direction) {
  float a = direction > 0 ? azimuth_rad : -azimuth_rad;
  if (a < 0.F) a += kTwoPi;
  return a;
}

/// Indices where a new sweep starts, turning counter-clockwise and clockwise: the turned
/// azimuth drops by more than half a turn. One pass for both, each azimuth turned once per
/// direction (this runs on every scan without a ring field).
struct SweepStarts {
  std::vector<std::size_t> counter_clockwise{0};
  std::vector<std::size_t> clockwise{0};
};

SweepStarts sweep_starts(const std::vector<float>& azimuth_rad) {
  SweepStarts starts;
  if (azimuth_rad.empty()) return starts;
  float previous_ccw = turned(azimuth_rad[0], +1);
  float previous_cw = turned(azimuth_rad[0], -1);
  for (std::size_t i = 1; i < azimuth_rad.size(); ++i) {
    const float ccw = turned(azimuth_rad[i], +1);
    const float cw = turned(azimuth_rad[i], -1);
    if (ccw - previous_ccw < -0.5F * kTwoPi) starts.counter_clockwise.push_back(i);
    if (cw - previous_cw < -0.5F * kTwoPi) starts.clockwise.push_back(i);
    previous_ccw = ccw;
    previous_cw = cw;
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
  SweepStarts both = sweep_starts(azimuth_rad);
  std::vector<std::size_t> starts = std::move(both.counter_clockwise);
  if (both.clockwise.size() > starts.size()) {
    direction = -1;
    starts = std::move(both.clockwise);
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
