// libFuzzer target: CSV GPS logs with a header row (read_gps_csv).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("log.csv", data, size);
  try {
    const lidar_slam::GpsLog log = lidar_slam::read_gps_csv(path);
    for (const lidar_slam::GpsFix& fix : log.fixes) {
      if (!fix.enu.allFinite() || !std::isfinite(fix.stamp)) __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
