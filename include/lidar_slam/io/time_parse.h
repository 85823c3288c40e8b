#pragma once
// Clock conventions shared by every reader: all times are seconds since the Unix epoch (UTC)
// when the source gives a date, so scan stamps and GPS stamps of one recording compare
// directly; plain-number sources (times.txt) are taken as they are.
#include <cstdint>
#include <optional>
#include <string>

namespace lidar_slam {

/// Days since 1970-01-01 of a proleptic Gregorian date.
std::int64_t days_from_civil(int year, int month, int day);

/// "YYYY-MM-DD HH:MM:SS.fffffffff" (KITTI raw timestamps) -> seconds since the epoch.
/// Returns nullopt when the text is not in that form or a field is out of range.
std::optional<double> parse_datetime_seconds(const std::string& text);

}  // namespace lidar_slam
