#include <gtest/gtest.h>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::write_text;

GpsLog read(const std::string& text, FixQuality min_fix = FixQuality::kSingle) {
  const auto path = write_text(fresh_dir() / "log.csv", text);
  GpsReadOptions options;
  options.min_fix = min_fix;
  return read_gps_csv(path, options);
}

// Runs `read` and returns the error, or fails the test when there is none.
Error error_of(const std::string& text) {
  try {
    read(text);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return Error(ErrorKind::kInternal, "none");
}

TEST(CsvGpsReader, KnownAnswerWithAliasesAnyOrderAndComments) {
  const GpsLog log = read(
      "# exported by a logger\n"
      "Latitude, longitude ,t,height,acc,quality\n"
      "49.0112128,8.4228850,100.25,112.8,0.03,4\n"
      "\n"
      "# a comment between rows\n"
      "49.0112200,8.4228900,100.35,112.9,,\n");
  EXPECT_EQ(log.format, "csv");
  ASSERT_EQ(log.fixes.size(), 2u);
  EXPECT_EQ(log.rows_read, 2u);
  const GpsFix& a = log.fixes[0];
  EXPECT_DOUBLE_EQ(a.stamp, 100.25);
  EXPECT_DOUBLE_EQ(a.lat_deg, 49.0112128);
  EXPECT_DOUBLE_EQ(a.lon_deg, 8.4228850);
  EXPECT_DOUBLE_EQ(a.alt_m, 112.8);
  EXPECT_DOUBLE_EQ(a.accuracy_m, 0.03);
  EXPECT_EQ(a.fix, FixQuality::kRtkFixed);
  EXPECT_EQ(a.line, 3u);
  EXPECT_EQ(log.fixes[1].fix, FixQuality::kSingle);  // empty fix field: a plain fix
  EXPECT_EQ(log.fixes[1].accuracy_m, -1.0);
  EXPECT_NEAR(log.fixes[1].enu.y(), 0.0000072 * 111200, 0.01);
}

TEST(CsvGpsReader, MissingColumnNamesFileLineAndColumn) {
  const Error e = error_of("time,lat,lon\n1,49,8\n");
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().line, 1);
  const std::string what = e.what();
  EXPECT_NE(what.find("log.csv:1:"), std::string::npos) << what;
  EXPECT_NE(what.find("'alt'"), std::string::npos) << what;
}

TEST(CsvGpsReader, BadNumberAndFieldCountAreErrorsWithLine) {
  const Error bad = error_of("time,lat,lon,alt\n1,49,8,100\n2,49.x,8,100\n");
  EXPECT_EQ(bad.where().line, 3);
  EXPECT_NE(bad.message().find("49.x"), std::string::npos) << bad.what();
  const Error short_row = error_of("time,lat,lon,alt\n1,49,8\n");
  EXPECT_EQ(short_row.where().line, 2);
  EXPECT_EQ(error_of("").where().line, -1);
}

TEST(CsvGpsReader, FixColumnDropsNoFixAndBelowMinFix) {
  const GpsLog log = read(
      "time,lat,lon,alt,fix\n"
      "1,,,,0\n"  // no fix: the position may be empty
      "1.5,49,8,100,none\n"
      "2,49,8,100,1\n"
      "3,49,8,100,float\n"
      "4,49,8,100,fixed\n",
      FixQuality::kRtkFloat);
  ASSERT_EQ(log.fixes.size(), 2u);
  EXPECT_EQ(log.dropped.at(drop_reason::kNoFix), 2u);
  EXPECT_EQ(log.dropped.at(drop_reason::kBelowMinFix), 1u);
  EXPECT_EQ(log.fixes[0].fix, FixQuality::kRtkFloat);
  EXPECT_EQ(log.fixes[1].fix, FixQuality::kRtkFixed);
}

TEST(CsvGpsReader, DateTimeStampsAndWhitespaceSeparation) {
  const GpsLog log = read(
      "timestamp lat lon alt\n"
      "2011-09-26T13:04:32.5 49.0 8.0 100\n");
  ASSERT_EQ(log.fixes.size(), 1u);
  EXPECT_DOUBLE_EQ(log.fixes[0].stamp, 1317042272.5);
}

}  // namespace
}  // namespace lidar_slam
