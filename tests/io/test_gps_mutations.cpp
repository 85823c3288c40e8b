// Damaged input must end in an input Error (or a clean read), never a crash, a hang or another
// exception type: valid files of every format are mutated at random (fixed seed) and re-read.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/kitti_calib.h"
#include "lidar_slam/io/trajectory_io.h"

namespace lidar_slam {
namespace {

using gps_test::write_text;

std::string mutate(std::string text, std::mt19937& rng) {
  static const std::string kAlphabet = "0123456789.,-+eE$*#\n\r \tNSEWnaif";
  std::uniform_int_distribution<int> edits(1, 4), kind(0, 2);
  for (int e = edits(rng); e > 0 && !text.empty(); --e) {
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
    const char c =
        kAlphabet[std::uniform_int_distribution<std::size_t>(0, kAlphabet.size() - 1)(rng)];
    switch (kind(rng)) {
      case 0:
        text[at] = c;
        break;
      case 1:
        text.insert(at, 1, c);
        break;
      default:
        text.erase(at, 1);
        break;
    }
  }
  return text;
}

// Returns how many mutants were rejected with an Error.
int count_errors(const std::string& valid, const std::string& path,
                 const std::function<void(const std::string&)>& read) {
  std::mt19937 rng(1234);
  int errors = 0;
  for (int i = 0; i < 120; ++i) {
    write_text(path, mutate(valid, rng));
    try {
      read(path);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput) << e.what();
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an input Error: " << e.what();
    }
  }
  return errors;
}

TEST(GpsMutations, EveryReaderRejectsDamageCleanly) {
  const auto dir = gps_test::fresh_dir();
  const std::string nmea =
      "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A\n"
      "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\n";
  const std::string csv = "time,lat,lon,alt,fix,accuracy\n1.5,49.01,8.42,112.8,4,0.02\n";
  const std::string tum = "# t x y z qx qy qz qw\n1.5 1 2 3 0 0 0.5 0.8660254\n";
  const std::string kitti = "1 0 0 0.5 0 1 0 1.5 0 0 1 -2\n";
  const std::string calib = "calib_time: x\nR: 1 0 0 0 1 0 0 0 1\nT: -0.8 0.3 -0.8\n";
  GpsReadOptions any;
  any.min_fix = FixQuality::kNone;
  const auto gps = [&](const std::string& p) { read_gps_log(p, any); };
  // Checksums catch nearly all NMEA damage, so few NMEA mutants end in errors; the other formats
  // have no redundancy and most damage is an error there.
  count_errors(nmea, (dir / "m.nmea").string(), gps);
  EXPECT_GT(count_errors(csv, (dir / "m.csv").string(), gps), 20);
  EXPECT_GT(
      count_errors(tum, (dir / "m.tum").string(), [](const std::string& p) { read_trajectory(p); }),
      20);
  EXPECT_GT(count_errors(kitti, (dir / "m.txt").string(),
                         [](const std::string& p) { read_trajectory(p); }),
            20);
  EXPECT_GT(count_errors(calib, (dir / "calib.txt").string(),
                         [](const std::string& p) { read_kitti_rigid_calib(p); }),
            20);
}

TEST(GpsMutations, OxtsRecordDamageIsAnError) {
  const auto dir = gps_test::fresh_dir();
  write_text(dir / "oxts" / "timestamps.txt", "2011-09-26 13:04:32.349659964\n");
  std::string record = "49.011212804408 8.4228850417969 112.83492279053";
  for (int i = 3; i < 30; ++i) record += i == 27 ? " 5" : " 0.5";
  std::mt19937 rng(99);
  int errors = 0;
  for (int i = 0; i < 120; ++i) {
    write_text(dir / "oxts" / "data" / "0000000000.txt", mutate(record, rng) + "\n");
    try {
      read_oxts((dir / "oxts").string());
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput) << e.what();
      ++errors;
    }
  }
  EXPECT_GT(errors, 12);
}

}  // namespace
}  // namespace lidar_slam
