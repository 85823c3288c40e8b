#include <gtest/gtest.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/ply_io.h>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lidar_slam/io/labels.h"
#include "lidar_slam/report/ground_views.h"

namespace lidar_slam {
namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<std::uint8_t>(s[at + i]);
  return v;
}

const std::uint8_t* bytes(const std::string& s) {
  return reinterpret_cast<const std::uint8_t*>(s.data());
}

TEST(Png, ChecksumsKnownAnswers) {
  const std::string digits = "123456789";
  EXPECT_EQ(crc32(bytes(digits), digits.size()), 0xCBF43926U);
  const std::string wiki = "Wikipedia";
  EXPECT_EQ(adler32(bytes(wiki), wiki.size()), 0x11E60398U);
}

/// Walks the chunks, checks every CRC and inflates the stored blocks.
std::vector<std::uint8_t> decode_stored_png(const std::string& png, int& width, int& height) {
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  std::string zlib;
  for (std::size_t at = 8; at < png.size();) {
    const std::uint32_t length = be32(png, at);
    const std::string type = png.substr(at + 4, 4);
    EXPECT_EQ(be32(png, at + 8 + length), crc32(bytes(png) + at + 4, length + 4)) << type;
    if (type == "IHDR") {
      width = static_cast<int>(be32(png, at + 8));
      height = static_cast<int>(be32(png, at + 12));
      EXPECT_EQ(png[at + 16], 8);  // bit depth
      EXPECT_EQ(png[at + 17], 2);  // RGB
    }
    if (type == "IDAT") zlib += png.substr(at + 8, length);
    at += 12 + length;
  }
  EXPECT_EQ(zlib.substr(0, 2), std::string("\x78\x01", 2));
  std::vector<std::uint8_t> raw;
  std::size_t at = 2;
  for (bool last = false; !last;) {
    last = (zlib[at] & 1) != 0;
    EXPECT_EQ(zlib[at] & 6, 0);  // stored
    const std::size_t n = static_cast<std::uint8_t>(zlib[at + 1]) |
                          (static_cast<std::size_t>(static_cast<std::uint8_t>(zlib[at + 2])) << 8);
    const std::size_t nn = static_cast<std::uint8_t>(zlib[at + 3]) |
                           (static_cast<std::size_t>(static_cast<std::uint8_t>(zlib[at + 4])) << 8);
    EXPECT_EQ(n ^ nn, 0xFFFFU);
    raw.insert(raw.end(), bytes(zlib) + at + 5, bytes(zlib) + at + 5 + n);
    at += 5 + n;
  }
  EXPECT_EQ(be32(zlib, at), adler32(raw.data(), raw.size()));
  EXPECT_EQ(at + 4, zlib.size());
  return raw;
}

TEST(Png, RoundTripSmallAndMultiBlock) {
  for (int width : {2, 300}) {
    const int height = width == 2 ? 2 : 200;  // 300 x 200 x 3 bytes needs several blocks
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(width * height * 3));
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 7 % 251);
    int w = 0, h = 0;
    const std::vector<std::uint8_t> raw = decode_stored_png(encode_png(width, height, rgb), w, h);
    EXPECT_EQ(w, width);
    EXPECT_EQ(h, height);
    ASSERT_EQ(raw.size(), static_cast<std::size_t>((width * 3 + 1) * height));
    for (int y = 0; y < height; ++y) {
      const std::size_t line = static_cast<std::size_t>(y * (width * 3 + 1));
      EXPECT_EQ(raw[line], 0);  // filter: none
      EXPECT_EQ(0, std::memcmp(raw.data() + line + 1,
                               rgb.data() + static_cast<std::size_t>(y * width * 3),
                               static_cast<std::size_t>(width * 3)));
    }
  }
}

RangeImage two_by_two() {
  RangeImage image;
  image.rows = 2;
  image.cols = 2;
  image.range = {5.F, 6.F, std::numeric_limits<float>::infinity(), 7.F};
  image.point = {{5, 0, -1}, {6, 0, -1}, Eigen::Vector3f::Constant(NAN), {7, 0, 2}};
  image.time.assign(4, NAN);
  image.source_index = {0, 1, -1, 2};
  return image;
}

