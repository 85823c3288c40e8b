// KITTI .bin scans: a headerless array of float32 x y z reflectance records.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "point_cloud_io_detail.h"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "KITTI .bin files are little endian; this reader copies the bytes as they are"
#endif

namespace lidar_slam {

namespace {

constexpr std::uint64_t kRecordBytes = 4 * sizeof(float);
/// Records read per chunk: 64 KB, so the chunk stays in the first-level caches while its
/// points are converted (one bulk read into a buffer the size of the file wrote and read
/// that much memory again, and the buffer page-faulted afresh every scan).
constexpr std::size_t kChunkRecords = 4096;

/// Writes a chunk's returns at out[kept...] and returns the new count, counting what is
/// dropped. Every record is written and only returns advance: branch-free, so it runs at
/// memory speed (a push_back per return took twice as long, bench_pcd_read).
std::size_t add_records(const float* values, std::size_t records, Point* out, std::size_t kept,
                        Scan& scan) {
  for (std::size_t r = 0; r < records; ++r) {
    const float* v = values + 4 * r;
    Point& p = out[kept];
    p.x = v[0];
    p.y = v[1];
    p.z = v[2];
    p.intensity = v[3];
    p.time = std::numeric_limits<float>::quiet_NaN();
    p.ring = -1;
    const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
                        std::isfinite(p.intensity);
    const bool origin = p.x == 0.F && p.y == 0.F && p.z == 0.F;
    scan.dropped_nonfinite += finite ? 0 : 1;
    scan.dropped_origin += finite && origin ? 1 : 0;
    kept += finite && !origin ? 1 : 0;
  }
  return kept;
}

}  // namespace

Scan read_kitti_bin(const std::string& path) {
  Scan scan;
  read_kitti_bin(path, scan);
  return scan;
}

void read_kitti_bin(const std::string& path, Scan& scan) {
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, -1, "cannot open for reading");
  const std::vector<Point>::size_type records = bytes / kRecordBytes;
  // A reused scan's points are overwritten in place: resize initialises only what the
  // vector lacks, and nothing is allocated once it held a sweep this large.
  std::vector<Point> points = std::move(scan.points);
  scan = Scan{};
  scan.path = path;
  points.resize(records);
  std::size_t kept = 0;
  thread_local std::unique_ptr<float[]> chunk(new float[4 * kChunkRecords]);
  for (std::uint64_t done = 0; done < records;) {
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(kChunkRecords, records - done));
    const auto wanted = static_cast<std::streamsize>(n * kRecordBytes);
    in.read(reinterpret_cast<char*>(chunk.get()), wanted);
    if (in.gcount() != wanted) {
      throw_input_error_at_offset(path,
                                  static_cast<std::int64_t>(done * kRecordBytes) + in.gcount(),
                                  "file ended early while reading");
    }
    kept = add_records(chunk.get(), n, points.data(), kept, scan);
    done += n;
  }
  points.resize(kept);
  scan.points = std::move(points);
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
