#include "lidar_slam/app/progress.h"

#include <cmath>
#include <cstdio>

namespace lidar_slam {
namespace {
constexpr int kWidth = 30;
constexpr double kRedrawSeconds = 0.2;
}  // namespace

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

ProgressBar::ProgressBar(std::ostream* out, std::size_t total)
    : out_(out), total_(total), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::update(std::size_t done) {
  if (out_ == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && std::chrono::duration<double>(now - last_draw_).count() < kRedrawSeconds) return;
  last_draw_ = now;
  draw(done);
}

void ProgressBar::finish(std::size_t done) {
  if (out_ == nullptr) return;
  draw(done);
  *out_ << "\n" << std::flush;
}

void ProgressBar::draw(std::size_t done) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  *out_ << "\r" << progress_line(done, total_, seconds) << "\x1b[K" << std::flush;
  drawn_ = true;
}

}  // namespace lidar_slam
