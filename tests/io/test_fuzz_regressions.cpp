// Inputs the fuzzers (tests/fuzz/) found to break a reader, kept so the fix stays, plus the
// absurd-size inputs of the reliability issue: each must end in an input Error naming the
// file, never in a crash, a foreign exception or an out-of-memory death.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/labels.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::scratch_dir;
using testing::write_file;

constexpr std::uint64_t kTenGigabytes = 10ULL << 30;

// The Error a call throws; fails the test when it throws nothing or something else.
template <class F>
Error error_of(F&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw a non-lidar_slam exception: " << e.what();
    return Error(ErrorKind::kInternal, "wrong exception");
  }
  ADD_FAILURE() << "did not throw";
  return Error(ErrorKind::kInternal, "no exception");
}

// A file of `size` bytes that starts with `head` and occupies (almost) no disk: the rest is a
// hole made by ftruncate, read back as zeros.
fs::path sparse_file(const fs::path& path, const std::string& head, std::uint64_t size) {
  write_file(path, head);
  const int fd = ::open(path.c_str(), O_WRONLY);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::ftruncate(fd, static_cast<off_t>(size)), 0);
  ::close(fd);
  EXPECT_EQ(fs::file_size(path), size);
  return path;
}

// fuzz_config finding 1: a flow map used as a key used to escape as YAML::TypedBadConversion.
TEST(FuzzRegressionConfig, MapAsKeyIsAnInputErrorAtItsLine) {
  const Error e = error_of([] { parse_config("{ {method: gpf}, odometry: null}\n", "c.yaml"); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, "c.yaml");
  EXPECT_EQ(e.where().line, 1);
}

TEST(FuzzRegressionConfig, NestedMapAsKeyIsAnInputError) {
  const Error e = error_of([] { parse_config("ground:\n  ? [1, 2]\n  : 3\n", "c.yaml"); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().line, 2);
}

// fuzz_pcd finding 2 (minimised): PCL's ASCII reader threw std::length_error out of read_pcd,
// which ended the process through std::terminate.
TEST(FuzzRegressionPcd, AsciiBodyThatMakesPclThrowIsAnInputError) {
  const char kCrash[] =
      "FIELDS x y z ity ring time\n"
      "SIZE 4 4 4 4 4 4\n"
      "TYPE F F F F U F\n"
      "\n"
      "POINTS 3\n"
      "DATA ascii 0.7\n"
      "FIELDSd \n"
      "0\n"
      "ELDS.\n"
      "7 \274\266ELDS\001\024\000 0\n"
      "0 0\n";
  const fs::path path = scratch_dir() / "crash.pcd";
  write_file(path, std::string(kCrash, sizeof(kCrash) - 1));
  const Error e = error_of([&] { read_pcd(path.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path.string());
}

// fuzz_oxts finding 3: a latitude of 42910211 degrees reached GeographicLib, whose ENU
// position came back NaN, so read_gps_log returned a fix at a NaN position.
fs::path oxts_folder(const fs::path& dir, const std::string& lat_lon) {
  fs::create_directories(dir / "data");
  write_file(dir / "data" / "0000000000.txt",
             lat_lon +
                 " 112.83 0.022 1e-05 -1.22 -3.32 1.13 3.51 0.037 -0.038 -0.29 0.037 9.99 -0.30 "
                 "-0.19 9.99 -0.017 0.438 0.145 -0.017 0.021 0.145 0.49 0.068 4 10 4 4 0\n");
  write_file(dir / "timestamps.txt", "2011-09-26 13:02:25.964389445\n");
  return dir;
}

TEST(FuzzRegressionOxts, LatitudeOrLongitudeOutOfRangeIsAnInputErrorAtTheRecord) {
  const fs::path dir = scratch_dir();
  for (const char* lat_lon : {"42910211.804408 8.4228850417969", "49.01 -180.5", "-90.01 8.42"}) {
    const fs::path folder =
        oxts_folder(dir / std::to_string(std::hash<std::string>{}(lat_lon)), lat_lon);
    const Error e = error_of([&] { read_gps_log(folder.string()); });
    EXPECT_EQ(e.kind(), ErrorKind::kInput) << lat_lon;
    EXPECT_EQ(e.where().file, (folder / "data" / "0000000000.txt").string()) << lat_lon;
    EXPECT_EQ(e.where().line, 1) << lat_lon;
  }
  // The limits themselves are valid positions.
  const GpsLog log = read_gps_log(oxts_folder(dir / "edge", "90 -180").string());
  ASSERT_EQ(log.fixes.size(), 1U);
  EXPECT_TRUE(log.fixes[0].enu.allFinite());
}

TEST(AbsurdInput, PcdHeaderClaimingTenToTheTwelvePointsIsRejectedFromTheHeader) {
  const fs::path path = scratch_dir() / "huge.pcd";
  write_file(path,
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
             "WIDTH 1000000000000\nHEIGHT 1\nPOINTS 1000000000000\nDATA binary\n" +
                 std::string(12 * 4, '\0'));
  const Error e = error_of([&] { read_pcd(path.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path.string());
  EXPECT_GT(e.where().line, 0) << e.what();  // names the header line, not just the file
}

TEST(AbsurdInput, AsciiPcdClaimingTenToTheTwelvePointsIsRejected) {
  const fs::path path = scratch_dir() / "huge_ascii.pcd";
  write_file(path,
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
             "POINTS 1000000000000\nDATA ascii\n1 2 3\n");
  const Error e = error_of([&] { read_pcd(path.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path.string());
}

TEST(AbsurdInput, TenGigabyteBinScanIsRejectedBeforeAllocating) {
  const fs::path path =
      sparse_file(scratch_dir() / "huge.bin", std::string(16, '\1'), kTenGigabytes);
  const Error e = error_of([&] { read_kitti_bin(path.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path.string());
  EXPECT_NE(e.message().find("10737418240"), std::string::npos) << e.what();
  fs::remove(path);
}

TEST(AbsurdInput, TenGigabyteBinaryPcdIsRejectedBeforeAllocating) {
  // 671088640 points of 16 bytes: a header that fits the (sparse) file exactly.
  const std::string header =
      "VERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
      "WIDTH 671088640\nHEIGHT 1\nPOINTS 671088640\nDATA binary\n";
  const fs::path path =
      sparse_file(scratch_dir() / "huge.pcd", header, header.size() + kTenGigabytes);
  const Error e = error_of([&] { read_pcd(path.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path.string());
  fs::remove(path);
}

TEST(AbsurdInput, TenGigabyteLabelFileIsRejectedBeforeAllocating) {
  const fs::path path = sparse_file(scratch_dir() / "huge.label", "", kTenGigabytes);
  const Error e = error_of([&] { read_labels(path.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path.string());
  fs::remove(path);
}

}  // namespace
}  // namespace lidar_slam
