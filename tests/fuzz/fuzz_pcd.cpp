// libFuzzer target: PCD files, header and body (read_pcd: our layout check and ASCII parser,
// PCL for binary_compressed).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("scan.pcd", data, size);
  try {
    const lidar_slam::Scan scan = lidar_slam::read_pcd(path);
    for (const lidar_slam::Point& p : scan.points) {
      // The reader promises finite points only.
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
