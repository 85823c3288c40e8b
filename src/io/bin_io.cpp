// KITTI .bin scans: a headerless array of float32 x y z reflectance records.
#include <cmath>
#include <fstream>
#include <memory>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "point_cloud_io_detail.h"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "KITTI .bin files are little endian; this reader copies the bytes as they are"
#endif

namespace lidar_slam {

namespace {

constexpr std::uint64_t kRecordBytes = 4 * sizeof(float);

/// The file's floats, in a buffer left uninitialised before the read fills it (zeroing
/// 0.4 to 2 MB a scan only to overwrite it was a measurable part of reading).
std::unique_ptr<float[]> read_all_floats(const std::string& path, std::uint64_t bytes) {
  std::unique_ptr<float[]> values(new float[bytes / sizeof(float)]);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, -1, "cannot open for reading");
  const auto wanted = static_cast<std::streamsize>(bytes);
  in.read(reinterpret_cast<char*>(values.get()), wanted);
  if (in.gcount() != wanted) {
    throw_input_error_at_offset(path, in.gcount(), "file ended early while reading");
  }
  return values;
}

}  // namespace

Scan read_kitti_bin(const std::string& path) {
  const std::uint64_t bytes = detail::file_size_or_throw(path);
  if (bytes % kRecordBytes != 0) {
    const std::uint64_t cut = bytes - bytes % kRecordBytes;
    throw_input_error_at_offset(path, static_cast<std::int64_t>(cut),
                                "incomplete point record (" + std::to_string(bytes % kRecordBytes) +
                                    " of 16 bytes): the file size " + std::to_string(bytes) +
                                    " is not a multiple of 16 (float32 x y z reflectance)");
  }
  detail::check_scan_size(path, -1, bytes / kRecordBytes, bytes,
                          "the file size " + std::to_string(bytes));
  const std::unique_ptr<float[]> values = read_all_floats(path, bytes);
  const std::size_t count = bytes / sizeof(float);
  Scan scan;
  scan.path = path;
  // What add_return keeps and counts, without its push_back per point: every record is
  // written in place and only returns advance (this loop is most of reading a scan).
  scan.points.resize(count / 4);
  Point* out = scan.points.data();
  std::size_t kept = 0;
  for (std::size_t i = 0; i + 3 < count; i += 4) {
    Point& p = out[kept];
    p.x = values[i];
    p.y = values[i + 1];
    p.z = values[i + 2];
    p.intensity = values[i + 3];
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
                        std::isfinite(p.intensity);
    const bool origin = p.x == 0.F && p.y == 0.F && p.z == 0.F;
    scan.dropped_nonfinite += finite ? 0 : 1;
    scan.dropped_origin += finite && origin ? 1 : 0;
    kept += finite && !origin ? 1 : 0;
  }
  scan.points.resize(kept);
  return scan;
}

void write_kitti_bin(const std::string& path, const std::vector<Point>& points) {
  std::vector<float> values;
  values.reserve(points.size() * 4);
  for (const Point& p : points) {
    values.insert(values.end(), {p.x, p.y, p.z, p.intensity});
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw_input_error(path, -1, "cannot open for writing");
  out.write(reinterpret_cast<const char*>(values.data()),
            static_cast<std::streamsize>(values.size() * sizeof(float)));
  out.close();
  if (!out) throw_input_error(path, -1, "write failed");
}

}  // namespace lidar_slam
