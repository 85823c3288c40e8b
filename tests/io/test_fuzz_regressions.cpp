// Inputs the fuzzers (tests/fuzz/) found to break a reader, kept so the fix stays, plus the
// absurd-size inputs of the reliability issue: each must end in an input Error naming the
// file, never in a crash, a foreign exception or an out-of-memory death.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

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

// Issue 26: the finding-2 seed with POINTS 3 changed to POINTS 0. The row check then checked
// no row, PCL parsed the body anyway and read memory the input never set (segfault in
// `lidar_slam run`, allocation-size-too-big under ASan). ASCII bodies are now parsed by
// read_pcd itself; the first row beyond the promised 0 points is the error.
TEST(FuzzRegressionPcd, Issue26PointsZeroWithRowsIsAnErrorAtTheFirstRow) {
  const std::string path = std::string(LIDAR_SLAM_SOURCE_DIR) +
                           "/tests/fuzz/corpus/fuzz_pcd/issue26_points0_segfault.pcd";
  ASSERT_EQ(fs::file_size(path), 121U);
  const Error e = error_of([&] { read_pcd(path); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, path);
  EXPECT_EQ(e.where().line, 7) << e.what();
  EXPECT_NE(e.message().find("beyond the 0 points"), std::string::npos) << e.what();
}

// Every variant of the issue-26 input: the header of the crash file (DATA on line 6), then a
// body; each must be an input Error at the line named, with the fragment in its message.
struct PcdVariant {
  const char* name;
  std::string counts;  ///< the header lines between TYPE and DATA (the crash file: "\nPOINTS 0")
  std::string body;
  std::int64_t line;
  const char* fragment;
};

std::string crash_header(const std::string& counts) {
  return "FIELDS x y z ity ring time\nSIZE 4 4 4 4 4 4\nTYPE F F F F U F\n" + counts +
         "\nDATA ascii 0.7\n";
}

const std::string kRow = "1.25000000 2.50000000 3.75000000 10.0000000 5 0.10000000\n";

TEST(FuzzRegressionPcd, EveryVariantOfTheIssue26InputIsAnErrorAtItsLine) {
  const std::vector<PcdVariant> variants = {
      {"points 0, one row", "\nPOINTS 0", kRow, 7, "beyond the 0 points"},
      {"points 0, the crash body", "\nPOINTS 0", "FIELDSd \n0\n", 7, "beyond the 0 points"},
      {"width x height != points", "WIDTH 2\nHEIGHT 1\nPOINTS 3", kRow + kRow + kRow, 6,
       "WIDTH x HEIGHT = 2 but POINTS = 3"},
      {"no points line, width x height 2", "WIDTH 2\nHEIGHT 1", kRow + kRow + kRow, 9,
       "beyond the 2 points"},
      {"truncated: fewer rows", "\nPOINTS 3", kRow + kRow, 9, "ends after 2 rows"},
      {"truncated: a short last row", "\nPOINTS 2", kRow + "1.25000000 2.50000000 3.7", 8,
       "has 3 values"},
      {"far fewer bytes than points", "\nPOINTS 20", kRow, 5, "only 57 bytes"},
      {"extra rows", "\nPOINTS 1", kRow + "\n  \r\n" + kRow, 10, "beyond the 1 points"},
      {"extra value", "\nPOINTS 1", "1 2 3 4 5 0.1 7\n", 7, "has 7 values"},
      {"word for a number", "\nPOINTS 2", kRow + "1.25 2.5 abc 10 5 0.1\n", 8,
       "value 3 of the row ('abc', field 'z', TYPE F SIZE 4) is not a number"},
      {"number with junk", "\nPOINTS 1", "1 2 3 4 5 0.1x\n", 7, "'0.1x'"},
      {"NUL inside a number", "\nPOINTS 1", std::string("1 2 3\0 4 5 0.1\n", 15), 7,
       "not a number"},
      {"negative unsigned", "\nPOINTS 1", "1 2 3 4 -5 0.1\n", 7, "out of range"},
      {"unsigned beyond 32 bits", "\nPOINTS 1", "1 2 3 4 4294967296 0.1\n", 7, "out of range"},
      {"fraction in an integer", "\nPOINTS 1", "1 2 3 4 5.5 0.1\n", 7, "not a number"},
      {"float beyond float32", "\nPOINTS 1", "1e39 2 3 4 5 0.1\n", 7, "out of range"},
      {"ring beyond int16", "\nPOINTS 1", "1 2 3 4 40000 0.1\n", 7, "ring 40000"},
      {"a line of 10000 digits", "\nPOINTS 1", std::string(10000, '7') + "\n", 7,
       "line longer than"},
  };
  const fs::path dir = scratch_dir();
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const PcdVariant& v = variants[i];
    const fs::path path = dir / ("variant" + std::to_string(i) + ".pcd");
    write_file(path, crash_header(v.counts) + v.body);
    const Error e = error_of([&] { read_pcd(path.string()); });
    EXPECT_EQ(e.kind(), ErrorKind::kInput) << v.name;
    EXPECT_EQ(e.where().file, path.string()) << v.name;
    EXPECT_EQ(e.where().line, v.line) << v.name << ": " << e.what();
    EXPECT_NE(e.message().find(v.fragment), std::string::npos) << v.name << ": " << e.what();
  }
}

