#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "io/test_gps_files.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {
namespace {

using gps_test::fresh_dir;
using gps_test::write_text;
namespace fs = std::filesystem;

// A record in dataformat.txt order; only the fields the reader keeps are set.
std::string record(double lat, double lon, double alt, double yaw, double vf, double accuracy,
                   int posmode) {
  std::vector<double> v(30, 0.0);
  v[0] = lat, v[1] = lon, v[2] = alt, v[3] = 0.02, v[4] = -0.01, v[5] = yaw;
  v[8] = vf, v[9] = 0.1, v[10] = -0.05;
  v[23] = accuracy, v[24] = 0.05, v[25] = 4, v[26] = 7, v[27] = posmode;
  std::string out;
  for (double x : v) out += (out.empty() ? "" : " ") + std::to_string(x);
  return out + "\n";
}

fs::path write_oxts(const fs::path& dir, const std::vector<std::string>& records,
                    const std::string& timestamps) {
  const fs::path oxts = dir / "oxts";
  for (std::size_t i = 0; i < records.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof(name), "%010zu.txt", i);
    write_text(oxts / "data" / name, records[i]);
  }
  write_text(oxts / "timestamps.txt", timestamps);
  return oxts;
}

const char* kThreeStamps =
    "2011-09-26 13:04:32.349659964\n2011-09-26 13:04:32.459792166\n"
    "2011-09-26 13:04:32.559701953\n";

TEST(OxtsReader, KnownAnswersForEveryKeptField) {
  const fs::path oxts =
      write_oxts(fresh_dir(),
                 {record(49.011212804408, 8.4228850417969, 112.83, -1.22, 3.5, 0.49, 4),
                  record(49.0112, 8.42289, 112.8, -1.23, 3.6, 0.31, 5),
                  record(49.0113, 8.42290, 112.7, -1.24, 3.7, 0.30, 6)},
                 kThreeStamps);
  const GpsLog log = read_oxts(oxts.string());
  EXPECT_EQ(log.format, "oxts");
  EXPECT_EQ(log.rows_read, 3u);
  ASSERT_EQ(log.fixes.size(), 3u);
  const GpsFix& f = log.fixes[0];
  EXPECT_NEAR(f.stamp, 1317042272.349659964, 1e-6);
  EXPECT_NEAR(log.fixes[1].stamp - f.stamp, 0.110132202, 1e-6);
  EXPECT_DOUBLE_EQ(f.lat_deg, 49.011213);  // std::to_string keeps 6 decimals
  EXPECT_DOUBLE_EQ(f.alt_m, 112.83);
  EXPECT_TRUE(f.has_attitude);
  EXPECT_DOUBLE_EQ(f.roll, 0.02);
  EXPECT_DOUBLE_EQ(f.pitch, -0.01);
  EXPECT_DOUBLE_EQ(f.yaw, -1.22);
  EXPECT_DOUBLE_EQ(f.vf, 3.5);
  EXPECT_DOUBLE_EQ(f.vl, 0.1);
  EXPECT_DOUBLE_EQ(f.vu, -0.05);
  EXPECT_DOUBLE_EQ(f.accuracy_m, 0.49);
  EXPECT_EQ(f.navstat, 4);
  EXPECT_EQ(f.satellites, 7);
  EXPECT_EQ(f.posmode, 4);
  EXPECT_EQ(f.fix, FixQuality::kDgps);
  EXPECT_EQ(log.fixes[1].fix, FixQuality::kRtkFloat);
  EXPECT_EQ(log.fixes[2].fix, FixQuality::kRtkFixed);
  EXPECT_EQ(log.fixes[2].line, 2u);  // the record index, i.e. the frame index
  EXPECT_EQ(f.enu, Eigen::Vector3d::Zero());
}

TEST(OxtsReader, WrongValueCountIsAnErrorWithFileAndLine) {
  std::string short_record = record(49, 8, 100, 0, 0, 0.3, 5);
  short_record.erase(short_record.rfind(' '));  // 29 values
  const fs::path oxts = write_oxts(fresh_dir(), {record(49, 8, 100, 0, 0, 0.3, 5), short_record},
                                   "2011-09-26 13:04:32.3\n2011-09-26 13:04:32.4\n");
  try {
    read_oxts(oxts.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("0000000001.txt:1:"), std::string::npos) << what;
    EXPECT_NE(what.find("found 29"), std::string::npos) << what;
  }
}

TEST(OxtsReader, TimestampProblemsAreErrors) {
  const auto dir = fresh_dir();
  const fs::path two =
      write_oxts(dir / "a", {record(49, 8, 100, 0, 0, 0.3, 5), record(49, 8, 100, 0, 0, 0.3, 5)},
                 "2011-09-26 13:04:32.3\n");
  try {
    read_oxts(two.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    // Record 1 has no time: the error is where its time should be.
    EXPECT_NE(std::string(e.what()).find("timestamps.txt:2: has 1 times but data/ has 2"),
              std::string::npos)
        << e.what();
  }
  const fs::path extra = write_oxts(dir / "c", {record(49, 8, 100, 0, 0, 0.3, 5)},
                                    "2011-09-26 13:04:32.3\n\n2011-09-26 13:04:32.4\n");
  try {
    read_oxts(extra.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("timestamps.txt:3: has 2 times"), std::string::npos)
        << e.what();
  }
  const fs::path garbled =
      write_oxts(dir / "b", {record(49, 8, 100, 0, 0, 0.3, 5), record(49, 8, 100, 0, 0, 0.3, 5)},
                 "2011-09-26 13:04:32.3\n13:04:32.4\n");
  try {
    read_oxts(garbled.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("timestamps.txt:2:"), std::string::npos) << e.what();
  }
}

TEST(OxtsReader, PosmodeZeroIsBelowASingleFix) {
  const fs::path oxts =
      write_oxts(fresh_dir(),
                 {record(49, 8, 100, 0, 0, 0.3, 0), record(49.0001, 8, 100, 0, 0, 0.3, -1),
                  record(49.0002, 8, 100, 0, 0, 0.3, 5)},
                 kThreeStamps);
  const GpsLog strict = read_oxts(oxts.string());
  ASSERT_EQ(strict.fixes.size(), 2u);
  EXPECT_EQ(strict.dropped.at(drop_reason::kBelowMinFix), 1u);
  EXPECT_DOUBLE_EQ(strict.origin_lat, 49.0001);  // origin = first accepted fix
  GpsReadOptions any;
  any.min_fix = FixQuality::kNone;
  EXPECT_EQ(read_oxts(oxts.parent_path().string(), any).fixes.size(), 3u);
}

}  // namespace
}  // namespace lidar_slam
