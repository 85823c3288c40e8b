#pragma once
// What `--frames` means on every subcommand: a half-open range of frame numbers. "A:B" is
// frames A to B-1, "A:" from A on, ":B" and the bare count "N" the first B or N frames
// (0:N), so simulate's old "--frames 200" and run's "--frames 0:200" say the same thing.
#include <cstddef>
#include <limits>
#include <string>

namespace lidar_slam {

struct FrameRange {
  std::size_t first = 0;                                      ///< first frame kept
  std::size_t end = std::numeric_limits<std::size_t>::max();  ///< one past the last; max: open
};

/// Usage Error quoting `text` and the accepted spellings when it is none of them or selects
/// no frame (B <= A, "0").
FrameRange parse_frame_range(const std::string& text);

}  // namespace lidar_slam
