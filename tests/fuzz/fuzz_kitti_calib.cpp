// libFuzzer target: KITTI rigid calibration files ("R: 9 numbers", "T: 3 numbers").
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/kitti_calib.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("calib_imu_to_velo.txt", data, size);
  try {
    const Eigen::Isometry3d t = lidar_slam::read_kitti_rigid_calib(path);
    if (!t.matrix().allFinite()) __builtin_trap();
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
