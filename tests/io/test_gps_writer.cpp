#include "lidar_slam/io/gps_writer.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "io/test_gps_files.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/nmea_sentence.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::read_text;

// Fixes spread over both hemispheres, all fix kinds and a day boundary, on whole milliseconds.
std::vector<GpsFix> sample_fixes() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lat(-89.9, 89.9), lon(-179.9, 179.9), alt(-50, 3000);
  const FixQuality kinds[] = {FixQuality::kSingle, FixQuality::kDgps, FixQuality::kRtkFloat,
                              FixQuality::kRtkFixed};
  std::vector<GpsFix> fixes;
  const double start = 1609459190.0;  // 2020-12-31 23:59:50 UTC
  for (int i = 0; i < 200; ++i) {
    GpsFix f;
    f.stamp = start + i * 0.1 + 0.001 * (i % 7);
    f.lat_deg = lat(rng);
    f.lon_deg = lon(rng);
    f.alt_m = alt(rng);
    f.fix = kinds[i % 4];
    f.satellites = 4 + i % 20;
    f.hdop = 0.5 + 0.01 * (i % 50);
    f.accuracy_m = i % 3 == 0 ? -1.0 : 0.01 * (1 + i % 40);
    fixes.push_back(f);
  }
  return fixes;
}

void expect_same_fixes(const std::vector<GpsFix>& in, const std::vector<GpsFix>& out,
                       double stamp_tol, double degree_tol, double alt_tol, bool has_hdop) {
  ASSERT_EQ(in.size(), out.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(out[i].stamp, in[i].stamp, stamp_tol) << i;
    EXPECT_NEAR(out[i].lat_deg, in[i].lat_deg, degree_tol) << i;
    EXPECT_NEAR(out[i].lon_deg, in[i].lon_deg, degree_tol) << i;
    EXPECT_NEAR(out[i].alt_m, in[i].alt_m, alt_tol) << i;
    EXPECT_EQ(out[i].fix, in[i].fix) << i;
    EXPECT_NEAR(out[i].accuracy_m, in[i].accuracy_m, 5e-5) << i;
    if (has_hdop) {
      EXPECT_EQ(out[i].satellites, in[i].satellites) << i;
      EXPECT_NEAR(out[i].hdop, in[i].hdop, 5e-3) << i;
    }
  }
}

TEST(GpsWriter, NmeaRoundTripsToFormatPrecision) {
  const auto path = (fresh_dir() / "gps.nmea").string();
  const std::vector<GpsFix> fixes = sample_fixes();
  write_nmea(path, fixes);
  GpsReadOptions any;
  any.min_fix = FixQuality::kNone;
  const GpsLog log = read_gps_log(path, any);
  EXPECT_EQ(log.format, "nmea");
  EXPECT_TRUE(log.dated);
  EXPECT_TRUE(log.dropped.empty());
  // Minutes to 1e-7 are 1.7e-9 deg; times to 1 ms (the stamps are whole ms).
  expect_same_fixes(fixes, log.fixes, 1e-6, 1e-9, 5e-5, true);
}

TEST(GpsWriter, NmeaLinesCarryValidChecksumsAndTheUtcDate) {
  const auto path = (fresh_dir() / "gps.nmea").string();
  std::vector<GpsFix> fixes(1);
  fixes[0].stamp = 1609459199.9996;  // rounds to the next day's first millisecond
  fixes[0].lat_deg = 49.5;
  fixes[0].lon_deg = -8.25;
  write_nmea(path, fixes);
  std::istringstream text(read_text(path));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(text, line)) {
    ASSERT_FALSE(line.empty());
    EXPECT_EQ(line.back(), '\r');  // NMEA lines end in CRLF
    line.pop_back();
    ASSERT_TRUE(nmea_unframe(line)->checksum_ok) << line;
    lines.push_back(line);
  }
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].rfind("$GPGGA,000000.000,4930.0000000,N,00815.0000000,W,1,", 0), 0u)
      << lines[0];
  EXPECT_NE(lines[1].find(",010121,"), std::string::npos) << lines[1];
}

TEST(GpsWriter, NmeaRoundTripsASimulatorClockStartingAtZero) {
  const auto path = (fresh_dir() / "sim.nmea").string();
  std::vector<GpsFix> fixes(3);
  for (int i = 0; i < 3; ++i) {
    fixes[i].stamp = 0.1 * i;
    fixes[i].lat_deg = 49.0 + 1e-5 * i;
    fixes[i].lon_deg = 8.4;
    fixes[i].fix = FixQuality::kRtkFixed;
  }
  write_nmea(path, fixes);
  const GpsLog log = read_gps_log(path);
  ASSERT_EQ(log.fixes.size(), 3u);
  EXPECT_TRUE(log.dated);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(log.fixes[i].stamp, 0.1 * i, 1e-9);
}

TEST(GpsWriter, CsvRoundTripsToFormatPrecisionAndIsDeterministic) {
  const auto dir = fresh_dir();
  const std::vector<GpsFix> fixes = sample_fixes();
  write_gps_csv((dir / "a.csv").string(), fixes);
  write_gps_csv((dir / "b.csv").string(), fixes);
  EXPECT_EQ(read_text((dir / "a.csv").string()), read_text((dir / "b.csv").string()));
  GpsReadOptions any;
  any.min_fix = FixQuality::kNone;
  const GpsLog log = read_gps_log((dir / "a.csv").string(), any);
  EXPECT_EQ(log.format, "csv");
  expect_same_fixes(fixes, log.fixes, 1e-6, 1e-10, 5e-5, false);
}

}  // namespace
}  // namespace lidar_slam
