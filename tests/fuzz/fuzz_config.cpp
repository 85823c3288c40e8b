// libFuzzer target: YAML run configuration (parse_config takes the text).
#include <cstddef>
#include <cstdint>
#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lidar_slam::Config config = lidar_slam::parse_config(text, "fuzz.yaml");
    // A config that loads must survive its own dump (the documented round trip).
    lidar_slam::parse_config(lidar_slam::dump_config(config), "dump.yaml");
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
