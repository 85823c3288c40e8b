// PCD scans: check_pcd_layout first makes sure the header's promise fits in the file; binary
// data is then read in one piece, ascii by our own row parser (pcd_ascii.cpp), and only
// binary_compressed through PCL's reader (its LZF decoder); the fields are copied into Points
// by name, whatever their types.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>
#include <exception>
#include <fstream>
#include <new>
#include <optional>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "pcd_ascii.h"
#include "pcd_layout.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

namespace {

using pcl::PCLPointField;

template <class T>
double load(const std::uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return static_cast<double>(value);
}

bool is_integer_type(std::uint8_t type) {
  return type != PCLPointField::FLOAT32 && type != PCLPointField::FLOAT64;
}

// One named field of a PCL blob, read as a double whatever its stored type.
struct FieldReader {
  std::uint32_t offset = 0;
  std::uint8_t type = PCLPointField::FLOAT32;

  double at(const std::uint8_t* point) const {
    const std::uint8_t* p = point + offset;
    switch (type) {
      case PCLPointField::INT8:
        return load<std::int8_t>(p);
      case PCLPointField::UINT8:
        return load<std::uint8_t>(p);
      case PCLPointField::INT16:
        return load<std::int16_t>(p);
      case PCLPointField::UINT16:
        return load<std::uint16_t>(p);
      case PCLPointField::INT32:
        return load<std::int32_t>(p);
      case PCLPointField::UINT32:
        return load<std::uint32_t>(p);
      case PCLPointField::INT64:
        return load<std::int64_t>(p);
      case PCLPointField::UINT64:
        return load<std::uint64_t>(p);
      case PCLPointField::FLOAT64:
        return load<double>(p);
      default:
        return load<float>(p);
    }
  }
};

std::optional<FieldReader> find_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const PCLPointField& f : blob.fields) {
    if (f.name == name) return FieldReader{f.offset, f.datatype};
  }
  return std::nullopt;
}

FieldReader require_float_field(const pcl::PCLPointCloud2& blob, const std::string& name,
                                const std::string& path, const detail::PcdLayout& layout) {
  const std::optional<FieldReader> field = find_field(blob, name);
  if (!field) throw_input_error(path, layout.fields_line, "the PCD has no '" + name + "' field");
  if (is_integer_type(field->type)) {
    throw_input_error(path, layout.types_line,
                      "field '" + name + "' must be a float type (TYPE F)");
  }
  return *field;
}

// Binary data is the packed points as they are, so one bulk read replaces PCL's copy loop
// (faster than PCL reading its untyped blob alone, let alone typed points; measured in
// tests/bench/bench_pcd_read.cpp).
pcl::PCLPointCloud2 read_binary_blob(const std::string& path, const detail::PcdLayout& layout) {
  pcl::PCLPointCloud2 blob = detail::packed_blob(layout);
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(layout.data_offset));
  const auto wanted = static_cast<std::streamsize>(blob.data.size());
  in.read(reinterpret_cast<char*>(blob.data.data()), wanted);
  if (in.gcount() != wanted) {
    throw_input_error_at_offset(path, static_cast<std::int64_t>(layout.data_offset) + in.gcount(),
                                "file ended early while reading");
  }
  return blob;
}

// binary_compressed only: check_pcd_layout has checked the block sizes against the file.
pcl::PCLPointCloud2 read_compressed_with_pcl(const std::string& path,
                                             const detail::PcdLayout& layout) {
  detail::silence_pcl();
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  try {
    if (pcl::PCDReader().read(path, blob, origin, orientation, version) == 0) return blob;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw_input_error_at_offset(
        path, static_cast<std::int64_t>(layout.data_offset),
        std::string("PCL could not read the binary_compressed data (malformed: ") + e.what() + ")");
  }
  throw_input_error_at_offset(path, static_cast<std::int64_t>(layout.data_offset),
                              "PCL could not read the binary_compressed data (malformed)");
}

