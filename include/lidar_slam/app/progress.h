#pragma once
// Progress of a long job on stderr, in the form the stream suits: on a terminal a one-line bar
// ("lego [#####.....] 77/154  31.2 frames/s  ETA 2 s") redrawn in place a few times a second;
// in a log (not a terminal, CI set, TERM=dumb) one plain line every few seconds, so that a
// log holds no carriage returns or escape codes; or nothing (--quiet).
#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace lidar_slam {

enum class ProgressStyle {
  kBar,    ///< redrawn in place (a terminal)
  kLines,  ///< a plain line every kLineSeconds and at the end (a log)
  kNone,   ///< nothing
};

/// The style for stderr: LIDAR_SLAM_PROGRESS (bar | lines | none) when set, else a bar only
/// on a terminal that is not dumb and outside CI. Pure, for tests; `forced`, `ci` and `term`
/// are the environment variables' values or nullptr.
ProgressStyle choose_progress_style(bool stderr_is_tty, const char* ci, const char* term,
                                    const char* forced);
/// choose_progress_style for this process's stderr and environment.
ProgressStyle stderr_progress_style();

class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;
  /// out == nullptr disables the bar (--quiet); `label` names the job ("lego", "ground");
  /// `start` is when the work began, so that the rate counts the first frame too.
  ProgressBar(std::ostream* out, std::size_t total, std::string label = "",
              Clock::time_point start = Clock::now(),
              ProgressStyle style = stderr_progress_style());
  void update(std::size_t done);
  /// Draws the final state and ends the line.
  void finish(std::size_t done);

 private:
  void draw(std::size_t done);

  std::ostream* out_;
  std::size_t total_;
  std::string label_;
  Clock::time_point start_;
  Clock::time_point last_draw_;
  ProgressStyle style_;
  bool drawn_ = false;
  std::size_t drawn_done_ = 0;  ///< the count last drawn
};

/// The bar's text for `done` of `total` after `seconds`; pure, for tests.
std::string progress_line(std::size_t done, std::size_t total, double seconds);

}  // namespace lidar_slam
