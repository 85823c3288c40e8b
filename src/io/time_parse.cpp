#include "lidar_slam/io/time_parse.h"

#include <cctype>

#include "csv_text.h"

namespace lidar_slam {

std::int64_t days_from_civil(int year, int month, int day) {
  // Howard Hinnant's civil-from-days inverse, valid for all proleptic Gregorian dates.
  year -= month <= 2 ? 1 : 0;
  const std::int64_t era = (year >= 0 ? year : year - 399) / 400;
  const auto yoe = static_cast<unsigned>(year - era * 400);
  const unsigned mp = static_cast<unsigned>(month + (month > 2 ? -3 : 9));
  const unsigned doy = (153 * mp + 2) / 5 + static_cast<unsigned>(day) - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

namespace {

bool read_int(const std::string& s, std::size_t pos, std::size_t len, int& out) {
  if (pos + len > s.size()) return false;
  int value = 0;
  for (std::size_t i = pos; i < pos + len; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    value = value * 10 + (s[i] - '0');
  }
  out = value;
  return true;
}

bool is_leap_year(int year) { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

int days_in_month(int year, int month) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap_year(year) ? 29 : kDays[month - 1];
}

// The fraction is summed as an integer and divided once, so nanosecond digits keep their
// value instead of collecting one rounding error per digit. Digits beyond 18 are below
// double resolution and would overflow the integer, so they are checked but not summed.
std::optional<double> parse_fraction(const std::string& digits) {
  if (digits.empty()) return std::nullopt;
  std::int64_t numerator = 0;
  double denominator = 1.0;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(digits[i]))) return std::nullopt;
    if (i < 18) {
      numerator = numerator * 10 + (digits[i] - '0');
      denominator *= 10.0;
    }
  }
  return static_cast<double>(numerator) / denominator;
}

}  // namespace

std::optional<double> parse_datetime_seconds(const std::string& raw) {
  const std::string s(csv_text::trim(raw));
  int year, month, day, hour, minute, second;
  if (s.size() < 19 || s[4] != '-' || s[7] != '-' || (s[10] != ' ' && s[10] != 'T') ||
      s[13] != ':' || s[16] != ':') {
    return std::nullopt;
  }
  if (!read_int(s, 0, 4, year) || !read_int(s, 5, 2, month) || !read_int(s, 8, 2, day) ||
      !read_int(s, 11, 2, hour) || !read_int(s, 14, 2, minute) || !read_int(s, 17, 2, second)) {
    return std::nullopt;
  }
  // second == 60 is a leap second as written by UTC clocks; it maps onto the next second.
  if (month < 1 || month > 12 || day < 1 || day > days_in_month(year, month) || hour > 23 ||
      minute > 59 || second > 60) {
    return std::nullopt;
  }
  double fraction = 0.0;
  if (s.size() > 19) {
    if (s[19] != '.') return std::nullopt;
    const std::optional<double> parsed = parse_fraction(s.substr(20));
    if (!parsed) return std::nullopt;
    fraction = *parsed;
  }
  const double days = static_cast<double>(days_from_civil(year, month, day));
  return days * 86400.0 + hour * 3600.0 + minute * 60.0 + second + fraction;
}

}  // namespace lidar_slam
