// libFuzzer target: the drift gate's baseline file (parse_baseline takes the text).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/eval/regression_gate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lidar_slam::Baseline baseline = lidar_slam::parse_baseline(text, "baseline.yaml");
    for (const auto& [sequence, methods] : baseline.sequences) {
      for (const auto& [method, entry] : methods) {
        // The parser promises finite, non-negative figures (they become gate limits).
        if (!std::isfinite(entry.drift_pct) || !std::isfinite(entry.tolerance_pct) ||
            entry.drift_pct < 0.0 || entry.tolerance_pct < 0.0) {
          __builtin_trap();
        }
      }
    }
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
