#include "frame_times.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/time_parse.h"

namespace lidar_slam::detail {

namespace {

std::optional<double> parse_seconds(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

// The shortest text that reads back as the same double: what the user wrote, in most cases.
std::string as_text(double seconds) {
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof text, seconds);
  return std::string(text, end.ptr);
}

struct ParsedLine {
  double seconds = 0.0;
  bool date_time = false;
};

ParsedLine parse_line(const std::string& text, const std::string& path, std::int64_t line) {
  if (const std::optional<double> dt = parse_datetime_seconds(text)) return {*dt, true};
  if (const std::optional<double> s = parse_seconds(text)) return {*s, false};
  throw_input_error(path, line,
                    "'" + text + "' is neither seconds nor a YYYY-MM-DD HH:MM:SS.f date-time");
}

void check_increasing(const FrameTimes& times, double next, const std::string& path,
                      std::int64_t line) {
  if (times.stamps.empty()) return;
  const double previous = times.stamps.back();
  if (next == previous) {
    throw_input_error(path, line,
                      "duplicate time " + as_text(next) + " (same as the previous frame)");
  }
  if (next < previous) {
    throw_input_error(path, line,
                      "time " + as_text(next) + " is earlier than the previous frame's " +
                          as_text(previous) + " (times must increase)");
  }
}

}  // namespace

FrameTimes read_frame_times(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw_input_error(path, -1, "cannot open the times file");
  FrameTimes times;
  std::int64_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::string text(csv_text::trim(line));
    if (text.empty()) continue;
    const ParsedLine parsed = parse_line(text, path, line_number);
    if (!times.stamps.empty() && parsed.date_time != times.date_time) {
      throw_input_error(path, line_number, "mixes date-time lines and plain seconds");
    }
    check_increasing(times, parsed.seconds, path, line_number);
    times.date_time = parsed.date_time;
    times.stamps.push_back(parsed.seconds);
    times.lines.push_back(line_number);
  }
  times.last_line = line_number;
  return times;
}

}  // namespace lidar_slam::detail
