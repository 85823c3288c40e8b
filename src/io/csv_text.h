#pragma once
// Line-oriented text tables, shared by the GPS, trajectory and calibration readers: the whole
// file as numbered lines, field splitting and strict number parsing. Strict means a field is
// a number only when all of it is one, so "1.5x" or "nan" is reported, not half-read.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lidar_slam::csv_text {

struct TextLine {
  std::size_t number = 0;  ///< 1-based
  std::string text;        ///< without the line break (LF or CRLF)
};

/// Every line of a text file. Throws an input Error when the path is missing, a folder or
/// unreadable.
std::vector<TextLine> read_text_lines(const std::string& path);

std::string_view trim(std::string_view s);
/// Blank, or a comment starting with '#'.
bool is_blank_or_comment(std::string_view s);
std::vector<std::string_view> split_whitespace(std::string_view s);
/// Splits on every `separator`; empty fields are kept (they matter in NMEA and CSV).
std::vector<std::string_view> split_on(std::string_view s, char separator);

/// The field (surrounding blanks allowed) as a finite double, else nullopt.
std::optional<double> parse_number(std::string_view field);
/// The field as an integer; "4.000" is accepted (KITTI OXTS writes integers that way).
std::optional<int> parse_integer(std::string_view field);

/// Shortest text that reads back as exactly the same double.
std::string format_exact(double value);
/// printf-style formatting into a std::string.
std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));

}  // namespace lidar_slam::csv_text