detail::PcdBody read_body(const std::string& path, const detail::PcdLayout& layout) {
  if (layout.data == "ascii") return detail::read_ascii_body(path, layout);
  if (layout.data == "binary") return {read_binary_blob(path, layout), {}};
  return {read_compressed_with_pcl(path, layout), {}};
}

struct ScanFields {
  FieldReader x, y, z;
  std::optional<FieldReader> intensity, ring, time;
};

ScanFields scan_fields(const pcl::PCLPointCloud2& blob, const std::string& path,
                       const detail::PcdLayout& layout) {
  ScanFields f;
  f.x = require_float_field(blob, "x", path, layout);
  f.y = require_float_field(blob, "y", path, layout);
  f.z = require_float_field(blob, "z", path, layout);
  f.intensity = find_field(blob, "intensity");
  f.ring = find_field(blob, "ring");
  if (f.ring && !is_integer_type(f.ring->type)) {
    throw_input_error(path, layout.types_line,
                      "field 'ring' must be an integer type (TYPE I or U)");
  }
  for (const char* name : {"time", "t"}) {
    f.time = find_field(blob, name);
    if (!f.time) continue;
    if (is_integer_type(f.time->type)) {
      throw_input_error(path, layout.types_line,
                        "field '" + std::string(name) + "' must be a float type (seconds, TYPE F)");
    }
    break;
  }
  return f;
}

// Throws an input Error about point i at its place in the file: its line in ascii data, its
// first byte in binary data, only its index in compressed data.
[[noreturn]] void throw_point_error(const std::string& path, const detail::PcdLayout& layout,
                                    const detail::PcdBody& body, std::size_t i,
                                    const std::string& message) {
  const std::string text = "point " + std::to_string(i) + ": " + message;
  if (i < body.lines.size()) throw_input_error(path, body.lines[i], text);
  if (layout.data == "binary") {
    throw_input_error_at_offset(
        path, static_cast<std::int64_t>(layout.data_offset + i * layout.point_step), text);
  }
  throw_input_error(path, -1, text);
}

Point point_at(const ScanFields& f, const std::uint8_t* at) {
  Point p;
  p.x = static_cast<float>(f.x.at(at));
  p.y = static_cast<float>(f.y.at(at));
  p.z = static_cast<float>(f.z.at(at));
  if (f.intensity) p.intensity = static_cast<float>(f.intensity->at(at));
  if (f.time) p.time = static_cast<float>(f.time->at(at));
  return p;
}

}  // namespace

Scan read_pcd(const std::string& path) {
  const detail::PcdLayout layout = detail::check_pcd_layout(path);
  detail::check_scan_size(path, layout.points_line, layout.points,
                          layout.points * layout.point_step, "the header promises");
  const detail::PcdBody body = read_body(path, layout);
  const pcl::PCLPointCloud2& blob = body.blob;
  const ScanFields fields = scan_fields(blob, path, layout);
  const std::size_t n = std::size_t{blob.width} * blob.height;
  if (blob.data.size() < n * blob.point_step) {
    throw Error(ErrorKind::kInternal, "PCD blob holds less data than its header", {path});
  }
  Scan scan;
  scan.path = path;
  scan.has_ring = fields.ring.has_value();
  scan.has_time = fields.time.has_value();
  scan.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* at = blob.data.data() + i * blob.point_step;
    Point p = point_at(fields, at);
    if (fields.ring) {
      const double ring = fields.ring->at(at);
      // -1 is the "unknown ring" that write_pcd stores for points without one.
      if (ring < -1.0 || ring > 32767.0) {
        throw_point_error(path, layout, body, i,
                          "ring " + std::to_string(ring) + " outside -1..32767");
      }
      p.ring = static_cast<std::int16_t>(ring);
    }
    detail::add_return(scan, p);
  }
  return scan;
}

}  // namespace lidar_slam
