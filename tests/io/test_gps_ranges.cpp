// Property: every GPS reader (NMEA from GGA or RMC, CSV, OXTS, RTKLIB .pos) accepts exactly the
// positions on Earth and rejects the rest at their line. Random in-range and out-of-range
// latitudes, longitudes and heights (fixed seed) go through each reader as the second fix of a log:
// an in-range one must read back as written with a finite ENU position, any other must be an input
// Error naming the file and line (issue 22: "9000.5,N" used to read as 90.008 deg and a NaN drift).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/nmea_sentence.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using gps_test::fresh_dir;
using gps_test::write_text;

constexpr int kTrials = 300;

// One coordinate as text, and whether it is valid; NMEA's is (d)ddmm.mmmm plus a hemisphere.
struct Angle {
  std::string decimal;   ///< signed degrees, for CSV and OXTS
  std::string nmea;      ///< "ddmm.mmmm,N" (or the negative hemisphere)
  double degrees = 0.0;  ///< what the reader must return when valid
  bool valid = true;
};

// Whole degrees and minutes in units of 1e-4 keep every value exact in both notations. An
// invalid angle is just past the limit (the "9000.5,N" case), far past it, or not finite.
Angle random_angle(std::mt19937& rng, int limit, const char* hemispheres, bool valid) {
  const int kind = valid ? 0 : std::uniform_int_distribution<int>(1, 3)(rng);
  int whole = std::uniform_int_distribution<int>(0, limit - 1)(rng);
  int minutes_e4 = std::uniform_int_distribution<int>(0, 599999)(rng);
  if (valid && std::uniform_int_distribution<int>(0, 9)(rng) == 0) whole = limit, minutes_e4 = 0;
  if (kind == 1) whole = limit, minutes_e4 = std::uniform_int_distribution<int>(1, 599999)(rng);
  if (kind == 2) whole = std::uniform_int_distribution<int>(limit + 1, 10 * limit)(rng);
  const bool negative = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  Angle a;
  a.valid = valid;
  a.degrees = (negative ? -1 : 1) * (whole + minutes_e4 / 600000.0);
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", a.degrees);
  a.decimal = kind == 3 ? "inf" : text;
  std::snprintf(text, sizeof text, "%d%02d.%04d,%c", whole, minutes_e4 / 10000, minutes_e4 % 10000,
                hemispheres[negative ? 1 : 0]);
  a.nmea = kind == 3 ? std::string("nan,") + hemispheres[0] : text;
  return a;
}

struct Height {
  std::string text;
  double metres = 0.0;
  bool valid = true;
};

Height random_height(std::mt19937& rng, bool valid) {
  Height h;
  h.valid = valid;
  const int kind = valid ? 0 : std::uniform_int_distribution<int>(1, 3)(rng);
  const double m = kind == 0 ? std::uniform_real_distribution<double>(kMinHeightM, kMaxHeightM)(rng)
                   : kind == 1
                       ? std::uniform_real_distribution<double>(kMaxHeightM + 0.001, 1e7)(rng)
                       : std::uniform_real_distribution<double>(-1e7, kMinHeightM - 0.001)(rng);
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", m);
  h.text = kind == 3 ? "1e400" : text;
  h.metres = std::strtod(text, nullptr);
  return h;
}

struct Position {
  Angle lat, lon;
  Height height;
  bool valid() const { return lat.valid && lon.valid && height.valid; }
};

// Half the positions valid; an invalid one breaks exactly one of its three values.
Position random_position(std::mt19937& rng) {
  const int broken = std::uniform_int_distribution<int>(-3, 2)(rng);  // < 0: none
  Position p;
  p.lat = random_angle(rng, 90, "NS", broken != 0);
  p.lon = random_angle(rng, 180, "EW", broken != 1);
  p.height = random_height(rng, broken != 2);
  return p;
}

std::string gga(const std::string& time, const std::string& lat, const std::string& lon,
                const std::string& height) {
  return nmea_frame("GPGGA," + time + "," + lat + "," + lon + ",1,08,0.9," + height + ",M,,M,,") +
         "\n";
}

// A reader's log, whose second fix is at `line` of `file`.
struct Written {
  std::string path;  ///< what read_gps_log is given
  std::string file;  ///< the file the error must name
  std::int64_t line = 0;
  bool has_height = true;  ///< false: the format carries none and the reader gives 0
};

Written write_nmea(const fs::path& dir, const Position& p) {
  const std::string path = (dir / "log.nmea").string();
  write_text(path, gga("120000.00", "4900.0000,N", "00825.0000,E", "112.5") +
                       gga("120001.00", p.lat.nmea, p.lon.nmea, p.height.text));
  return {path, path, 2};
}

// A log of RMC only (what a Velodyne's GPS input gets): positions without a height.
Written write_rmc(const fs::path& dir, const Position& p) {
  const std::string path = (dir / "rmc.nmea").string();
  write_text(
      path,
      nmea_frame("GPRMC,120000.00,A,4900.0000,N,00825.0000,E,0.0,0.0,260911,,,A") + "\n" +
          nmea_frame("GPRMC,120001.00,A," + p.lat.nmea + "," + p.lon.nmea + ",0.0,0.0,260911,,,A") +
          "\n");
  return {path, path, 2, false};
}

