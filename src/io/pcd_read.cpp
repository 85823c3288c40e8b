// PCD scans: check_pcd_layout first makes sure the header's promise fits in the file; binary
// data is then read in one piece, ascii and binary_compressed through PCL's reader; the
// fields are copied into Points by name, whatever their types.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>
#include <exception>
#include <fstream>
#include <new>
#include <optional>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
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
                                const std::string& path) {
  const std::optional<FieldReader> field = find_field(blob, name);
  if (!field) throw_input_error(path, -1, "the PCD has no '" + name + "' field");
  if (is_integer_type(field->type)) {
    throw_input_error(path, -1, "field '" + name + "' must be a float type (TYPE F)");
  }
  return *field;
}

// Data lines after the header, for the message when PCL finds fewer ascii points than POINTS.
std::int64_t count_ascii_lines(const std::string& path, const detail::PcdLayout& layout) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(layout.data_offset));
  std::int64_t lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++lines;
  }
  return lines;
}

/// Each ASCII row PCL will read must hold exactly the values the header promises: PCL's own
/// handling of short or long rows misbehaves (fuzz_pcd: a multi-exabyte string allocation,
/// std::length_error), so such rows are an input error at their line before PCL sees them.
void check_ascii_rows(const std::string& path, const detail::PcdLayout& layout) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(layout.data_offset));
  std::int64_t line_number = layout.data_line;
  std::uint64_t rows = 0;
  for (std::string line; rows < layout.points && std::getline(in, line);) {
    ++line_number;
    std::uint64_t values = 0;
    for (std::size_t at = line.find_first_not_of(" \t\r"); at != std::string::npos;
         at = line.find_first_not_of(" \t\r", line.find_first_of(" \t\r", at))) {
      ++values;
    }
    if (values == 0) continue;  // PCL skips blank lines too
    ++rows;
    if (values != layout.values) {
      throw_input_error(path, line_number,
                        "the row has " + std::to_string(values) + " values, the header promises " +
                            std::to_string(layout.values) + " per point");
    }
  }
}

// Binary data is the packed points as they are, so one bulk read replaces PCL's copy loop
// (faster than PCL reading its untyped blob alone, let alone typed points; measured in
// tests/bench/bench_pcd_read.cpp).
pcl::PCLPointCloud2 read_binary_blob(const std::string& path, const detail::PcdLayout& layout) {
  pcl::PCLPointCloud2 blob;
  blob.fields = layout.fields;
  blob.width = static_cast<std::uint32_t>(layout.points);
  blob.height = 1;
  blob.point_step = static_cast<std::uint32_t>(layout.point_step);
  blob.row_step = static_cast<std::uint32_t>(layout.point_step * layout.points);
  blob.data.resize(layout.points * layout.point_step);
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

pcl::PCLPointCloud2 read_blob_with_pcl(const std::string& path, const detail::PcdLayout& layout) {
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
    // PCL throws on some malformed ASCII bodies (std::length_error, found by fuzz_pcd).
    throw_input_error(
        path, -1, "PCL could not read the " + layout.data + " data (malformed: " + e.what() + ")");
  }
  if (layout.data == "ascii") {
    const std::int64_t lines = count_ascii_lines(path, layout);
    if (static_cast<std::uint64_t>(lines) != layout.points) {
      throw_input_error(path, layout.data_line + lines + 1,
                        "the header promises " + std::to_string(layout.points) +
                            " points but the data has " + std::to_string(lines) + " lines");
    }
  }
  throw_input_error(path, -1, "PCL could not read the " + layout.data + " data (malformed)");
}

pcl::PCLPointCloud2 read_blob(const std::string& path, const detail::PcdLayout& layout) {
  if (layout.data == "binary") return read_binary_blob(path, layout);
  if (layout.data == "ascii") check_ascii_rows(path, layout);
  return read_blob_with_pcl(path, layout);
}

struct ScanFields {
  FieldReader x, y, z;
  std::optional<FieldReader> intensity, ring, time;
};

ScanFields scan_fields(const pcl::PCLPointCloud2& blob, const std::string& path) {
  ScanFields f;
  f.x = require_float_field(blob, "x", path);
  f.y = require_float_field(blob, "y", path);
  f.z = require_float_field(blob, "z", path);
  f.intensity = find_field(blob, "intensity");
  f.ring = find_field(blob, "ring");
  if (f.ring && !is_integer_type(f.ring->type)) {
    throw_input_error(path, -1, "field 'ring' must be an integer type (TYPE I or U)");
  }
  for (const char* name : {"time", "t"}) {
    f.time = find_field(blob, name);
    if (!f.time) continue;
    if (is_integer_type(f.time->type)) {
      throw_input_error(path, -1,
                        "field '" + std::string(name) + "' must be a float type (seconds, TYPE F)");
    }
    break;
  }
  return f;
}

std::int16_t checked_ring(double ring, std::size_t point, const std::string& path) {
  // -1 is the "unknown ring" that write_pcd stores for points without one.
  if (ring < -1.0 || ring > 32767.0) {
    throw_input_error(
        path, -1,
        "point " + std::to_string(point) + ": ring " + std::to_string(ring) + " outside -1..32767");
  }
  return static_cast<std::int16_t>(ring);
}

Point point_at(const ScanFields& f, const std::uint8_t* at, std::size_t i,
               const std::string& path) {
  Point p;
  p.x = static_cast<float>(f.x.at(at));
  p.y = static_cast<float>(f.y.at(at));
  p.z = static_cast<float>(f.z.at(at));
  if (f.intensity) p.intensity = static_cast<float>(f.intensity->at(at));
  if (f.ring) p.ring = checked_ring(f.ring->at(at), i, path);
  if (f.time) p.time = static_cast<float>(f.time->at(at));
  return p;
}

}  // namespace

Scan read_pcd(const std::string& path) {
  const detail::PcdLayout layout = detail::check_pcd_layout(path);
  detail::check_scan_size(path, layout.data_line, layout.points, layout.points * layout.point_step,
                          "the header promises");
  const pcl::PCLPointCloud2 blob = read_blob(path, layout);
  const ScanFields fields = scan_fields(blob, path);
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
    detail::add_return(scan, point_at(fields, blob.data.data() + i * blob.point_step, i, path));
  }
  return scan;
}

}  // namespace lidar_slam
