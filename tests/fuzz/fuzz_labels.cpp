// libFuzzer target: SemanticKITTI .label files (read_labels).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/labels.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("scan.label", data, size);
  try {
    if (lidar_slam::read_labels(path).size() != size / 4) __builtin_trap();
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
