// libFuzzer target: per-frame times files (plain seconds or KITTI date-times), the parser
// FrameSource uses for times.txt and velodyne_points/timestamps.txt.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "../../src/io/frame_times.h"
#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("times.txt", data, size);
  try {
    const auto times = lidar_slam::detail::read_frame_times(path);
    for (std::size_t i = 0; i < times.stamps.size(); ++i) {
      // Documented: finite and strictly increasing.
      if (!std::isfinite(times.stamps[i])) __builtin_trap();
      if (i > 0 && !(times.stamps[i] > times.stamps[i - 1])) __builtin_trap();
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
