#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "frontend/synthetic_scene.h"
#include "lidar_slam/frontend/elevation_table.h"
#include "lidar_slam/frontend/range_image.h"
#include "lidar_slam/frontend/sweep_time.h"

namespace lidar_slam {
namespace {

TEST(AzimuthColumn, ForwardInTheCentreGrowingCounterClockwise) {
  EXPECT_EQ(azimuth_column(1.F, 0.F, 1800), 900);   // +x forward
  EXPECT_EQ(azimuth_column(0.F, 1.F, 1800), 1350);  // +y left
  EXPECT_EQ(azimuth_column(0.F, -1.F, 1800), 450);  // right
  EXPECT_EQ(azimuth_column(-1.F, 0.F, 1800), 0);    // behind, both sides of the seam
  EXPECT_EQ(azimuth_column(-1.F, -1e-4F, 1800), 0);
  EXPECT_EQ(azimuth_column(-1.F, 1e-4F, 1800), 0);
  // One column is 0.2 deg; 0.09 deg rounds to the centre, 0.11 deg to the next column.
  EXPECT_EQ(azimuth_column(std::cos(0.09F * 0.0174533F), std::sin(0.09F * 0.0174533F), 1800), 900);
  EXPECT_EQ(azimuth_column(std::cos(0.11F * 0.0174533F), std::sin(0.11F * 0.0174533F), 1800), 901);
}

TEST(ElevationTable, LinearModelAndNearestRow) {
  SensorOptions sensor = test::vlp16();  // VLP-16: -15 .. +15 in 2 deg steps
  const auto table = elevation_table(sensor);
  ASSERT_EQ(table.size(), 16U);
  EXPECT_DOUBLE_EQ(table.front(), -15.0);
  EXPECT_DOUBLE_EQ(table.back(), 15.0);
  EXPECT_EQ(nearest_row(table, -15.0), 0);
  EXPECT_EQ(nearest_row(table, -14.1), 0);
  EXPECT_EQ(nearest_row(table, -13.9), 1);
  EXPECT_EQ(nearest_row(table, 0.9), 8);
  EXPECT_EQ(nearest_row(table, 15.9), 15);
  EXPECT_EQ(nearest_row(table, -16.1), -1);  // more than half a spacing below the lowest beam
  EXPECT_EQ(nearest_row(table, 16.1), -1);
}

TEST(ElevationTable, ExplicitTableWins) {
  SensorOptions sensor = test::vlp16();
  sensor.rows = 3;
  sensor.elevation_table_deg = {-10.0, -2.0, 0.0};
  const auto table = elevation_table(sensor);
  EXPECT_EQ(table, sensor.elevation_table_deg);
  EXPECT_EQ(nearest_row(table, -6.1), 0);  // spacing 8 deg below row 1, 2 deg above
  EXPECT_EQ(nearest_row(table, -5.9), 1);
  EXPECT_EQ(nearest_row(table, -1.1), 1);
  EXPECT_EQ(nearest_row(table, -0.9), 2);
}

/// What projection did before ElevationRows: atan2 in float, degrees, nearest_row.
int reference_row(const std::vector<double>& table, float z, float horizontal) {
  return nearest_row(table, std::atan2(z, horizontal) * (180.0 / 3.14159265358979323846));
}

TEST(ElevationRows, SameRowAsNearestRowOfTheAtan2Elevation) {
  const std::vector<std::vector<double>> tables = {
      elevation_table(test::vlp16()),              // VLP-16, linear
      {-24.9, -16.0, -8.2, -1.9, -0.5, 1.0, 2.0},  // uneven spacing
      {-10.0, -2.0, 0.0},
      {5.0},                // one row
      {-1.0, 3.0, 2.0},     // not increasing: nearest_row every time
      {-89.0, 0.0, 89.0}};  // boundaries near the vertical
  std::uint32_t state = 12345;
  auto uniform = [&] {
    state = state * 1664525U + 1013904223U;
    return static_cast<float>(state >> 8) / 16777216.F;
  };
  for (const std::vector<double>& table : tables) {
    const ElevationRows rows(table);
    int mismatches = 0;
    int checked = 0;
    auto check = [&](float z, float h) {
      ++checked;
      if (rows.row(z, h) != reference_row(table, z, h)) ++mismatches;
    };
    // Random directions over the whole sphere and ranges from 0.1 to 100 m.
    for (int i = 0; i < 50000; ++i) {
      const float elevation = (uniform() - 0.5F) * 3.1415926F;
      const float range = 0.1F + 100.F * uniform();
      check(range * std::sin(elevation), range * std::cos(elevation));
    }
    // Every float angle within 300 steps of each row's middle and half-way point, where the
    // rows change.
    for (std::size_t k = 0; k < table.size(); ++k) {
      for (const double deg :
           {table[k], table[k] - 0.5 * (k > 0 ? table[k] - table[k - 1] : 1.0),
            table[k] + 0.5 * (k + 1 < table.size() ? table[k + 1] - table[k] : 1.0)}) {
        float a = static_cast<float>(deg * 3.14159265358979323846 / 180.0);
        for (int step = 0; step < 300; ++step) a = std::nextafter(a, -10.F);
        for (int step = 0; step < 600; ++step, a = std::nextafter(a, 10.F)) {
          for (const float range : {0.7F, 13.F, 99.F}) {
            check(range * std::sin(a), range * std::cos(a));
          }
        }
      }
    }
    check(1.F, 0.F);  // straight up and down, and the origin
    check(-1.F, 0.F);
    check(0.F, 0.F);
    EXPECT_EQ(mismatches, 0) << "table of " << table.size() << " rows, " << checked << " points";
  }
}

/// Points laid out like KITTI's files: laser by laser from the top beam down, each laser a
/// counter-clockwise turn starting just after the forward direction.
std::vector<Point> laser_by_laser(int rows, int per_row, bool top_down) {
  std::vector<Point> points;
  for (int k = 0; k < rows; ++k) {
    const int row = top_down ? rows - 1 - k : k;
    const double elevation = (-20.0 + row) * 0.0174533;
    for (int i = 0; i < per_row; ++i) {
      const double yaw = 0.001 + 2.0 * 3.14159265 * i / per_row;
      points.push_back({static_cast<float>(10 * std::cos(elevation) * std::cos(yaw)),
                        static_cast<float>(10 * std::cos(elevation) * std::sin(yaw)),
                        static_cast<float>(10 * std::sin(elevation))});
    }
  }
  return points;
}

std::vector<float> yaws(const std::vector<Point>& points) {
  std::vector<float> out;
  for (const Point& p : points) out.push_back(std::atan2(p.y, p.x));
  return out;
}

TEST(RowsFromScanOrder, OneRowPerLaserSweepEitherOrder) {
  for (bool top_down : {true, false}) {
    const auto points = laser_by_laser(8, 100, top_down);
    const auto rows = rows_from_scan_order(points, yaws(points), 8);
    ASSERT_EQ(rows.size(), points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const int k = static_cast<int>(i / 100);
      EXPECT_EQ(rows[i], top_down ? 7 - k : k) << i;
    }
  }
}

TEST(RowsFromScanOrder, RejectsCloudsNotStoredLaserByLaser) {
  const auto points = laser_by_laser(8, 100, true);
  EXPECT_TRUE(rows_from_scan_order(points, yaws(points), 20).empty());  // 8 sweeps, not 20
  // Firing order (all lasers at one azimuth, then the next azimuth) has a single sweep.
  std::vector<Point> firing;
  for (int i = 0; i < 100; ++i) {
    for (int k = 0; k < 8; ++k) firing.push_back(points[static_cast<std::size_t>(k * 100 + i)]);
  }
  EXPECT_TRUE(rows_from_scan_order(firing, yaws(firing), 8).empty());
  // Laser by laser but each turn starting behind the sensor: the wraps split every row.
  std::vector<Point> from_behind;
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 100; ++i) {
      from_behind.push_back(points[static_cast<std::size_t>(k * 100 + (i + 50) % 100)]);
    }
  }
  EXPECT_TRUE(rows_from_scan_order(from_behind, yaws(from_behind), 8).empty());
}

