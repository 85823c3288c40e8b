// Binary PCD writer: fields x y z intensity (float32), ring (int16, -1 = unknown, so a
// round trip is exact), time (float32 seconds, NaN = unknown), packed without padding.
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cstring>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

namespace {

using pcl::PCLPointField;

constexpr std::uint32_t kRingOffset = 16;
constexpr std::uint32_t kTimeOffset = 18;
constexpr std::uint32_t kPointStep = 22;

std::vector<PCLPointField> written_fields() {
  auto field = [](const char* name, std::uint32_t offset, std::uint8_t type) {
    PCLPointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    return f;
  };
  return {field("x", 0, PCLPointField::FLOAT32),
          field("y", 4, PCLPointField::FLOAT32),
          field("z", 8, PCLPointField::FLOAT32),
          field("intensity", 12, PCLPointField::FLOAT32),
          field("ring", kRingOffset, PCLPointField::INT16),
          field("time", kTimeOffset, PCLPointField::FLOAT32)};
}

void pack(const Point& p, std::uint8_t* out) {
  const float xyzi[4] = {p.x, p.y, p.z, p.intensity};
  std::memcpy(out, xyzi, sizeof xyzi);
  std::memcpy(out + kRingOffset, &p.ring, sizeof p.ring);
  std::memcpy(out + kTimeOffset, &p.time, sizeof p.time);
}

pcl::PCLPointCloud2 to_blob(const std::vector<Point>& points) {
  pcl::PCLPointCloud2 blob;
  blob.fields = written_fields();
  blob.width = static_cast<std::uint32_t>(points.size());
  blob.height = 1;
  blob.point_step = kPointStep;
  blob.row_step = kPointStep * blob.width;
  blob.is_dense = false;
  blob.data.resize(std::size_t{kPointStep} * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pack(points[i], &blob.data[i * kPointStep]);
  return blob;
}

}  // namespace

void write_pcd(const std::string& path, const std::vector<Point>& points) {
  detail::silence_pcl();
  const pcl::PCLPointCloud2 blob = to_blob(points);
  if (pcl::PCDWriter().writeBinary(path, blob) != 0) {
    throw_input_error(path, -1, "cannot write the PCD file");
  }
}

}  // namespace lidar_slam
