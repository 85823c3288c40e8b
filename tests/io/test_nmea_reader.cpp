#include <gtest/gtest.h>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/nmea_sentence.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::write_text;

// The textbook GGA/RMC pair (NMEA 0183 documentation examples) with their published checksums.
const char* kGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47";
const char* kRmc = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";

std::string line(const std::string& body) { return nmea_frame(body) + "\n"; }

GpsLog read(const std::string& text, FixQuality min_fix = FixQuality::kSingle) {
  const auto path = write_text(fresh_dir() / "log.nmea", text);
  GpsReadOptions options;
  options.min_fix = min_fix;
  return read_nmea(path, options);
}

std::size_t dropped(const GpsLog& log, const char* reason) {
  const auto it = log.dropped.find(reason);
  return it == log.dropped.end() ? 0 : it->second;
}

TEST(NmeaSentence, ChecksumMatchesPublishedExamples) {
  EXPECT_EQ(nmea_frame("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), kGga);
  EXPECT_TRUE(nmea_unframe(kRmc)->checksum_ok);
  EXPECT_FALSE(nmea_unframe("$GPRMC,123519,A*00")->checksum_ok);
  EXPECT_FALSE(nmea_unframe("GPRMC,123519").has_value());
}

TEST(NmeaReader, GgaKnownAnswerWithoutRmcIsSecondsOfDay) {
  const GpsLog log = read(std::string(kGga) + "\n");
  ASSERT_EQ(log.fixes.size(), 1u);
  const GpsFix& f = log.fixes[0];
  EXPECT_EQ(log.format, "nmea");
  EXPECT_DOUBLE_EQ(f.lat_deg, 48.0 + 7.038 / 60.0);
  EXPECT_DOUBLE_EQ(f.lon_deg, 11.0 + 31.0 / 60.0);
  EXPECT_NEAR(f.alt_m, 545.4 + 46.9, 1e-9);  // MSL height + geoid separation
  EXPECT_EQ(f.fix, FixQuality::kSingle);
  EXPECT_EQ(f.satellites, 8);
  EXPECT_DOUBLE_EQ(f.hdop, 0.9);
  EXPECT_EQ(f.line, 1u);
  EXPECT_DOUBLE_EQ(f.stamp, 12 * 3600 + 35 * 60 + 19);
  EXPECT_FALSE(log.dated);
  ASSERT_EQ(log.notes.size(), 1u);
  EXPECT_NE(log.notes[0].find("seconds of day"), std::string::npos);
}

TEST(NmeaReader, RmcDateIsAppliedToGga) {
  const GpsLog log = read(std::string(kRmc) + "\n" + kGga + "\n");
  ASSERT_EQ(log.fixes.size(), 1u);
  EXPECT_TRUE(log.dated);
  EXPECT_TRUE(log.notes.empty());
  EXPECT_DOUBLE_EQ(log.fixes[0].stamp, 764426119.0);  // 1994-03-23 12:35:19 UTC
}

TEST(NmeaReader, GgaBeforeTheFirstRmcTakesItsDate) {
  const GpsLog log = read(std::string(kGga) + "\n" + kRmc + "\n");
  ASSERT_EQ(log.fixes.size(), 1u);
  EXPECT_DOUBLE_EQ(log.fixes[0].stamp, 764426119.0);
}

TEST(NmeaReader, BadChecksumIsDroppedAndCounted) {
  std::string corrupted = kGga;
  corrupted[20] = '9';  // one digit of the latitude changed in transit
  const GpsLog log = read(corrupted + "\n" +
                          line("GPGGA,123520,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"));
  EXPECT_EQ(log.fixes.size(), 1u);
  EXPECT_EQ(dropped(log, drop_reason::kBadChecksum), 1u);
  EXPECT_EQ(log.rows_read, 2u);
  EXPECT_DOUBLE_EQ(log.fixes[0].stamp, 12 * 3600 + 35 * 60 + 20);
}

TEST(NmeaReader, NoFixIsDroppedEvenWithEmptyFields) {
  const GpsLog log = read(line("GPGGA,123519,,,,,0,00,99.99,,,,,,") +
                              line("GPGGA,123520,4807.038,N,01131.000,E,0,05,1.0,545.4,M,46.9,M,,"),
                          FixQuality::kNone);
  EXPECT_TRUE(log.fixes.empty());
  EXPECT_EQ(dropped(log, drop_reason::kNoFix), 2u);
}

TEST(NmeaReader, TalkersHemispheresEmptyFieldsAndCrlf) {
  const GpsLog log = read(
      nmea_frame("GNGGA,000001.50,3351.5000,S,15112.0000,W,4,,,12.5,M,,M,,") + "\r\n" +
      nmea_frame("GLGGA,000002.50,3351.5000,S,15112.0000,W,5,12,0.6,12.5,M,-1.5,M,,") + "\r\n");
  ASSERT_EQ(log.fixes.size(), 2u);
  const GpsFix& a = log.fixes[0];
  EXPECT_DOUBLE_EQ(a.lat_deg, -(33.0 + 51.5 / 60.0));
  EXPECT_DOUBLE_EQ(a.lon_deg, -(151.0 + 12.0 / 60.0));
  EXPECT_EQ(a.fix, FixQuality::kRtkFixed);
  EXPECT_EQ(a.satellites, -1);
  EXPECT_EQ(a.hdop, -1.0);
  EXPECT_DOUBLE_EQ(a.alt_m, 12.5);  // no geoid separation: the MSL height is kept
  EXPECT_DOUBLE_EQ(a.stamp, 1.5);
  EXPECT_EQ(log.fixes[1].fix, FixQuality::kRtkFloat);
  EXPECT_DOUBLE_EQ(log.fixes[1].alt_m, 11.0);
}

TEST(NmeaReader, MidnightRolloverWithAndWithoutRmc) {
  const std::string before = "GPGGA,235959.50,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,";
  const std::string after = "GPGGA,000000.50,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,";
  // The GGA just after midnight still meets the previous day's RMC.
  const GpsLog dated =
      read(line("GPRMC,235959.50,A,4807.038,N,01131.000,E,,,311220,,") + line(before) +
           line(after) + line("GPRMC,000000.50,A,4807.038,N,01131.000,E,,,010121,,"));
  ASSERT_EQ(dated.fixes.size(), 2u);
  EXPECT_DOUBLE_EQ(dated.fixes[0].stamp, 1609459199.5);  // 2020-12-31 23:59:59.5 UTC
  EXPECT_DOUBLE_EQ(dated.fixes[1].stamp, 1609459200.5);

  const GpsLog undated = read(line(before) + line(after));
  ASSERT_EQ(undated.fixes.size(), 2u);
  EXPECT_DOUBLE_EQ(undated.fixes[1].stamp - undated.fixes[0].stamp, 1.0);
}

TEST(NmeaReader, MinFixAndOtherSentences) {
  const GpsLog log =
      read(line("GPGSV,3,1,11,03,03,111,00,04,15,270,00,06,01,010,00,13,06,292,00") +
               line("GPGGA,123519,4807.038,N,01131.000,E,2,08,0.9,545.4,M,46.9,M,,") +
               line("GPGGA,123520,4807.038,N,01131.000,E,5,08,0.9,545.4,M,46.9,M,,") +
               line("GPGST,123520,,,,,0.012,0.016,0.030") + "not nmea\n",
           FixQuality::kRtkFloat);
  ASSERT_EQ(log.fixes.size(), 1u);
  EXPECT_EQ(log.fixes[0].fix, FixQuality::kRtkFloat);
  EXPECT_NEAR(log.fixes[0].accuracy_m, std::sqrt((0.012 * 0.012 + 0.016 * 0.016) / 2), 1e-12);
  EXPECT_EQ(dropped(log, drop_reason::kBelowMinFix), 1u);
  EXPECT_EQ(dropped(log, drop_reason::kNotASentence), 1u);
  EXPECT_EQ(log.rows_read, 3u);  // two GGA + the stray line; GSV and GST are not rows
}

TEST(NmeaReader, MalformedNumberIsAnErrorWithLine) {
  try {
    read(line("GPRMC,123519,A,4807.038,N,01131.000,E,,,230394,,") +
         line("GPGGA,123519,48x7.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("log.nmea:2:"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("48x7.038"), std::string::npos) << e.what();
  }
}

// A log of RMC alone (what a Velodyne's GPS input gets) has its positions from RMC, at
// height 0 (RMC has none), and says so.
TEST(NmeaReader, RmcOnlyLogTakesItsPositionsFromRmc) {
  const GpsLog log = read(std::string(kRmc) + "\n");
  ASSERT_EQ(log.fixes.size(), 1u);
  EXPECT_NEAR(log.fixes[0].lat_deg, 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_NEAR(log.fixes[0].lon_deg, 11.0 + 31.0 / 60.0, 1e-12);
  EXPECT_EQ(log.fixes[0].alt_m, 0.0);
  EXPECT_EQ(log.rows_read, 1u);
  ASSERT_EQ(log.notes.size(), 1u);
  EXPECT_NE(log.notes[0].find("positions from RMC"), std::string::npos);
  // Status V (no fix) is dropped as such.
  const GpsLog void_log = read(line("GPRMC,123519,V,4807.038,N,01131.000,E,,,230394,,"));
  EXPECT_TRUE(void_log.fixes.empty());
  EXPECT_EQ(dropped(void_log, drop_reason::kNoFix), 1u);
}

TEST(NmeaReader, BannerBeforeTheSentencesIsStillNmea) {
  const auto path =
      write_text(fresh_dir() / "log.txt",
                 std::string("u-blox AG - www.u-blox.com\n") + kRmc + "\n" + kGga + "\n");
  const GpsLog log = read_gps_log(path);
  EXPECT_EQ(log.format, "nmea");
  EXPECT_EQ(log.fixes.size(), 1u);
  EXPECT_EQ(dropped(log, drop_reason::kNotASentence), 1u);
}

TEST(NmeaReader, OutOfRangeIntegersAreErrorsNotOverflow) {
  EXPECT_THROW(read(line("GPGGA,123519,4807.038,N,01131.000,E,1e12,08,0.9,545.4,M,46.9,M,,")),
               Error);
  EXPECT_THROW(read(line("GPGGA,123519,4807.038,N,01131.000,E,1,9e99,0.9,545.4,M,46.9,M,,")),
               Error);
}

}  // namespace
}  // namespace lidar_slam
