// RTKLIB .pos solutions: fixtures written from KITTI drive 0005's OXTS with known Q values in
// each of RTKLIB's layouts must read back as the same fixes, and as the NMEA log of the same
// positions.
#include "lidar_slam/io/rtklib_pos.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "expect_input_error.h"
#include "io/rtklib_pos_fixture.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_writer.h"
#include "lidar_slam/io/time_parse.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::input_error_of;
using testing::PosStyle;
using testing::scratch_dir;

const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
constexpr double kDay = 86400.0;

std::vector<GpsFix> oxts_fixes() {
  std::vector<GpsFix> fixes = read_gps_log(kDrive).fixes;
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const int q = testing::fixture_q(i);
    fixes[i].fix = fix_from_rtklib_q(q);
    fixes[i].accuracy_m = testing::fixture_sigma(q);
  }
  return fixes;
}

TEST(RtklibPos, LeapSecondsFollowTheBulletins) {
  const auto gps = [](int y, int m, int d, double s) {
    return static_cast<double>(days_from_civil(y, m, d)) * kDay + s;
  };
  EXPECT_EQ(gps_leap_seconds(gps(1980, 1, 6, 0)), 0);
  EXPECT_EQ(gps_leap_seconds(gps(2011, 9, 26, 47000)), 15);
  // 2017-01-01 00:00:00 UTC is 00:00:18 GPST: one second before it GPST - UTC was 17.
  EXPECT_EQ(gps_leap_seconds(gps(2017, 1, 1, 16.5)), 17);
  EXPECT_EQ(gps_leap_seconds(gps(2017, 1, 1, 18)), 18);
  EXPECT_EQ(gps_leap_seconds(gps(2026, 12, 21, 0)), 18);
}

TEST(RtklibPos, QualityMapsToTheFixFilter) {
  EXPECT_EQ(fix_from_rtklib_q(1), FixQuality::kRtkFixed);
  EXPECT_EQ(fix_from_rtklib_q(2), FixQuality::kRtkFloat);
  EXPECT_EQ(fix_from_rtklib_q(4), FixQuality::kDgps);
  EXPECT_EQ(fix_from_rtklib_q(5), FixQuality::kSingle);
  EXPECT_EQ(fix_from_rtklib_q(6), FixQuality::kDgps);
  EXPECT_EQ(fix_from_rtklib_q(0), FixQuality::kNone);
}

void expect_same_fixes(const GpsLog& a, const GpsLog& b, double stamp_tol) {
  ASSERT_EQ(a.fixes.size(), b.fixes.size());
  for (std::size_t i = 0; i < a.fixes.size(); ++i) {
    EXPECT_NEAR(a.fixes[i].stamp, b.fixes[i].stamp, stamp_tol) << i;
    EXPECT_LT((a.fixes[i].enu - b.fixes[i].enu).norm(), 0.001) << i;
    EXPECT_EQ(a.fixes[i].fix, b.fixes[i].fix) << i;
    EXPECT_NEAR(a.fixes[i].accuracy_m, b.fixes[i].accuracy_m, 0.001) << i;
  }
}

TEST(RtklibPos, KittiFixtureReadsBackAsTheNmeaLogOfTheSamePositions) {
  const std::vector<GpsFix> fixes = oxts_fixes();
  ASSERT_EQ(fixes.size(), 154U);
  const fs::path dir = scratch_dir();
  testing::write_rtklib_pos((dir / "gpst.pos").string(), fixes, PosStyle::kGpstLatLon, 15);
  write_nmea((dir / "same.nmea").string(), fixes);
  const GpsLog pos = read_gps_log((dir / "gpst.pos").string());
  const GpsLog nmea = read_gps_log((dir / "same.nmea").string());
  EXPECT_EQ(pos.format, "rtklib");
  EXPECT_EQ(pos.rows_read, 154U);
  ASSERT_FALSE(pos.notes.empty());
  EXPECT_NE(pos.notes[0].find("subtracting 15 leap seconds"), std::string::npos) << pos.notes[0];
  // Both writers round times to 1 ms.
  expect_same_fixes(pos, nmea, 0.0011);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    EXPECT_NEAR(pos.fixes[i].stamp, fixes[i].stamp, 0.0006) << i;
  }
}

