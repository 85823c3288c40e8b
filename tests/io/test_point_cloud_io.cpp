#include "lidar_slam/io/point_cloud_io.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "expect_input_error.h"
#include "lidar_slam/common/error.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::bytes_of;
using testing::input_error_of;
using testing::scratch_dir;
using testing::write_file;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

Point make_point(float x, float y, float z, float intensity, std::int16_t ring = -1,
                 float time = kNaN) {
  Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.intensity = intensity;
  p.ring = ring;
  p.time = time;
  return p;
}

std::string floats(std::initializer_list<float> values) {
  std::string out;
  for (const float v : values) out += bytes_of(v);
  return out;
}

std::string pcd_header(const std::string& fields, const std::string& sizes,
                       const std::string& types, std::size_t points, const std::string& data) {
  const std::string n = std::to_string(points);
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         sizes + "\nTYPE " + types + "\nWIDTH " + n +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " + data + "\n";
}

TEST(KittiBin, RoundTripKeepsEveryValue) {
  const fs::path file = scratch_dir() / "scan.bin";
  const std::vector<Point> points = {make_point(1.5F, -2.25F, 0.125F, 0.5F),
                                     make_point(-80.F, 3.F, -1.75F, 1.F),
                                     make_point(0.F, 0.F, 0.001F, 0.F)};
  write_kitti_bin(file.string(), points);
  EXPECT_EQ(fs::file_size(file), 3 * 16U);
  const Scan scan = read_kitti_bin(file.string());
  ASSERT_EQ(scan.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(scan.points[i].x, points[i].x);
    EXPECT_EQ(scan.points[i].y, points[i].y);
    EXPECT_EQ(scan.points[i].z, points[i].z);
    EXPECT_EQ(scan.points[i].intensity, points[i].intensity);
    EXPECT_EQ(scan.points[i].ring, -1);
    EXPECT_TRUE(std::isnan(scan.points[i].time));
  }
  EXPECT_FALSE(scan.has_ring);
  EXPECT_FALSE(scan.has_time);
  EXPECT_EQ(scan.path, file.string());
}

TEST(KittiBin, TruncatedRecordIsAnErrorAtItsOffset) {
  const fs::path file = scratch_dir() / "cut.bin";
  write_file(file, floats({1, 2, 3, 0.5F, 4, 5, 6, 0.25F}) + "\x01\x02\x03\x04\x05");
  const Error e = input_error_of([&] { read_kitti_bin(file.string()); });
  EXPECT_EQ(e.where().file, file.string());
  EXPECT_EQ(e.where().offset, 32);
  EXPECT_NE(e.message().find("multiple of 16"), std::string::npos) << e.message();
}

TEST(KittiBin, NonFiniteAndOriginPointsAreDroppedAndCounted) {
  const fs::path file = scratch_dir() / "dirty.bin";
  write_file(file, floats({1, 2, 3, 0.1F, kNaN, 1, 1, 0,    1, kInf, 1, 0,
                           0, 0, 0, 0,    4,    5, 6, 0.2F, 1, 1,    1, -kInf}));
  const Scan scan = read_kitti_bin(file.string());
  ASSERT_EQ(scan.points.size(), 2U);
  EXPECT_EQ(scan.points[0].x, 1.F);
  EXPECT_EQ(scan.points[1].x, 4.F);
  EXPECT_EQ(scan.dropped_nonfinite, 3U);
  EXPECT_EQ(scan.dropped_origin, 1U);
}

