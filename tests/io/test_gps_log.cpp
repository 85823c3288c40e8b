#include "lidar_slam/io/gps_log.h"

#include <gtest/gtest.h>

#include <numeric>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::write_text;

std::size_t dropped_total(const GpsLog& log) {
  std::size_t n = 0;
  for (const auto& [reason, count] : log.dropped) n += count;
  return n;
}

GpsFix fix_at(double stamp, double lat, double lon, FixQuality q = FixQuality::kSingle) {
  GpsFix f;
  f.stamp = stamp;
  f.lat_deg = lat;
  f.lon_deg = lon;
  f.alt_m = 100.0;
  f.fix = q;
  return f;
}

TEST(FixQuality, NamesRoundTripAndRankOrdersWorstToBest) {
  const FixQuality all[] = {FixQuality::kNone, FixQuality::kSingle, FixQuality::kDgps,
                            FixQuality::kRtkFloat, FixQuality::kRtkFixed};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(parse_fix_name(fix_name(all[i])), all[i]);
    EXPECT_EQ(fix_rank(all[i]), i) << fix_name(all[i]);
  }
  EXPECT_THROW(parse_fix_name("rtk"), Error);
}

TEST(FixQuality, OxtsPosmodeIsNotTheNmeaScale) {
  EXPECT_EQ(fix_from_oxts_posmode(6), FixQuality::kRtkFixed);
  EXPECT_EQ(fix_from_oxts_posmode(5), FixQuality::kRtkFloat);
  EXPECT_EQ(fix_from_oxts_posmode(4), FixQuality::kDgps);
  EXPECT_EQ(fix_from_oxts_posmode(3), FixQuality::kSingle);
  EXPECT_EQ(fix_from_oxts_posmode(0), FixQuality::kNone);
  EXPECT_EQ(fix_from_oxts_posmode(-1), FixQuality::kSingle);
  EXPECT_EQ(fix_from_nmea_quality(4), FixQuality::kRtkFixed);
  EXPECT_EQ(fix_from_nmea_quality(5), FixQuality::kRtkFloat);
  EXPECT_EQ(fix_from_nmea_quality(6), FixQuality::kNone);
}

TEST(AcceptFixes, DropsBelowMinFixThenNonIncreasingTimes) {
  const std::vector<GpsFix> candidates = {
      fix_at(1.0, 49.0, 8.0, FixQuality::kSingle),      // below float
      fix_at(2.0, 49.0, 8.0, FixQuality::kRtkFixed),    // origin
      fix_at(2.0, 49.1, 8.0, FixQuality::kRtkFixed),    // duplicate time
      fix_at(1.5, 49.1, 8.0, FixQuality::kRtkFloat),    // backwards
      fix_at(3.0, 49.001, 8.0, FixQuality::kRtkFloat),  // 0.001 deg north
      fix_at(3.0, 49.0, 8.0, FixQuality::kDgps),        // below float: not a duplicate
  };
  GpsLog log;
  GpsReadOptions options;
  options.min_fix = FixQuality::kRtkFloat;
  accept_fixes(candidates, options, log);
  ASSERT_EQ(log.fixes.size(), 2u);
  EXPECT_EQ(log.dropped.at(drop_reason::kBelowMinFix), 2u);
  EXPECT_EQ(log.dropped.at(drop_reason::kDuplicateTime), 1u);
  EXPECT_EQ(log.dropped.at(drop_reason::kTimeBackwards), 1u);
  EXPECT_DOUBLE_EQ(log.origin_lat, 49.0);
  EXPECT_DOUBLE_EQ(log.origin_lon, 8.0);
  EXPECT_NEAR(log.fixes[0].enu.norm(), 0.0, 1e-9);
  // One thousandth of a degree of latitude at 49 deg N is 111.21 m on WGS84 (meridian radius).
  EXPECT_NEAR(log.fixes[1].enu.y(), 111.21, 0.01);
  EXPECT_NEAR(log.fixes[1].enu.x(), 0.0, 1e-6);
  EXPECT_LT(log.fixes[1].enu.z(), 0.0);  // the ellipsoid curves away below the tangent plane
}

TEST(ReadGpsLog, DetectsEachFormat) {
  const auto dir = fresh_dir();
  const std::string nmea = write_text(
      dir / "log.txt", "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\n");
  const std::string csv = write_text(dir / "log.csv", "time,lat,lon,alt\n1.0,49.0,8.0,100\n");
  write_text(dir / "drive" / "oxts" / "timestamps.txt", "2011-09-26 13:04:32.349659964\n");
  std::string record = "49.0 8.0 100";
  for (int i = 3; i < 30; ++i) record += " 0";
  write_text(dir / "drive" / "oxts" / "data" / "0000000000.txt", record + "\n");

  EXPECT_EQ(read_gps_log(nmea).format, "nmea");
  EXPECT_EQ(read_gps_log(csv).format, "csv");
  GpsReadOptions any_fix;
  any_fix.min_fix = FixQuality::kNone;
  EXPECT_EQ(read_gps_log((dir / "drive").string(), any_fix).format, "oxts");
  EXPECT_EQ(read_gps_log((dir / "drive" / "oxts").string(), any_fix).fixes.size(), 1u);
}

TEST(ReadGpsLog, MissingPathOrWrongFolderIsAnInputError) {
  const auto dir = fresh_dir();
  try {
    read_gps_log((dir / "nope.nmea").string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(std::string(e.what()).find("nope.nmea"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_gps_log(dir.string()), Error);
}

TEST(ReadGpsLog, RowsReadIsAcceptedPlusDropped) {
  const auto dir = fresh_dir();
  const std::string nmea =
      write_text(dir / "log.nmea",
                 "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\n"
                 "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\n"
                 "$GPGGA,123520,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*00\n"
                 "$GPGGA,123521,,,,,0,00,,,M,,M,,*60\n"
                 "garbage\n");
  const GpsLog log = read_gps_log(nmea);
  EXPECT_EQ(log.rows_read, 5u);
  EXPECT_EQ(log.fixes.size(), 1u);
  EXPECT_EQ(log.rows_read, log.fixes.size() + dropped_total(log));
}

}  // namespace
}  // namespace lidar_slam
