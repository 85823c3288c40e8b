#pragma once
// Numbers in tables and reports: fixed decimals through printf, so the text is the same bytes
// on every run, and never a NaN printed as a figure.
#include <string>

namespace lidar_slam {

/// `value` with `digits` decimals ("%.*f"); "n/a" when it is NaN or infinite.
std::string fixed(double value, int digits);

}  // namespace lidar_slam