TEST(RowsFromScanOrder, TruncatedFileKeepsItsFirstLasers) {
  auto points = laser_by_laser(8, 100, true);
  points.resize(5 * 100 + 40);  // the file ends inside the sixth laser (row 2)
  const auto rows = rows_from_scan_order(points, yaws(points), 8);
  ASSERT_EQ(rows.size(), points.size());
  EXPECT_EQ(rows[0], 7);
  EXPECT_EQ(rows[499], 3);
  EXPECT_EQ(rows[539], 2);
}

TEST(RowsFromScanOrder, StrayPointsAfterTheLastWrapAreDropped) {
  auto points = laser_by_laser(8, 100, true);
  points.push_back(points.front());
  const auto rows = rows_from_scan_order(points, yaws(points), 8);
  ASSERT_EQ(rows.size(), points.size());
  EXPECT_EQ(rows[799], 0);
  EXPECT_EQ(rows.back(), -1);
}

TEST(ProjectScan, RingRowsAzimuthColumnsRangeLimitsAndMount) {
  SensorOptions sensor = test::vlp16();
  sensor.min_range = 1.0;
  sensor.max_range = 50.0;
  sensor.mount.z = 2.0;
  sensor.mount.yaw_deg = 90.0;
  Scan scan;
  scan.has_ring = true;
  scan.has_time = true;
  scan.points = {{10.F, 0.F, 0.F, 0.F, 0.05F, 3},  // forward, ring 3
                 {0.5F, 0.F, 0.F, 0.F, 0.F, 3},    // too close
                 {0.F, 60.F, 0.F, 0.F, 0.F, 4},    // too far
                 {0.F, 5.F, 0.F, 0.F, 0.F, 40},    // ring beyond the rows
                 {0.F, 5.F, 0.F, 0.F, 0.F, 7}};    // left, ring 7
  const RangeImage image = project_scan(scan, sensor);
  EXPECT_STREQ(image.row_source, "ring");
  ASSERT_EQ(image.rows, 16);
  ASSERT_EQ(image.cols, 1800);
  int filled = 0;
  for (std::size_t c = 0; c < image.range.size(); ++c) filled += image.valid(static_cast<int>(c));
  EXPECT_EQ(filled, 2);
  const int forward = image.index(3, 900);
  ASSERT_TRUE(image.valid(forward));
  EXPECT_FLOAT_EQ(image.range[static_cast<std::size_t>(forward)], 10.F);
  EXPECT_EQ(image.source_index[static_cast<std::size_t>(forward)], 0);
  EXPECT_FLOAT_EQ(image.time[static_cast<std::size_t>(forward)], 0.05F);
  // The sensor looks left on the vehicle: its forward point is at vehicle +y, 2 m up.
  const Eigen::Vector3f p = image.point[static_cast<std::size_t>(forward)];
  EXPECT_NEAR(p.x(), 0.F, 1e-5F);
  EXPECT_NEAR(p.y(), 10.F, 1e-5F);
  EXPECT_NEAR(p.z(), 2.F, 1e-5F);
  EXPECT_TRUE(image.valid(image.index(7, 1350)));
}

