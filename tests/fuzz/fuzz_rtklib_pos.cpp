// libFuzzer target: RTKLIB .pos solutions through read_gps_log's extension dispatch: the
// column header, the three time layouts, lat/lon (decimal, d m s) and ECEF positions.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("solution.pos", data, size);
  try {
    const lidar_slam::GpsLog log = lidar_slam::read_gps_log(path);
    for (const lidar_slam::GpsFix& fix : log.fixes) {
      if (!fix.enu.allFinite() || !std::isfinite(fix.stamp)) __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
