#include "lidar_slam/report/ground_views.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/labels.h"

namespace lidar_slam {

std::vector<CellClass> classify_cells(const RangeImage& image, const GroundLabels& ground,
                                      const std::vector<std::uint32_t>& labels) {
  std::vector<CellClass> out(ground.cells.size(), CellClass::kNoReturn);
  for (std::size_t cell = 0; cell < out.size(); ++cell) {
    if (!image.valid(static_cast<int>(cell))) continue;
    const bool called = ground.cells[cell] == GroundLabel::kGround;
    out[cell] = called ? CellClass::kGround : CellClass::kNonGround;
    const std::int32_t source = image.source_index[cell];
    if (labels.empty() || source < 0 || static_cast<std::size_t>(source) >= labels.size()) continue;
    const bool truth = is_ground_label(labels[static_cast<std::size_t>(source)]);
    if (called && !truth) out[cell] = CellClass::kFalseGround;
    if (!called && truth) out[cell] = CellClass::kMissedGround;
  }
  return out;
}

Rgb cell_colour(CellClass c) {
  switch (c) {
    case CellClass::kGround:
      return {235, 190, 20};
    case CellClass::kNonGround:
      return {50, 100, 210};
    case CellClass::kFalseGround:
      return {225, 30, 30};
    case CellClass::kMissedGround:
      return {40, 200, 60};
    case CellClass::kNoReturn:
      break;
  }
  return {0, 0, 0};
}

namespace {

/// Little-endian bytes of a float, uint32 or int32 (the PLY header says binary_little_endian).
template <typename T>
void put_le(std::string& out, T value) {
  static_assert(sizeof(T) == 4, "4-byte fields only");
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, 4);
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xFFU));
}

std::string ply_header(std::size_t count, const PlySource& source) {
  std::ostringstream out;
  out << "ply\nformat binary_little_endian 1.0\n"
      << "comment lidar_slam ground labels, vehicle frame, frame " << source.frame << ", method "
      << source.method << "\n"
      << "comment label: 1 ground (yellow), 2 non-ground (blue), 3 false ground (red), "
         "4 missed ground (green)\n"
      << "comment point: index of the point in the frame's scan\n"
      << "element vertex " << count << "\n"
      << "property float x\nproperty float y\nproperty float z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "property uchar label\nproperty uint frame\nproperty int point\nend_header\n";
  return out.str();
}

}  // namespace

std::string ground_ply(const RangeImage& image, const std::vector<CellClass>& classes,
                       const PlySource& source) {
  std::size_t count = 0;
  for (CellClass c : classes) count += c != CellClass::kNoReturn;
  std::string out = ply_header(count, source);
  for (std::size_t cell = 0; cell < classes.size(); ++cell) {
    if (classes[cell] == CellClass::kNoReturn) continue;
    const Eigen::Vector3f& p = image.point[cell];
    const Rgb c = cell_colour(classes[cell]);
    for (const float v : {p.x(), p.y(), p.z()}) put_le(out, v);
    for (const std::uint8_t b : {c.r, c.g, c.b, static_cast<std::uint8_t>(classes[cell])}) {
      out.push_back(static_cast<char>(b));
    }
    put_le(out, source.frame);
    put_le(out, image.source_index[cell]);
  }
  return out;
}

std::string range_image_png(const RangeImage& image, const std::vector<CellClass>& classes,
                            int row_scale) {
  const int scale = std::max(1, row_scale);
  const int height = image.rows * scale;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(image.cols) *
                                static_cast<std::size_t>(height) * 3);
  for (int y = 0; y < height; ++y) {
    const int row = image.rows - 1 - y / scale;  // row 0 (lowest beam) at the bottom
    for (int col = 0; col < image.cols; ++col) {
      const Rgb c = cell_colour(classes[static_cast<std::size_t>(image.index(row, col))]);
      const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.cols) +
                              static_cast<std::size_t>(col)) *
                             3;
      rgb[at] = c.r;
      rgb[at + 1] = c.g;
      rgb[at + 2] = c.b;
    }
  }
  return encode_png(image.cols, height, rgb);
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFU] ^ (crc >> 8);
  return ~crc;
}

std::uint32_t adler32(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint32_t kMod = 65521;
  std::uint32_t a = 1, b = 0;
  for (std::size_t i = 0; i < size; ++i) {
    a = (a + data[i]) % kMod;
    b = (b + a) % kMod;
  }
  return (b << 16) | a;
}

namespace {

void put_u32_be(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFFU);
}

void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_u32_be(out, static_cast<std::uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  put_u32_be(out, crc32(reinterpret_cast<const std::uint8_t*>(body.data()), body.size()));
}

}  // namespace

std::string encode_png(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    throw Error(ErrorKind::kInternal, "encode_png: pixel buffer does not match the size");
  }
  // Scanlines, each behind filter type 0 (none).
  const std::size_t stride = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> raw;
  raw.reserve((stride + 1) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    raw.push_back(0);
    const auto* row = rgb.data() + static_cast<std::size_t>(y) * stride;
    raw.insert(raw.end(), row, row + stride);
  }
  // zlib: header (deflate, 32K window, no dictionary, check bits), stored blocks, Adler-32.
  std::string zlib("\x78\x01", 2);
  constexpr std::size_t kMaxBlock = 65535;
  for (std::size_t at = 0; at < raw.size() || at == 0; at += kMaxBlock) {
    const std::size_t n = std::min(kMaxBlock, raw.size() - at);
    const bool last = at + n >= raw.size();
    zlib += static_cast<char>(last ? 1 : 0);
    zlib += static_cast<char>(n & 0xFFU);
    zlib += static_cast<char>((n >> 8) & 0xFFU);
    zlib += static_cast<char>(~n & 0xFFU);
    zlib += static_cast<char>((~n >> 8) & 0xFFU);
    zlib.append(reinterpret_cast<const char*>(raw.data() + at), n);
    if (last) break;
  }
  put_u32_be(zlib, adler32(raw.data(), raw.size()));

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  put_u32_be(header, static_cast<std::uint32_t>(width));
  put_u32_be(header, static_cast<std::uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bit, RGB, deflate, no filter, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", zlib);
  put_chunk(png, "IEND", "");
  return png;
}

}  // namespace lidar_slam
