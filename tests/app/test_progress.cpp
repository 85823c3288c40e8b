// The progress display: a bar only on a terminal, plain lines in a log, its rate counted from
// the start of the work.
#include "lidar_slam/app/progress.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace lidar_slam {
namespace {

TEST(Progress, BarOnlyOnATerminalOutsideCiAndNotDumb) {
  EXPECT_EQ(choose_progress_style(true, nullptr, "xterm", nullptr), ProgressStyle::kBar);
  EXPECT_EQ(choose_progress_style(false, nullptr, "xterm", nullptr), ProgressStyle::kLines);
  EXPECT_EQ(choose_progress_style(true, "true", "xterm", nullptr), ProgressStyle::kLines);
  EXPECT_EQ(choose_progress_style(true, "", "xterm", nullptr), ProgressStyle::kBar);
  EXPECT_EQ(choose_progress_style(true, nullptr, "dumb", nullptr), ProgressStyle::kLines);
  EXPECT_EQ(choose_progress_style(false, "1", nullptr, "bar"), ProgressStyle::kBar);
  EXPECT_EQ(choose_progress_style(true, nullptr, nullptr, "none"), ProgressStyle::kNone);
  EXPECT_EQ(choose_progress_style(true, nullptr, nullptr, "lines"), ProgressStyle::kLines);
}

TEST(Progress, LinesStyleWritesPlainLinesNamingTheJobAndTheLastOnce) {
  std::ostringstream log;
  ProgressBar bar(&log, 3, "refined", ProgressBar::Clock::now(), ProgressStyle::kLines);
  for (std::size_t i = 1; i <= 3; ++i) bar.update(i);
  bar.finish(3);
  const std::string text = log.str();
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  EXPECT_EQ(text.rfind("refined [##############################] 3/3", 0), 0U) << text;
  EXPECT_EQ(text.find("3/3", text.find("3/3") + 1), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, RateCountsFromTheGivenStartNotFromTheFirstReport) {
  std::ostringstream log;
  // Started 10 s ago (the first frame took them): 1 frame in 10 s is 0.1 frames/s.
  const auto start = ProgressBar::Clock::now() - std::chrono::seconds(10);
  ProgressBar bar(&log, 2, "ground", start, ProgressStyle::kLines);
  bar.finish(1);
  EXPECT_NE(log.str().find("1/2  0.1 frames/s"), std::string::npos) << log.str();
}

TEST(Progress, NoneStyleWritesNothing) {
  std::ostringstream log;
  ProgressBar bar(&log, 3, "lego", ProgressBar::Clock::now(), ProgressStyle::kNone);
  bar.update(1);
  bar.finish(3);
  EXPECT_TRUE(log.str().empty());
}

}  // namespace
}  // namespace lidar_slam