TEST(RtklibPos, UtcEcefAndWeekLayoutsGiveTheSameFixes) {
  const std::vector<GpsFix> fixes = oxts_fixes();
  const fs::path dir = scratch_dir();
  testing::write_rtklib_pos((dir / "gpst.pos").string(), fixes, PosStyle::kGpstLatLon, 15);
  const GpsLog base = read_rtklib_pos((dir / "gpst.pos").string());
  for (const PosStyle style :
       {PosStyle::kUtcLatLon, PosStyle::kGpstEcef, PosStyle::kGpsWeekLatLon}) {
    const std::string path =
        (dir / ("style" + std::to_string(static_cast<int>(style)) + ".pos")).string();
    testing::write_rtklib_pos(path, fixes, style, 15);
    const GpsLog other = read_rtklib_pos(path);
    expect_same_fixes(base, other, 0.0011);
  }
}

TEST(RtklibPos, MinimumFixKeepsRtkOnly) {
  const fs::path dir = scratch_dir();
  testing::write_rtklib_pos((dir / "a.pos").string(), oxts_fixes(), PosStyle::kGpstLatLon, 15);
  GpsReadOptions options;
  options.min_fix = FixQuality::kRtkFloat;
  const GpsLog log = read_rtklib_pos((dir / "a.pos").string(), options);
  // Q 1 or 2 in 7 of every 10 epochs: 15 whole cycles (105) + 4 of the last 4 (all Q 1).
  EXPECT_EQ(log.fixes.size(), 109U);
  EXPECT_EQ(log.dropped.at(drop_reason::kBelowMinFix), 45U);
}

TEST(RtklibPos, BadLinesAreErrorsAtTheirLine) {
  const fs::path dir = scratch_dir();
  const std::string header =
      "% program : RTKPOST\n%  GPST  latitude(deg) longitude(deg) height(m) Q ns sdn(m) sde(m) "
      "sdu(m) sdne(m) sdeu(m) sdun(m) age(s) ratio\n";
  const std::string good = "2011/09/26 13:02:25.000 49.0 8.4 100.0 1 9 0.01 0.01 0.02 0 0 0 0 0\n";
  const auto error_for = [&](const std::string& name, const std::string& text) {
    testing::write_file(dir / name, text);
    return input_error_of([&] { read_gps_log((dir / name).string()); });
  };
  EXPECT_EQ(error_for("no_header.pos", good).where().line, 1);
  const Error number =
      error_for("bad.pos", header + good + "2011/09/26 13:02:26.000 49.x 8.4 1 1 9\n");
  EXPECT_EQ(number.where().line, 4);
  EXPECT_NE(std::string(number.what()).find("latitude"), std::string::npos);
  const Error cut = error_for("cut.pos", header + good + "2011/09/26 13:02:26.000 49.0 8.4 100\n");
  EXPECT_EQ(cut.where().line, 4);
  EXPECT_NE(std::string(cut.what()).find("Q"), std::string::npos) << cut.what();
  const Error date = error_for("date.pos", header + "2011/13/26 13:02:26.000 49 8 1 1 9\n");
  EXPECT_EQ(date.where().line, 3);
  // Found by fuzz_rtklib_pos: a date shorter than yyyy/mm/dd was cut out of range (a crash).
  const Error short_date = error_for("short.pos", header + "2/09/26 13:0N 49 8 1 1 9\n");
  EXPECT_EQ(short_date.where().line, 3);
  // Found by fuzz_rtklib_pos: week 1772764997 overflowed int in week * 7 (undefined behaviour).
  const Error week = error_for("week.pos", header + "1772764997 133360.000 49 8 1 1 9\n");
  EXPECT_EQ(week.where().line, 3);
  EXPECT_NE(std::string(week.what()).find("week"), std::string::npos) << week.what();
}

}  // namespace
}  // namespace lidar_slam
