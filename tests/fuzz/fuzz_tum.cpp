// libFuzzer target: TUM trajectory files (read_tum).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/trajectory_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("trajectory.tum", data, size);
  try {
    (void)lidar_slam::read_tum(path);
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
