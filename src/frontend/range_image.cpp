#include "lidar_slam/frontend/range_image.h"

#include <cmath>
#include <cstddef>
#include <optional>

#include "lidar_slam/common/error.h"
#include "lidar_slam/frontend/elevation_table.h"
#include "lidar_slam/frontend/sweep_time.h"

namespace lidar_slam {

Eigen::Isometry3f mount_transform(const ExtrinsicOptions& mount) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(mount.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(mount.pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(mount.roll_deg * kDeg, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation;
  transform.translation() = Eigen::Vector3d(mount.x, mount.y, mount.z);
  return transform.cast<float>();
}

namespace {

/// atan2 to within 1e-5 rad (0.0006 deg, under 1/300 of a 0.2 deg column), several times
/// faster than std::atan2: projection runs it once per point, 120k times per HDL-64E sweep.
float fast_atan2(float y, float x) {
  constexpr float kPi = 3.14159265358979323846F;
  const float ax = std::abs(x);
  const float ay = std::abs(y);
  if (ax == 0.F && ay == 0.F) return 0.F;
  const bool steep = ay > ax;
  const float a = steep ? ax / ay : ay / ax;
  const float s = a * a;
  // Minimax polynomial for atan on [0, 1].
  float r =
      ((((-0.0117212F * s + 0.05265332F) * s - 0.11643287F) * s + 0.19354346F) * s - 0.33262347F) *
          s * a +
      0.99997726F * a;
  if (steep) r = 0.5F * kPi - r;
  if (x < 0.F) r = kPi - r;
  return y < 0.F ? -r : r;
}

/// std::lround (halves away from zero) without the library call, exact for |v| < 2^23: the
/// fraction v - trunc(v) is computed without rounding.
int round_half_away(float v) {
  int i = static_cast<int>(v);
  const float fraction = v - static_cast<float>(i);
  if (fraction >= 0.5F) ++i;
  if (fraction <= -0.5F) --i;
  return i;
}

int column_from_yaw(float yaw_rad, int cols) {
  constexpr float kInvTwoPi = 0.15915494309189533577F;
  int col = round_half_away(yaw_rad * kInvTwoPi * static_cast<float>(cols)) + cols / 2;
  if (col >= cols) col -= cols;
  if (col < 0) col += cols;
  return col;
}

/// `image` sized for `sensor` with every cell empty (infinite range, NaN point and time).
void reset_image(const SensorOptions& sensor, RangeImage& image) {
  image.rows = sensor.rows;
  image.cols = sensor.columns;
  const auto cells = static_cast<std::size_t>(image.rows) * static_cast<std::size_t>(image.cols);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  image.range.assign(cells, std::numeric_limits<float>::infinity());
  image.point.assign(cells, Eigen::Vector3f::Constant(nan));
  image.time.assign(cells, nan);
  image.source_index.assign(cells, -1);
  image.row_elevation_deg = elevation_table(sensor);
  if (sensor.columns < 1 || sensor.rows < 1 ||
      image.row_elevation_deg.size() != static_cast<std::size_t>(sensor.rows)) {
    // `auto` is resolved from the data before projection (sensor_model.h).
    throw Error(ErrorKind::kInternal,
                "project_scan: the sensor's rows, columns or elevations are still auto");
  }
}

}  // namespace

int azimuth_column(float x, float y, int cols) { return column_from_yaw(fast_atan2(y, x), cols); }

RangeImage project_scan(const Scan& scan, const SensorOptions& sensor) {
  RangeImage image;
  ProjectionScratch scratch;
  project_scan(scan, sensor, image, scratch);
  return image;
}

void project_scan(const Scan& scan, const SensorOptions& sensor, RangeImage& image,
                  ProjectionScratch& scratch) {
  std::vector<float>& yaw = scratch.azimuth;
  reset_image(sensor, image);
  const std::vector<Point>& points = scan.points;
  yaw.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) yaw[i] = fast_atan2(points[i].y, points[i].x);

  std::vector<std::int16_t> scan_order_rows;
  if (scan.has_ring) {
    image.row_source = "ring";
  } else {
    scan_order_rows = rows_from_scan_order(points, yaw, image.rows);
    image.row_source = scan_order_rows.empty() ? "elevation" : "scan-order";
  }

  const Eigen::Isometry3f mount = mount_transform(sensor.mount);
  // Built only when needed, and kept while the table stays the same.
  std::optional<ElevationRows>& elevation_rows = scratch.rows;
  if (!scan.has_ring && scan_order_rows.empty() &&
      !(elevation_rows && elevation_rows->table() == image.row_elevation_deg)) {
    elevation_rows.emplace(image.row_elevation_deg);
  }
  const auto min_range = static_cast<float>(sensor.min_range);
  const auto max_range = static_cast<float>(sensor.max_range);
  const SweepGeometry sweep = SweepGeometry::from(sensor);
  const auto scan_period = static_cast<float>(sensor.scan_period);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    const float horizontal_sq = p.x * p.x + p.y * p.y;
    const float range = std::sqrt(horizontal_sq + p.z * p.z);
    if (!(range >= min_range && range <= max_range)) continue;
    int row = -1;
    if (scan.has_ring) {
      row = p.ring;
    } else if (!scan_order_rows.empty()) {
      row = scan_order_rows[i];
    } else {
      row = elevation_rows->row(p.z, std::sqrt(horizontal_sq));
    }
    if (row < 0 || row >= image.rows) continue;
    const auto cell =
        static_cast<std::size_t>(image.index(row, column_from_yaw(yaw[i], image.cols)));
    image.range[cell] = range;
    image.point[cell] = mount * Eigen::Vector3f(p.x, p.y, p.z);
    image.time[cell] = scan.has_time ? p.time : scan_period * sweep_fraction(yaw[i], sweep);
    image.source_index[cell] = static_cast<std::int32_t>(i);
  }
}

}  // namespace lidar_slam