TEST(KittiBin, AReusedScanIsReadExactlyAsAFreshOne) {
  // Across chunks (4096 records each) and over a scan that held more points, with rings,
  // times and counts of its own: none of it may leak into the new scan.
  std::vector<Point> big, small;
  for (int i = 0; i < 9000; ++i) {
    big.push_back(make_point(1.F + static_cast<float>(i), 2.F, 3.F, 0.5F));
  }
  for (int i = 0; i < 5000; ++i) {
    small.push_back(make_point(-1.F, static_cast<float>(i) * 0.01F, 0.5F, 0.25F));
  }
  const fs::path dir = scratch_dir();
  const fs::path big_file = dir / "big.bin", small_file = dir / "small.bin";
  write_kitti_bin(big_file.string(), big);
  write_kitti_bin(small_file.string(), small);
  write_file(dir / "dirty.bin", floats({1, 2, 3, 0.1F, kNaN, 1, 1, 0, 0, 0, 0, 0}));
  Scan reused;
  reused.points.assign(12000, make_point(7.F, 7.F, 7.F, 7.F, 3, 0.05F));
  reused.has_ring = reused.has_time = true;
  reused.index = 9;
  reused.dropped_origin = 4;
  for (const fs::path& file : {big_file, small_file, dir / "dirty.bin", big_file}) {
    read_kitti_bin(file.string(), reused);
    const Scan fresh = read_kitti_bin(file.string());
    ASSERT_EQ(reused.points.size(), fresh.points.size()) << file;
    for (std::size_t i = 0; i < fresh.points.size(); ++i) {
      ASSERT_EQ(reused.points[i].x, fresh.points[i].x) << file << " point " << i;
      ASSERT_EQ(reused.points[i].y, fresh.points[i].y);
      ASSERT_EQ(reused.points[i].z, fresh.points[i].z);
      ASSERT_EQ(reused.points[i].intensity, fresh.points[i].intensity);
      ASSERT_EQ(reused.points[i].ring, -1);
      ASSERT_TRUE(std::isnan(reused.points[i].time));
    }
    EXPECT_FALSE(reused.has_ring);
    EXPECT_FALSE(reused.has_time);
    EXPECT_EQ(reused.index, 0U);
    EXPECT_EQ(reused.path, file.string());
    EXPECT_EQ(reused.dropped_nonfinite, fresh.dropped_nonfinite);
    EXPECT_EQ(reused.dropped_origin, fresh.dropped_origin);
  }
  EXPECT_EQ(small.size(), read_kitti_bin(small_file.string()).points.size());
}

TEST(KittiBin, EmptyFileIsAnEmptyScan) {
  const fs::path file = scratch_dir() / "empty.bin";
  write_file(file, "");
  EXPECT_TRUE(read_kitti_bin(file.string()).points.empty());
}

TEST(KittiBin, MissingFileIsAnInputError) {
  const Error e = input_error_of([] { read_kitti_bin("/nonexistent/dir/0001.bin"); });
  EXPECT_EQ(e.where().file, "/nonexistent/dir/0001.bin");
}

TEST(Pcd, RoundTripKeepsRingAndTime) {
  const fs::path file = scratch_dir() / "scan.pcd";
  const std::vector<Point> points = {make_point(1.5F, -2.25F, 0.125F, 12.F, 0, 0.F),
                                     make_point(-80.F, 3.F, -1.75F, 255.F, 63, 0.0999F),
                                     make_point(2.F, 2.F, 2.F, 0.F, -1, kNaN)};
  write_pcd(file.string(), points);
  const Scan scan = read_pcd(file.string());
  EXPECT_TRUE(scan.has_ring);
  EXPECT_TRUE(scan.has_time);
  ASSERT_EQ(scan.points.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(scan.points[i].x, points[i].x);
    EXPECT_EQ(scan.points[i].y, points[i].y);
    EXPECT_EQ(scan.points[i].z, points[i].z);
    EXPECT_EQ(scan.points[i].intensity, points[i].intensity);
    EXPECT_EQ(scan.points[i].ring, points[i].ring);
  }
  EXPECT_EQ(scan.points[1].time, 0.0999F);
  EXPECT_TRUE(std::isnan(scan.points[2].time));
}