TEST(SweepFraction, ClockwiseFromBehindByDefault) {
  const SweepGeometry sweep = SweepGeometry::from(test::vlp16());  // Velodyne, start behind
  const float pi = static_cast<float>(M_PI);
  EXPECT_NEAR(sweep_fraction(pi - 1e-4F, sweep), 0.0, 1e-4);   // just after the start
  EXPECT_NEAR(sweep_fraction(0.5F * pi, sweep), 0.25, 1e-6);   // left
  EXPECT_NEAR(sweep_fraction(0.F, sweep), 0.5, 1e-6);          // forward
  EXPECT_NEAR(sweep_fraction(-0.5F * pi, sweep), 0.75, 1e-6);  // right
  EXPECT_NEAR(sweep_fraction(-pi + 1e-4F, sweep), 1.0, 1e-4);  // just before the end
  for (float a = -3.14F; a < 3.14F; a += 0.01F) {
    const float f = sweep_fraction(a, sweep);
    ASSERT_GE(f, 0.F);
    ASSERT_LT(f, 1.F);
  }
}

TEST(SweepFraction, CounterClockwiseAndAnyStart) {
  SensorOptions sensor = test::vlp16();
  sensor.spin = "counter_clockwise";
  sensor.sweep_start_deg = 90.0;  // starts on the left
  const SweepGeometry sweep = SweepGeometry::from(sensor);
  const float pi = static_cast<float>(M_PI);
  EXPECT_NEAR(sweep_fraction(0.5F * pi, sweep), 0.0, 1e-6);
  EXPECT_NEAR(sweep_fraction(pi, sweep), 0.25, 1e-6);         // behind
  EXPECT_NEAR(sweep_fraction(-0.5F * pi, sweep), 0.5, 1e-6);  // right
  EXPECT_NEAR(sweep_fraction(0.F, sweep), 0.75, 1e-6);        // forward
}

TEST(ProjectScan, CloudWithoutTimeGetsItFromTheAzimuth) {
  SensorOptions sensor = test::vlp16();  // clockwise from behind, 0.1 s sweeps
  Scan scan;
  scan.has_ring = true;
  scan.points = {{10.F, 0.F, 0.F, 0.F, std::nanf(""), 3},    // forward: half way
                 {0.F, -10.F, 0.F, 0.F, std::nanf(""), 3}};  // right: three quarters
  const RangeImage image = project_scan(scan, sensor);
  EXPECT_NEAR(image.time[static_cast<std::size_t>(image.index(3, 900))], 0.05, 1e-6);
  EXPECT_NEAR(image.time[static_cast<std::size_t>(image.index(3, 450))], 0.075, 1e-6);
  // A cloud's own time wins, even a NaN one.
  scan.has_time = true;
  const RangeImage timed = project_scan(scan, sensor);
  EXPECT_TRUE(std::isnan(timed.time[static_cast<std::size_t>(timed.index(3, 900))]));
}