Written write_csv(const fs::path& dir, const Position& p) {
  const std::string path = (dir / "log.csv").string();
  write_text(path, "time,lat,lon,alt\n0,49,8.4,112.5\n1," + p.lat.decimal + "," + p.lon.decimal +
                       "," + p.height.text + "\n");
  return {path, path, 3};
}

// RTKLIB .pos (rtkpost's latitude/longitude/height layout): the reader checks latitude and
// longitude itself, and accept_fixes the height for it.
Written write_rtklib(const fs::path& dir, const Position& p) {
  const std::string path = (dir / "log.pos").string();
  const std::string tail = " 1 9 0.01 0.01 0.02 0 0 0 0.00 0.0\n";
  write_text(path,
             "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp)\n"
             "%  GPST latitude(deg) longitude(deg) height(m) Q ns sdn(m) sde(m) sdu(m) sdne(m) "
             "sdeu(m) sdun(m) age(s) ratio\n"
             "2011/09/26 13:02:40.000 49.0 8.4 112.5" +
                 tail + "2011/09/26 13:02:40.100 " + p.lat.decimal + " " + p.lon.decimal + " " +
                 p.height.text + tail);
  return {path, path, 4};
}

std::string oxts_record(const std::string& lat, const std::string& lon, const std::string& alt) {
  std::string record = lat + " " + lon + " " + alt;
  for (int i = 3; i < 30; ++i) record += i == 25 || i == 26 || i == 27 ? " 4" : " 0.1";
  return record + "\n";
}

Written write_oxts(const fs::path& dir, const Position& p) {
  const fs::path folder = dir / "oxts";
  write_text(folder / "data" / "0000000000.txt", oxts_record("49", "8.4", "112.5"));
  write_text(folder / "data" / "0000000001.txt",
             oxts_record(p.lat.decimal, p.lon.decimal, p.height.text));
  write_text(folder / "timestamps.txt",
             "2011-09-26 13:04:32.349659964\n2011-09-26 13:04:32.459792166\n");
  return {folder.string(), (folder / "data" / "0000000001.txt").string(), 1};
}

void check_reader(Written (*write)(const fs::path&, const Position&), const char* name) {
  std::mt19937 rng(22);
  const fs::path dir = fresh_dir() / name;
  int valid = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    Position p = random_position(rng);
    const Written w = write(dir, p);
    if (!w.has_height) p.height = {"0", 0.0, true};
    const std::string shown = std::string(name) + " trial " + std::to_string(trial) + ": " +
                              p.lat.nmea + " " + p.lon.decimal + " " + p.height.text;
    try {
      const GpsLog log = read_gps_log(w.path);
      EXPECT_TRUE(p.valid()) << shown << " was accepted";
      ASSERT_EQ(log.fixes.size(), 2U) << shown;
      EXPECT_NEAR(log.fixes[1].lat_deg, p.lat.degrees, 1e-9) << shown;
      EXPECT_NEAR(log.fixes[1].lon_deg, p.lon.degrees, 1e-9) << shown;
      EXPECT_NEAR(log.fixes[1].alt_m, p.height.metres, 1e-9) << shown;
      EXPECT_TRUE(log.fixes[1].enu.allFinite()) << shown;
      ++valid;
    } catch (const Error& e) {
      EXPECT_FALSE(p.valid()) << shown << " was rejected: " << e.what();
      EXPECT_EQ(e.kind(), ErrorKind::kInput) << shown;
      EXPECT_EQ(e.where().file, w.file) << shown;
      EXPECT_EQ(e.where().line, w.line) << shown << ": " << e.what();
    }
  }
  // Both sides of the property were exercised.
  EXPECT_GT(valid, kTrials / 4) << name;
  EXPECT_LT(valid, kTrials * 3 / 4) << name;
}

TEST(GpsRanges, NmeaAcceptsExactlyThePositionsOnEarth) { check_reader(write_nmea, "nmea"); }
TEST(GpsRanges, NmeaRmcOnlyAcceptsExactlyThePositionsOnEarth) { check_reader(write_rmc, "rmc"); }
TEST(GpsRanges, CsvAcceptsExactlyThePositionsOnEarth) { check_reader(write_csv, "csv"); }
TEST(GpsRanges, RtklibPosAcceptsExactlyThePositionsOnEarth) {
  check_reader(write_rtklib, "rtklib");
}
TEST(GpsRanges, OxtsAcceptsExactlyThePositionsOnEarth) { check_reader(write_oxts, "oxts"); }

// The case of the issue, by hand: 9000.5,N is 90.008 deg.
TEST(GpsRanges, NmeaLatitudeJustPastThePoleIsAnErrorAtItsLine) {
  const fs::path dir = fresh_dir();
  const std::string path = (dir / "pole.nmea").string();
  write_text(path, gga("120000.00", "4900.0000,N", "00825.0000,E", "112.5") +
                       gga("120001.00", "9000.5,N", "00825.0000,E", "112.5"));
  try {
    read_gps_log(path);
    ADD_FAILURE() << "9000.5,N was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(e.message().find("latitude 90.00833333"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lidar_slam