// The same header with a body that keeps its promise reads, blank lines, CRLF, a '+' sign, an
// underflowing float (zero, not an error) and a NaN time included; POINTS 0 without rows is
// an empty scan.
TEST(FuzzRegressionPcd, Issue26HeaderWithAValidBodyReads) {
  const fs::path path = scratch_dir() / "valid.pcd";
  write_file(path, crash_header("\nPOINTS 2") + "\n" + kRow + "  \r\n+4 -5 1e-60 7 32767 nan\r\n");
  const Scan two = read_pcd(path.string());
  ASSERT_EQ(two.points.size(), 2U);
  EXPECT_EQ(two.points[0].x, 1.25F);
  EXPECT_EQ(two.points[0].ring, 5);
  EXPECT_EQ(two.points[0].time, 0.1F);
  EXPECT_EQ(two.points[1].x, 4.F);
  EXPECT_EQ(two.points[1].y, -5.F);
  EXPECT_EQ(two.points[1].z, 0.F);
  EXPECT_EQ(two.points[1].ring, 32767);
  EXPECT_TRUE(std::isnan(two.points[1].time));
  write_file(path, crash_header("\nPOINTS 0") + "\n \n");
  EXPECT_TRUE(read_pcd(path.string()).points.empty());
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

// Issue 22: a record file named with 21 digits made std::stoull throw std::out_of_range
// (exit 1, "internal error"); it is a record out of sequence like any other.
TEST(FuzzRegressionOxts, RecordNamedWithTwentyOneDigitsIsAnInputError) {
  const fs::path folder = oxts_folder(scratch_dir(), "49.01 8.42");
  const fs::path odd = folder / "data" / "123456789012345678901.txt";
  fs::copy_file(folder / "data" / "0000000000.txt", odd);
  write_file(folder / "timestamps.txt",
             "2011-09-26 13:02:25.964389445\n2011-09-26 13:02:26.064389445\n");
  const Error e = error_of([&] { read_gps_log(folder.string()); });
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, odd.string()) << e.what();
  EXPECT_NE(e.message().find("expected record 1"), std::string::npos) << e.what();
}

// Issue 22: an unreadable data/ folder made directory_iterator throw filesystem_error (exit
// 1). The tests run as root, which reads any folder whatever its mode, so the child process
// is left no free file descriptor instead: opening data/ then fails (EMFILE) at the same
// call a missing permission fails. Exit 0: an input Error naming the folder.
TEST(FuzzRegressionOxts, UnlistableDataFolderIsAnInputError) {
  const fs::path folder = oxts_folder(scratch_dir(), "49.01 8.42");
  const std::string data = (folder / "data").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit none{0, 0};
    setrlimit(RLIMIT_NOFILE, &none);
    int code = 3;
    try {
      read_gps_log(folder.string());
    } catch (const Error& e) {
      code = e.kind() == ErrorKind::kInput && e.where().file == data ? 0 : 1;
    } catch (...) {
      code = 2;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: wrong Error, 2: another exception, 3: no error";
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