TEST(ProjectScan, LaterReturnWinsASharedCell) {
  SensorOptions sensor = test::vlp16();
  Scan scan;
  scan.has_ring = true;
  scan.points = {{10.F, 0.F, 0.F, 0.F, 0.F, 2}, {12.F, 0.F, 0.F, 0.F, 0.F, 2}};
  const RangeImage image = project_scan(scan, sensor);
  EXPECT_FLOAT_EQ(image.range[static_cast<std::size_t>(image.index(2, 900))], 12.F);
  EXPECT_EQ(image.source_index[static_cast<std::size_t>(image.index(2, 900))], 1);
}

TEST(ProjectScan, RowsFromElevationWithoutRing) {
  const SensorOptions sensor = test::vlp16_on_mast();
  test::Scene scene;
  const test::SyntheticScan s = test::simulate(sensor, scene, /*with_ring=*/false);
  const RangeImage image = project_scan(s.scan, sensor);
  EXPECT_STREQ(image.row_source, "elevation");
  // Every simulated ray lands back in the cell it was cast from.
  for (std::size_t i = 0; i < s.scan.points.size(); ++i) {
    const Point& p = s.scan.points[i];
    const double elevation = std::atan2(p.z, std::hypot(p.x, p.y)) * 57.29577951;
    const int row = static_cast<int>(std::lround((elevation + 15.0) / 2.0));
    const int cell = image.index(row, azimuth_column(p.x, p.y, image.cols));
    EXPECT_EQ(image.source_index[static_cast<std::size_t>(cell)], static_cast<int>(i));
  }
}

TEST(ProjectScan, KeptScratchFollowsAChangedElevationTable) {
  // One scratch through scans of two sensors: the row lookup kept from the first must not
  // place the second's rows.
  const SensorOptions first = test::vlp16_on_mast();
  SensorOptions second = first;
  second.elevation_table_deg = {-15.0, -12.0, -9.0, -7.0, -5.0, -3.0, -2.0, -1.0,
                                0.0,   1.0,   2.0,  3.0,  5.0,  7.0,  10.0, 15.0};
  test::Scene scene;
  const test::SyntheticScan s = test::simulate(first, scene, /*with_ring=*/false);
  ProjectionScratch scratch;
  RangeImage kept;
  for (const SensorOptions* sensor : {&first, static_cast<const SensorOptions*>(&second), &first}) {
    project_scan(s.scan, *sensor, kept, scratch);
    const RangeImage fresh = project_scan(s.scan, *sensor);
    EXPECT_EQ(kept.source_index, fresh.source_index);
    EXPECT_EQ(kept.row_elevation_deg,
              sensor == &first ? elevation_table(first) : second.elevation_table_deg);
  }
  const RangeImage by_first = project_scan(s.scan, first);
  EXPECT_NE(project_scan(s.scan, second).source_index, by_first.source_index);
}

}  // namespace
}  // namespace lidar_slam

namespace lidar_slam {
namespace {

TEST(AzimuthColumn, MatchesExactAtan2AwayFromBinEdges) {
  // The projection's fast atan2 may differ from std::atan2 by 1e-5 rad: only directions that
  // close to a column edge may land in the neighbouring column.
  const int cols = 1800;
  const double bin = 2.0 * 3.14159265358979323846 / cols;
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    const double yaw = -3.14159 + 6.28318 * (i + 0.37) / 200000.0;
    const auto x = static_cast<float>(std::cos(yaw) * (1.0 + i % 7));
    const auto y = static_cast<float>(std::sin(yaw) * (1.0 + i % 7));
    const double exact = std::atan2(static_cast<double>(y), static_cast<double>(x)) / bin;
    if (std::abs(exact - std::floor(exact) - 0.5) < 2e-5 / bin) continue;
    int col = static_cast<int>(std::lround(exact)) + cols / 2;
    col = (col % cols + cols) % cols;
    ASSERT_EQ(azimuth_column(x, y, cols), col) << yaw;
    ++checked;
  }
  EXPECT_GT(checked, 197000);  // about 1.1 % lie within 2e-5 rad of an edge
}

}  // namespace
}  // namespace lidar_slam
