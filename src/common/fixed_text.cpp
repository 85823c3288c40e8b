#include "lidar_slam/common/fixed_text.h"

#include <cmath>
#include <cstdio>

namespace lidar_slam {

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

}  // namespace lidar_slam
