#include "lidar_slam/app/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lidar_slam {
namespace {
constexpr int kWidth = 30;
// A terminal redraw costs nothing a user notices; a log line every 5 s keeps a 10-minute run's
// log at about 120 lines.
constexpr double kRedrawSeconds = 0.2;
constexpr double kLineSeconds = 5.0;

double seconds_between(ProgressBar::Clock::time_point a, ProgressBar::Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

ProgressStyle choose_progress_style(bool stderr_is_tty, const char* ci, const char* term,
                                    const char* forced) {
  if (forced != nullptr) {
    if (std::strcmp(forced, "bar") == 0) return ProgressStyle::kBar;
    if (std::strcmp(forced, "lines") == 0) return ProgressStyle::kLines;
    if (std::strcmp(forced, "none") == 0) return ProgressStyle::kNone;
  }
  const bool in_ci = ci != nullptr && ci[0] != '\0';
  const bool dumb = term != nullptr && std::strcmp(term, "dumb") == 0;
  return stderr_is_tty && !in_ci && !dumb ? ProgressStyle::kBar : ProgressStyle::kLines;
}

ProgressStyle stderr_progress_style() {
  return choose_progress_style(isatty(STDERR_FILENO) == 1, std::getenv("CI"), std::getenv("TERM"),
                               std::getenv("LIDAR_SLAM_PROGRESS"));
}

std::string progress_line(std::size_t done, std::size_t total, double seconds) {
  const double fraction = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(std::lround(fraction * kWidth));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  const double rate = seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0;
  char text[160];
  if (rate > 0.0) {
    const double eta = static_cast<double>(total - done) / rate;
    std::snprintf(text, sizeof text, "[%s] %zu/%zu  %.1f frames/s  ETA %.0f s", bar.c_str(), done,
                  total, rate, eta);
  } else {
    std::snprintf(text, sizeof text, "[%s] %zu/%zu", bar.c_str(), done, total);
  }
  return text;
}

ProgressBar::ProgressBar(std::ostream* out, std::size_t total, std::string label,
                         Clock::time_point start, ProgressStyle style)
    : out_(style == ProgressStyle::kNone ? nullptr : out),
      total_(total),
      label_(std::move(label)),
      start_(start),
      last_draw_(start),
      style_(style) {}

void ProgressBar::update(std::size_t done) {
  if (out_ == nullptr) return;
  const auto now = Clock::now();
  const double since = seconds_between(last_draw_, now);
  if (style_ == ProgressStyle::kLines ? since < kLineSeconds : drawn_ && since < kRedrawSeconds) {
    return;
  }
  last_draw_ = now;
  draw(done);
}

void ProgressBar::finish(std::size_t done) {
  if (out_ == nullptr) return;
  // A log line already showing the final count is not written twice.
  if (style_ == ProgressStyle::kBar || !drawn_ || drawn_done_ != done) draw(done);
  if (style_ == ProgressStyle::kBar) *out_ << "\n" << std::flush;
}

void ProgressBar::draw(std::size_t done) {
  const double seconds = seconds_between(start_, Clock::now());
  const std::string label = label_.empty() ? "" : label_ + " ";
  if (style_ == ProgressStyle::kBar) {
    *out_ << "\r" << label << progress_line(done, total_, seconds) << "\x1b[K" << std::flush;
  } else {
    *out_ << label << progress_line(done, total_, seconds) << "\n" << std::flush;
  }
  drawn_ = true;
  drawn_done_ = done;
}

}  // namespace lidar_slam
