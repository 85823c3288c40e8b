#include "lidar_slam/common/frame_range.h"

#include <cctype>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

[[noreturn]] void bad(const std::string& text, const std::string& why) {
  throw_usage_error("--frames '" + text + "' " + why +
                    ": give A:B (frames A to B-1), A:, :B or N (= 0:N)");
}

/// A frame number, or `fallback` for an empty side.
std::size_t number(const std::string& side, std::size_t fallback, const std::string& text) {
  if (side.empty()) return fallback;
  std::size_t value = 0;
  for (const char c : side) {
    if (!std::isdigit(static_cast<unsigned char>(c))) bad(text, "is not a frame range");
    const std::size_t digit = static_cast<std::size_t>(c - '0');
    if (value > (std::numeric_limits<std::size_t>::max() - digit) / 10) bad(text, "is too large");
    value = value * 10 + digit;
  }
  return value;
}

}  // namespace

FrameRange parse_frame_range(const std::string& text) {
  FrameRange r;
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    if (text.empty()) bad(text, "is empty");
    r.end = number(text, r.end, text);  // a count: the first N frames
  } else {
    r.first = number(text.substr(0, colon), 0, text);
    r.end = number(text.substr(colon + 1), r.end, text);
  }
  if (r.end <= r.first) bad(text, "selects no frame");
  return r;
}

}  // namespace lidar_slam
