#include "lidar_slam/io/time_parse.h"

#include <gtest/gtest.h>

namespace lidar_slam {
namespace {

TEST(DaysFromCivil, KnownDates) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(1969, 12, 31), -1);
  EXPECT_EQ(days_from_civil(2000, 3, 1), 11017);
  EXPECT_EQ(days_from_civil(2011, 9, 26), 15243);  // 1317042272 s / 86400 rounded down
}

TEST(ParseDatetime, KittiStampToEpochSeconds) {
  // date -u -d '2011-09-26 13:04:32' +%s = 1317042272
  const auto t = parse_datetime_seconds("2011-09-26 13:04:32.349659964");
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 1317042272.349659964, 1e-6);
}

TEST(ParseDatetime, AcceptsIsoSeparatorNoFractionAndSurroundingSpace) {
  EXPECT_EQ(parse_datetime_seconds("1970-01-01T00:00:10"), 10.0);
  EXPECT_EQ(parse_datetime_seconds("  1970-01-02 00:00:00.5\r\n"), 86400.5);
}

TEST(ParseDatetime, LeapDayOnlyInLeapYears) {
  EXPECT_TRUE(parse_datetime_seconds("2012-02-29 00:00:00").has_value());
  EXPECT_TRUE(parse_datetime_seconds("2000-02-29 00:00:00").has_value());
  EXPECT_FALSE(parse_datetime_seconds("2011-02-29 00:00:00").has_value());
  EXPECT_FALSE(parse_datetime_seconds("1900-02-29 00:00:00").has_value());
}

TEST(ParseDatetime, RejectsMalformedText) {
  for (const char* bad : {"", "12.5", "2011-13-01 00:00:00", "2011-04-31 00:00:00",
                          "2011-09-26 24:00:00", "2011-09-26 13:60:00", "2011-09-26 13:04:32.",
                          "2011-09-26 13:04:32.12x", "2011/09/26 13:04:32", "2011-09-26"}) {
    EXPECT_FALSE(parse_datetime_seconds(bad).has_value()) << bad;
  }
}

}  // namespace
}  // namespace lidar_slam
