#pragma once
// A one-line progress bar ("[#####.....] 77/154  31.2 frames/s  ETA 2 s") redrawn in place on
// a terminal stream, at most a few times a second so it never costs measurable time.
#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace lidar_slam {

class ProgressBar {
 public:
  /// out == nullptr disables the bar (--quiet).
  ProgressBar(std::ostream* out, std::size_t total);
  void update(std::size_t done);
  /// Draws the final state and ends the line.
  void finish(std::size_t done);

 private:
  void draw(std::size_t done);

  std::ostream* out_;
  std::size_t total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
};

/// The bar's text for `done` of `total` after `seconds`; pure, for tests.
std::string progress_line(std::size_t done, std::size_t total, double seconds);

}  // namespace lidar_slam
