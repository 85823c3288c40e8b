// The sensor model found in the data (`auto`) and the checks of explicit values against it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "lidar_slam/common/error.h"
#include "lidar_slam/frontend/sensor_model.h"

namespace lidar_slam {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> evenly(double bottom, double top, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(bottom + (top - bottom) * i / (count - 1));
  return out;
}

/// A sweep of `columns` firings of the beams at `elevations_deg` inside a cylinder of radius
/// 10 m, firing order as the simulator's (column by column); every `drop`-th return lost
/// (0: none), starting at `phase_deg` of azimuth.
Scan sweep(const std::vector<double>& elevations_deg, int columns, bool ring, int drop = 0,
           double phase_deg = 0.0) {
  Scan scan;
  scan.has_ring = ring;
  std::uint32_t n = 0;
  for (int j = 0; j < columns; ++j) {
    const double azimuth = kPi - 2.0 * kPi * j / columns + phase_deg * kPi / 180.0;
    for (std::size_t i = 0; i < elevations_deg.size(); ++i) {
      ++n;
      if (drop > 0 && (n * 2654435761U) % static_cast<std::uint32_t>(drop) == 0) continue;
      const double e = elevations_deg[i] * kPi / 180.0;
      const double range = 10.0 / std::cos(e);
      Point p;
      p.x = static_cast<float>(range * std::cos(e) * std::cos(azimuth));
      p.y = static_cast<float>(range * std::cos(e) * std::sin(azimuth));
      p.z = static_cast<float>(range * std::sin(e));
      p.ring = ring ? static_cast<std::int16_t>(i) : std::int16_t{-1};
      scan.points.push_back(p);
    }
  }
  return scan;
}

SensorOptions all_auto() {
  SensorOptions s;
  s.min_range = 1.0;
  s.max_range = 100.0;
  return s;
}

const std::vector<double> kHdl32 = evenly(-30.67, 10.67, 32);

TEST(SensorModel, HdlAt20HzFromTheRingField) {
  const std::vector<Scan> scans{sweep(kHdl32, 1084, true), sweep(kHdl32, 1084, true, 0, 0.1)};
  const SensorEstimate found = estimate_sensor(scans, 1.0, 100.0);
  EXPECT_EQ(found.rows_from, "ring");
  EXPECT_EQ(found.rows, 32);
  EXPECT_EQ(found.columns, 1084);
  EXPECT_NEAR(found.azimuth_step_deg, 360.0 / 1084, 1e-4);
  ASSERT_EQ(found.elevations_deg.size(), 32U);
  for (int i = 0; i < 32; ++i) EXPECT_NEAR(found.elevations_deg[i], kHdl32[i], 1e-4) << i;
}

TEST(SensorModel, WithoutRingFromElevationClustersDespiteDropouts) {
  // A third of the returns lost: the median step is still one firing.
  const std::vector<Scan> scans{sweep(kHdl32, 1084, false, 3), sweep(kHdl32, 1084, false, 3, 0.2)};
  const SensorEstimate found = estimate_sensor(scans, 1.0, 100.0);
  EXPECT_EQ(found.rows_from, "elevation clusters");
  EXPECT_EQ(found.rows, 32);
  EXPECT_EQ(found.columns, 1084);
}

TEST(SensorModel, UnevenBeamsOfTheHdl64) {
  std::vector<double> table = evenly(-24.33, -8.83, 32);
  for (double e : evenly(-8.33, 2.0, 32)) table.push_back(e);
  const SensorEstimate found = estimate_sensor({sweep(table, 2000, false)}, 1.0, 100.0);
  ASSERT_EQ(found.rows, 64);
  EXPECT_EQ(found.columns, 2000);
  for (int i = 0; i < 64; ++i) EXPECT_NEAR(found.elevations_deg[i], table[i], 1e-4) << i;
}

TEST(SensorModel, AutoResolvesEveryValueAndWarnsOfNothing) {
  const ResolvedSensor r = resolve_sensor(all_auto(), {sweep(kHdl32, 1084, false)}, "seq");
  EXPECT_EQ(r.sensor.rows, 32);
  EXPECT_EQ(r.sensor.columns, 1084);
  EXPECT_EQ(r.sensor.elevation_table_deg.size(), 32U);
  EXPECT_EQ(r.rows_source, "data, elevation clusters");
  EXPECT_EQ(r.columns_source, "data");
  EXPECT_EQ(r.elevation_source, "data");
  EXPECT_TRUE(r.warnings.empty());
}

TEST(SensorModel, ExplicitColumnsThatStripeTheImageAreNamed) {
  SensorOptions s = all_auto();
  s.columns = 1800;
  const ResolvedSensor r = resolve_sensor(s, {sweep(kHdl32, 1084, true)}, "seq");
  EXPECT_EQ(r.sensor.columns, 1800);  // an explicit value is kept, and reported
  ASSERT_EQ(r.warnings.size(), 1U);
  EXPECT_NE(r.warnings[0].find("use columns: 1084"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("40 %"), std::string::npos) << r.warnings[0];
}

TEST(SensorModel, AVlp16TableOnHdl32DataLeavesReturnsOutside) {
  SensorOptions s = all_auto();
  s.rows = 16;
  s.columns = 1084;
  s.elevation_bottom_deg = -15.0;
  s.elevation_resolution_deg = 2.0;
  const ResolvedSensor r = resolve_sensor(s, {sweep(kHdl32, 1084, false)}, "seq");
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("outside the elevation table"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("use rows: 32"), std::string::npos) << r.warnings[0];
}

TEST(SensorModel, RowsBeyondTheRingsStayEmptyAndAreNamed) {
  SensorOptions s = all_auto();
  s.rows = 64;
  const ResolvedSensor r = resolve_sensor(s, {sweep(kHdl32, 1084, true)}, "seq");
  ASSERT_EQ(r.warnings.size(), 1U);
  EXPECT_NE(r.warnings[0].find("32 of the 64 rows get no return"), std::string::npos)
      << r.warnings[0];
}

TEST(SensorModel, NothingInRangeCannotResolveAuto) {
  SensorOptions s = all_auto();
  s.max_range = 5.0;  // every return is at 10 m or more
  EXPECT_THROW(resolve_sensor(s, {sweep(kHdl32, 1084, true)}, "seq"), Error);
  s.rows = 32;
  s.columns = 1084;
  s.elevation_bottom_deg = -30.67;
  s.elevation_resolution_deg = 1.3333;
  EXPECT_EQ(resolve_sensor(s, {sweep(kHdl32, 1084, true)}, "seq").sensor.rows, 32);
}

TEST(SensorModel, SameScansSameModel) {
  const std::vector<Scan> scans{sweep(kHdl32, 1084, false, 5), sweep(kHdl32, 1084, false, 7, 0.3)};
  const ResolvedSensor a = resolve_sensor(all_auto(), scans, "seq");
  const ResolvedSensor b = resolve_sensor(all_auto(), scans, "seq");
  EXPECT_EQ(a.sensor.elevation_table_deg, b.sensor.elevation_table_deg);
  EXPECT_EQ(describe(a), describe(b));
}

}  // namespace
}  // namespace lidar_slam