TEST(GroundViews, ClassesColoursPlyAndRangeImage) {
  const RangeImage image = two_by_two();
  GroundLabels g;
  g.rows = 2;
  g.cols = 2;
  g.cells = {GroundLabel::kGround, GroundLabel::kNonGround, GroundLabel::kNoReturn,
             GroundLabel::kGround};
  const auto plain = classify_cells(image, g, {});
  EXPECT_EQ(plain, (std::vector<CellClass>{CellClass::kGround, CellClass::kNonGround,
                                           CellClass::kNoReturn, CellClass::kGround}));
  const auto scored =
      classify_cells(image, g, {label_id::kRoad, label_id::kSidewalk, label_id::kBuilding});
  EXPECT_EQ(scored, (std::vector<CellClass>{CellClass::kGround, CellClass::kMissedGround,
                                            CellClass::kNoReturn, CellClass::kFalseGround}));
  const std::string ply = ground_ply(image, scored, {7, "refined"});
  EXPECT_NE(ply.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(ply.find("comment lidar_slam ground labels, vehicle frame, frame 7, method refined\n"),
            std::string::npos);
  EXPECT_NE(ply.find("element vertex 3\n"), std::string::npos);
  // Decoded by hand: 24 bytes a point, little-endian.
  const std::size_t body = ply.find("end_header\n") + 11;
  ASSERT_EQ(ply.size() - body, 3u * 24u);
  const auto f32 = [&](std::size_t at) {
    std::uint32_t bits = 0;
    for (int k = 3; k >= 0; --k) bits = (bits << 8) | static_cast<std::uint8_t>(ply[at + k]);
    float v = 0;
    std::memcpy(&v, &bits, 4);
    return v;
  };
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<std::uint8_t>(ply[at + k]);
    return v;
  };
  const float xs[] = {5, 6, 7}, zs[] = {-1, -1, 2};
  const std::uint8_t labels[] = {1, 4, 3};  // ground, missed ground, false ground
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t at = body + 24 * k;
    EXPECT_EQ(f32(at), xs[k]);
    EXPECT_EQ(f32(at + 8), zs[k]);
    const Rgb c = cell_colour(static_cast<CellClass>(labels[k]));
    EXPECT_EQ(static_cast<std::uint8_t>(ply[at + 12]), c.r);
    EXPECT_EQ(static_cast<std::uint8_t>(ply[at + 15]), labels[k]);
    EXPECT_EQ(u32(at + 16), 7u);  // frame
    EXPECT_EQ(u32(at + 20), k);   // the point's index in the scan
  }
  int w = 0, h = 0;
  const auto raw = decode_stored_png(range_image_png(image, scored, 3), w, h);
  EXPECT_EQ(w, 2);
  EXPECT_EQ(h, 6);
  // Top pixel row shows image row 1: no return (black), then false ground (red).
  EXPECT_EQ(raw[1], 0);
  EXPECT_EQ(raw[4], 225);
  // Bottom pixel row shows row 0: ground (yellow), missed ground (green).
  const std::size_t bottom = 5 * 7;
  EXPECT_EQ(raw[bottom + 1], 235);
  EXPECT_EQ(raw[bottom + 5], 200);
}

/// Field `name` of point `k` of a PCL cloud as a double, whatever its stored type.
double field_value(const pcl::PCLPointCloud2& cloud, const std::string& name, std::size_t k) {
  for (const auto& f : cloud.fields) {
    if (f.name != name) continue;
    const std::uint8_t* at = cloud.data.data() + k * cloud.point_step + f.offset;
    switch (f.datatype) {
      case pcl::PCLPointField::UINT8:
        return *at;
      case pcl::PCLPointField::INT32: {
        std::int32_t v = 0;
        std::memcpy(&v, at, 4);
        return v;
      }
      case pcl::PCLPointField::UINT32: {
        std::uint32_t v = 0;
        std::memcpy(&v, at, 4);
        return v;
      }
      case pcl::PCLPointField::FLOAT32: {
        float v = 0;
        std::memcpy(&v, at, 4);
        return v;
      }
      default:
        ADD_FAILURE() << name << " has datatype " << int(f.datatype);
        return NAN;
    }
  }
  ADD_FAILURE() << "no field " << name;
  return NAN;
}

// PCL's own PLY reader (what PCL and Open3D users load it with) gets the points, their
// labels, frame and point indices back.
TEST(GroundViews, PclReadsTheBinaryPlyWithLabelAndSourceIndices) {
  const RangeImage image = two_by_two();
  GroundLabels g;
  g.rows = 2;
  g.cols = 2;
  g.cells = {GroundLabel::kGround, GroundLabel::kNonGround, GroundLabel::kNoReturn,
             GroundLabel::kGround};
  const auto classes =
      classify_cells(image, g, {label_id::kRoad, label_id::kSidewalk, label_id::kBuilding});
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "ground_views_pcl.ply";
  std::ofstream(file, std::ios::binary) << ground_ply(image, classes, {12, "gpf"});
  pcl::PCLPointCloud2 cloud;
  ASSERT_EQ(pcl::io::loadPLYFile(file.string(), cloud), 0);
  ASSERT_EQ(cloud.width * cloud.height, 3u);
  const double xs[] = {5, 6, 7}, labels[] = {1, 4, 3};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(field_value(cloud, "x", k), xs[k]);
    EXPECT_EQ(field_value(cloud, "label", k), labels[k]);
    EXPECT_EQ(field_value(cloud, "frame", k), 12.0);
    EXPECT_EQ(field_value(cloud, "point", k), static_cast<double>(k));
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace lidar_slam
