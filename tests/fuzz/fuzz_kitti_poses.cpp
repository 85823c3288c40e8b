// libFuzzer target: KITTI pose files (read_kitti_poses) with a times file. The input up to the
// first NUL byte is the pose file; the rest, when present, is the times file.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/trajectory_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lidar_slam::fuzz;
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t poses_size = nul == nullptr ? size : static_cast<std::size_t>(nul - data);
  const std::string poses = fuzz::write_input("poses.txt", data, poses_size);
  std::string times;
  if (nul != nullptr) times = fuzz::write_input("times.txt", nul + 1, size - poses_size - 1);
  try {
    (void)lidar_slam::read_kitti_poses(poses, times);
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