TEST(Pcd, WriterDeclaresTheDocumentedFields) {
  const fs::path file = scratch_dir() / "scan.pcd";
  write_pcd(file.string(), {make_point(1, 2, 3, 4)});
  std::ifstream in(file);
  std::string header((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(header.find("FIELDS x y z intensity ring time\n"), std::string::npos) << header;
  EXPECT_NE(header.find("DATA binary\n"), std::string::npos) << header;
}

TEST(Pcd, ReadsBinaryWithAnyIntRingAndDoubleTime) {
  const fs::path file = scratch_dir() / "typed.pcd";
  std::string data;
  for (std::uint16_t i = 0; i < 3; ++i) {
    data +=
        floats({1.F + i, 2.F, 3.F, 0.5F}) + bytes_of<std::uint16_t>(i * 7U) + bytes_of(0.01 * i);
  }
  write_file(
      file, pcd_header("x y z intensity ring t", "4 4 4 4 2 8", "F F F F U F", 3, "binary") + data);
  const Scan scan = read_pcd(file.string());
  ASSERT_EQ(scan.points.size(), 3U);
  EXPECT_TRUE(scan.has_ring);
  EXPECT_TRUE(scan.has_time);
  EXPECT_EQ(scan.points[2].x, 3.F);
  EXPECT_EQ(scan.points[2].ring, 14);
  EXPECT_FLOAT_EQ(scan.points[2].time, 0.02F);
  EXPECT_EQ(scan.points[1].intensity, 0.5F);
}

TEST(Pcd, ReadsAsciiAndDropsNanAndInf) {
  const fs::path file = scratch_dir() / "ascii.pcd";
  write_file(file,
             pcd_header("x y z intensity ring time", "4 4 4 4 1 4", "F F F F I F", 5, "ascii") +
                 "1 2 3 10 0 0.0\n"
                 "nan 2 3 10 1 0.01\n"
                 "4 inf 6 10 2 0.02\n"
                 "0 0 0 0 3 0.03\n"
                 "-7.5 8.25 -9 20 4 0.04\n");
  const Scan scan = read_pcd(file.string());
  ASSERT_EQ(scan.points.size(), 2U);
  EXPECT_EQ(scan.points[1].x, -7.5F);
  EXPECT_EQ(scan.points[1].y, 8.25F);
  EXPECT_EQ(scan.points[1].intensity, 20.F);
  EXPECT_EQ(scan.points[1].ring, 4);
  EXPECT_FLOAT_EQ(scan.points[1].time, 0.04F);
  EXPECT_EQ(scan.dropped_nonfinite, 2U);
  EXPECT_EQ(scan.dropped_origin, 1U);
}

// read_pcd parses ASCII bodies itself (issue 26); on what PCL writes it must give exactly the
// values PCL's own reader gives, at any precision and magnitude.
TEST(Pcd, AsciiWrittenByPclReadsAsPclReadsIt) {
  std::mt19937 rng(26);
  std::uniform_real_distribution<float> mantissa(-1.F, 1.F);
  std::uniform_int_distribution<int> exponent(-30, 30);
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int i = 0; i < 2000; ++i) {
    pcl::PointXYZI p;
    p.x = std::ldexp(mantissa(rng), exponent(rng));
    p.y = 100.F * mantissa(rng);
    p.z = std::ldexp(mantissa(rng), -exponent(rng));
    p.intensity = static_cast<float>(i % 256);
    cloud.push_back(p);
  }
  for (const int precision : {3, 8, 9}) {
    const fs::path file = scratch_dir() / ("pcl_ascii" + std::to_string(precision) + ".pcd");
    ASSERT_EQ(pcl::PCDWriter().writeASCII(file.string(), cloud, precision), 0);
    pcl::PointCloud<pcl::PointXYZI> by_pcl;
    ASSERT_EQ(pcl::PCDReader().read(file.string(), by_pcl), 0);
    const Scan scan = read_pcd(file.string());
    ASSERT_EQ(scan.points.size() + scan.dropped_origin, by_pcl.size()) << precision;
    std::size_t j = 0;
    for (const pcl::PointXYZI& p : by_pcl) {
      if (p.x == 0.F && p.y == 0.F && p.z == 0.F) continue;
      const Point& q = scan.points[j++];
      ASSERT_EQ(q.x, p.x) << precision << " point " << j;
      ASSERT_EQ(q.y, p.y) << precision << " point " << j;
      ASSERT_EQ(q.z, p.z) << precision << " point " << j;
      ASSERT_EQ(q.intensity, p.intensity) << precision << " point " << j;
    }
  }
}

TEST(Pcd, ReadsBinaryCompressedWrittenByPcl) {
  const fs::path file = scratch_dir() / "compressed.pcd";
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (int i = 0; i < 100; ++i) {
    pcl::PointXYZI p;
    p.x = 0.5F * i;
    p.y = -1.F * i;
    p.z = 0.25F;
    p.intensity = static_cast<float>(i % 7);
    cloud.push_back(p);
  }
  ASSERT_EQ(pcl::PCDWriter().writeBinaryCompressed(file.string(), cloud), 0);
  const Scan scan = read_pcd(file.string());
  ASSERT_EQ(scan.points.size(), 100U);
  EXPECT_FALSE(scan.has_ring);
  EXPECT_FALSE(scan.has_time);
  EXPECT_EQ(scan.points[99].x, 49.5F);
  EXPECT_EQ(scan.points[99].y, -99.F);
  EXPECT_EQ(scan.points[99].intensity, 1.F);
}

TEST(Pcd, ReadsBinaryWrittenByPclWithPaddingAndMultiValueFields) {
  // PCL writes PointXYZINormal with "_" padding fields and COUNT > 1: the direct binary
  // reader must find x, y, z and intensity at the offsets PCL meant.
  const fs::path file = scratch_dir() / "normals.pcd";
  pcl::PointCloud<pcl::PointXYZINormal> cloud;
  for (int i = 0; i < 5; ++i) {
    pcl::PointXYZINormal p;
    p.x = 1.F + i;
    p.y = -2.F * i;
    p.z = 0.5F;
    p.intensity = 10.F * i;
    p.normal_x = p.normal_y = 0.F;
    p.normal_z = 1.F;
    p.curvature = 0.25F;
    cloud.push_back(p);
  }
  ASSERT_EQ(pcl::PCDWriter().writeBinary(file.string(), cloud), 0);
  const Scan scan = read_pcd(file.string());
  ASSERT_EQ(scan.points.size(), 5U);
  EXPECT_EQ(scan.points[4].x, 5.F);
  EXPECT_EQ(scan.points[4].y, -8.F);
  EXPECT_EQ(scan.points[4].z, 0.5F);
  EXPECT_EQ(scan.points[4].intensity, 40.F);
}

TEST(Pcd, ReadsOrganizedCloudsAndOldHeaderSpellings) {
  const fs::path file = scratch_dir() / "organized.pcd";
  write_file(file,
             "VERSION .5\nCOLUMNS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT "
             "2\nPOINTS 4\nDATA binary\n" +
                 floats({1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0}));
  const Scan scan = read_pcd(file.string());
  ASSERT_EQ(scan.points.size(), 4U);
  EXPECT_EQ(scan.points[3].x, 4.F);
}

TEST(Pcd, InconsistentHeadersAreErrorsAtTheirLine) {
  const fs::path file = scratch_dir() / "bad.pcd";
  write_file(file,
             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 0 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(input_error_of([&] { read_pcd(file.string()); }).where().line, 4);
  write_file(file, "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n");
  const Error sizes = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_NE(sizes.message().find("SIZE lists 2 values for 3 FIELDS"), std::string::npos)
      << sizes.message();
  write_file(file, "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(input_error_of([&] { read_pcd(file.string()); }).where().line, 3);
  write_file(file, "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 1\nDATA ascii\n1 2 3\n");
  const Error width = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_NE(width.message().find("WIDTH x HEIGHT = 2 but POINTS = 1"), std::string::npos)
      << width.message();
  // PCL stops at lines it does not know and then reads the data as garbage (a crash found
  // by fuzzing binary_compressed input), so they are rejected before PCL sees them.
  write_file(file,
             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nVEM-2M-2M\nDATA ascii\n1 2 3\n");
  const Error unknown = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_EQ(unknown.where().line, 5);
  write_file(file, "FIELDS x y z\nSIZE 4 4 4\n  \nTYPE F F F\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(input_error_of([&] { read_pcd(file.string()); }).where().line, 3);
}

TEST(Pcd, ToleratesTrailingBytesAndDropsTheOriginPoint) {
  // The shape of the shared KITTI drive's files: a (0,0,0,0) last point and zero padding.
  const fs::path file = scratch_dir() / "kitti_like.pcd";
  const std::string data = floats({1, 2, 3, 0.5F, 4, 5, 6, 0.25F, 0, 0, 0, 0});
  write_file(file, pcd_header("x y z intensity", "4 4 4 4", "F F F F", 3, "binary") + data +
                       std::string(3907, '\0'));
  const Scan scan = read_pcd(file.string());
  EXPECT_EQ(scan.points.size(), 2U);
  EXPECT_EQ(scan.dropped_origin, 1U);
  EXPECT_EQ(scan.points[1].z, 6.F);
}

TEST(Pcd, HeaderPromisingMorePointsThanDataIsAnErrorAtTheEnd) {
  const fs::path file = scratch_dir() / "short.pcd";
  const std::string header = pcd_header("x y z intensity", "4 4 4 4", "F F F F", 10, "binary");
  write_file(file, header + floats({1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 0}));
  const Error e = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_EQ(e.where().offset, static_cast<std::int64_t>(header.size() + 48));
  EXPECT_NE(e.message().find("10 points"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("7 missing"), std::string::npos) << e.message();
}

TEST(Pcd, AsciiWithFewerLinesThanPointsNamesTheLine) {
  const fs::path file = scratch_dir() / "short_ascii.pcd";
  write_file(file, pcd_header("x y z", "4 4 4", "F F F", 3, "ascii") +
                       "1.000 2.000 3.000\n4.000 5.000 6.000\n");
  const Error e = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_EQ(e.where().line, 13);  // header is 10 lines, data 2, the missing point on line 13
  EXPECT_NE(e.message().find("promises 3 points but the data ends after 2 rows"), std::string::npos)
      << e.message();
}

TEST(Pcd, AbsurdPointCountsAreErrorsNotAllocations) {
  const fs::path dir = scratch_dir();
  write_file(dir / "huge.pcd",
             pcd_header("x y z", "4 4 4", "F F F", 4000000000U, "binary") + floats({1, 2, 3}));
  const Error huge = input_error_of([&] { read_pcd((dir / "huge.pcd").string()); });
  EXPECT_NE(huge.message().find("4000000000 points"), std::string::npos) << huge.message();

  write_file(dir / "overflow.pcd",
             "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1000000000000\nHEIGHT "
             "1\nPOINTS 1000000000000\nDATA binary\n");
  const Error overflow = input_error_of([&] { read_pcd((dir / "overflow.pcd").string()); });
  EXPECT_EQ(overflow.where().line, 5);

  write_file(dir / "ascii_huge.pcd",
             pcd_header("x y z", "4 4 4", "F F F", 4000000000U, "ascii") + "1 2 3\n");
  const Error ascii = input_error_of([&] { read_pcd((dir / "ascii_huge.pcd").string()); });
  EXPECT_NE(ascii.message().find("4000000000 ascii points"), std::string::npos) << ascii.message();

  // Three values of at least two bytes each cannot fit in "1 2 3\n4 5 6\n" three times.
  write_file(dir / "ascii_tight.pcd",
             pcd_header("x y z", "4 4 4", "F F F", 3, "ascii") + "1 2 3\n4 5 6\n");
  const Error tight = input_error_of([&] { read_pcd((dir / "ascii_tight.pcd").string()); });
  EXPECT_NE(tight.message().find("3 ascii points of 3 values but only 12 bytes"), std::string::npos)
      << tight.message();
}

TEST(Pcd, CorruptCompressedSizesAreErrors) {
  const fs::path file = scratch_dir() / "bad_compressed.pcd";
  const std::string header = pcd_header("x y z", "4 4 4", "F F F", 2, "binary_compressed");
  write_file(file, header + bytes_of<std::uint32_t>(1000) + bytes_of<std::uint32_t>(24) + "xx");
  const Error cut = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_NE(cut.message().find("cut off"), std::string::npos) << cut.message();

  write_file(file,
             header + bytes_of<std::uint32_t>(2) + bytes_of<std::uint32_t>(4000000000U) + "xx");
  const Error big = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_EQ(big.where().offset, static_cast<std::int64_t>(header.size() + 4));
  EXPECT_NE(big.message().find("impossible"), std::string::npos) << big.message();

  write_file(file, header + bytes_of<std::uint32_t>(2) + bytes_of<std::uint32_t>(30) + "xx");
  const Error mismatch = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_NE(mismatch.message().find("does not match"), std::string::npos) << mismatch.message();
}

TEST(Pcd, NotAPcdIsAnError) {
  const fs::path file = scratch_dir() / "garbage.pcd";
  write_file(file, std::string(5000, 'x'));
  const Error garbage = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_EQ(garbage.where().line, 1);
  EXPECT_NE(garbage.message().find("not a PCD header"), std::string::npos) << garbage.message();
  EXPECT_LT(garbage.message().size(), 100U);
  write_file(file, "# only comments\nVERSION 0.7\n");
  const Error no_data = input_error_of([&] { read_pcd(file.string()); });
  EXPECT_NE(no_data.message().find("no DATA line"), std::string::npos) << no_data.message();
}

TEST(Pcd, MissingCoordinateOrWrongFieldTypeIsAnError) {
  const fs::path dir = scratch_dir();
  write_file(dir / "no_z.pcd", pcd_header("x y", "4 4", "F F", 1, "ascii") + "1 2\n");
  const Error no_z = input_error_of([&] { read_pcd((dir / "no_z.pcd").string()); });
  EXPECT_NE(no_z.message().find("'z'"), std::string::npos) << no_z.message();

  write_file(dir / "float_ring.pcd",
             pcd_header("x y z ring", "4 4 4 4", "F F F F", 1, "ascii") + "1 2 3 4.5\n");
  const Error ring = input_error_of([&] { read_pcd((dir / "float_ring.pcd").string()); });
  EXPECT_NE(ring.message().find("ring"), std::string::npos) << ring.message();
}

TEST(ReadScan, DispatchesOnExtension) {
  const fs::path dir = scratch_dir();
  write_kitti_bin((dir / "a.BIN").string(), {make_point(1, 2, 3, 4)});
  write_pcd((dir / "b.pcd").string(), {make_point(5, 6, 7, 8, 2, 0.F)});
  EXPECT_EQ(read_scan((dir / "a.BIN").string()).points.at(0).x, 1.F);
  EXPECT_EQ(read_scan((dir / "b.pcd").string()).points.at(0).ring, 2);
  write_file(dir / "c.txt", "1 2 3\n");
  const Error e = input_error_of([&] { read_scan((dir / "c.txt").string()); });
  EXPECT_NE(e.message().find(".txt"), std::string::npos) << e.message();
}

}  // namespace
}  // namespace lidar_slam
