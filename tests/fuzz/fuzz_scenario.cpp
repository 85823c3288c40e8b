// libFuzzer target: simulator scenarios (parse_scenario takes the text).
#include <cstddef>
#include <cstdint>
#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lidar_slam::sim::Scenario scenario = lidar_slam::sim::parse_scenario(text, "fuzz.yaml");
    // A scenario that loads must survive its own dump (the documented round trip).
    lidar_slam::sim::parse_scenario(lidar_slam::sim::dump_scenario(scenario), "dump.yaml");
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
