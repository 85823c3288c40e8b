// libFuzzer target: KITTI .bin scans (read_kitti_bin). Bad input must end in
// lidar_slam::Error; anything else (crash, other exception, sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("scan.bin", data, size);
  try {
    const lidar_slam::Scan scan = lidar_slam::read_kitti_bin(path);
    // Every record is either kept or counted as dropped.
    if (scan.points.size() + scan.dropped_nonfinite + scan.dropped_origin != size / 16) {
      __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
