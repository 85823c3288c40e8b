// GPS logs as CSV with a header that names the columns, e.g. "time,lat,lon,alt,fix,accuracy".
// Column order is free; names are matched case-insensitively against a few common spellings.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/time_parse.h"

namespace lidar_slam {
namespace {

struct Column {
  const char* name;  ///< how error messages call it
  std::vector<std::string> spellings;
  bool required;
};

enum ColumnId { kTime, kLat, kLon, kAlt, kFix, kAccuracy, kColumnCount };

const std::array<Column, kColumnCount>& columns() {
  static const std::array<Column, kColumnCount> kColumns{{
      {"time", {"time", "t", "stamp", "timestamp", "time_s"}, true},
      {"lat", {"lat", "latitude", "lat_deg"}, true},
      {"lon", {"lon", "lng", "long", "longitude", "lon_deg"}, true},
      {"alt", {"alt", "altitude", "height", "alt_m", "height_m"}, true},
      {"fix", {"fix", "quality", "fix_quality"}, false},
      {"accuracy", {"accuracy", "acc", "sigma", "accuracy_m"}, false},
  }};
  return kColumns;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

using Fields = std::vector<std::string_view>;

Fields split_row(std::string_view text, bool comma_separated) {
  return comma_separated ? csv_text::split_on(text, ',') : csv_text::split_whitespace(text);
}

// Index of each known column in the file, -1 when absent.
std::array<int, kColumnCount> map_header(const Fields& header, const std::string& path,
                                         std::size_t line) {
  std::array<int, kColumnCount> index;
  index.fill(-1);
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string name = lower(csv_text::trim(header[i]));
    for (std::size_t c = 0; c < kColumnCount; ++c) {
      const auto& spellings = columns()[c].spellings;
      if (index[c] < 0 && std::find(spellings.begin(), spellings.end(), name) != spellings.end()) {
        index[c] = static_cast<int>(i);
      }
    }
  }
  for (std::size_t c = 0; c < kColumnCount; ++c) {
    if (columns()[c].required && index[c] < 0) {
      std::string spellings;
      for (const auto& s : columns()[c].spellings) spellings += (spellings.empty() ? "" : ", ") + s;
      throw_input_error(path, static_cast<std::int64_t>(line),
                        std::string("header has no '") + columns()[c].name + "' column (one of " +
                            spellings + ")");
    }
  }
  return index;
}

class RowParser {
 public:
  RowParser(const std::string& path, std::size_t line, const Fields& fields)
      : path_(path), line_(line), fields_(fields) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(path_, static_cast<std::int64_t>(line_), message);
  }
  std::string_view field(int index) const { return csv_text::trim(fields_[index]); }
  std::size_t line() const { return line_; }

  double number(int index, const char* column) const {
    const auto v = csv_text::parse_number(field(index));
    if (!v) fail(std::string(column) + " '" + std::string(field(index)) + "' is not a number");
    return *v;
  }

  // Plain seconds, or a date-time such as KITTI's "2011-09-26 13:04:32.349659964".
  double time(int index) const {
    if (const auto v = csv_text::parse_number(field(index))) return *v;
    if (const auto v = parse_datetime_seconds(std::string(field(index)))) return *v;
    fail("time '" + std::string(field(index)) + "' is neither seconds nor YYYY-MM-DD HH:MM:SS");
  }

  // NMEA quality number, or a fix name (none, single, dgps, float, fixed).
  std::optional<FixQuality> fix(int index) const {
    const std::string_view f = field(index);
    if (f.empty()) return std::nullopt;
    if (const auto q = csv_text::parse_integer(f)) return fix_from_nmea_quality(*q);
    try {
      return parse_fix_name(lower(f));
    } catch (const Error&) {
      fail("fix '" + std::string(f) + "' is neither an NMEA quality number nor a fix name");
    }
  }

 private:
  const std::string& path_;
  std::size_t line_;
  const Fields& fields_;
};

// nullopt when the row says the receiver had no fix (quality 0 or "none"); its position
// fields may then be empty.
std::optional<GpsFix> parse_row(const RowParser& row, const std::array<int, kColumnCount>& at) {
  GpsFix fix;
  if (at[kFix] >= 0) {
    const std::string raw = lower(row.field(at[kFix]));
    if (csv_text::parse_integer(raw) == 0 || raw == "none") return std::nullopt;
    if (const auto q = row.fix(at[kFix])) fix.fix = *q;
  }
  fix.line = row.line();
  fix.stamp = row.time(at[kTime]);
  fix.lat_deg = row.number(at[kLat], "lat");
  fix.lon_deg = row.number(at[kLon], "lon");
  fix.alt_m = row.number(at[kAlt], "alt");
  const std::string problem = geodetic_problem(fix.lat_deg, fix.lon_deg, fix.alt_m);
  if (!problem.empty()) row.fail(problem);
  if (at[kAccuracy] >= 0 && !row.field(at[kAccuracy]).empty()) {
    fix.accuracy_m = row.number(at[kAccuracy], "accuracy");
  }
  return fix;
}

}  // namespace

GpsLog read_gps_csv(const std::string& path, const GpsReadOptions& options) {
  GpsLog log;
  log.path = path;
  log.format = "csv";

  const auto lines = csv_text::read_text_lines(path);
  std::optional<std::array<int, kColumnCount>> index;
  std::size_t column_count = 0;
  bool comma_separated = true;
  std::vector<GpsFix> candidates;
  for (const auto& line : lines) {
    if (csv_text::is_blank_or_comment(line.text)) continue;
    if (!index) {
      comma_separated = line.text.find(',') != std::string::npos;
      const Fields header = split_row(line.text, comma_separated);
      index = map_header(header, path, line.number);
      column_count = header.size();
      continue;
    }
    ++log.rows_read;
    const Fields fields = split_row(line.text, comma_separated);
    const RowParser row(path, line.number, fields);
    if (fields.size() != column_count) {
      row.fail("expected " + std::to_string(column_count) + " fields as in the header, found " +
               std::to_string(fields.size()));
    }
    if (const auto fix = parse_row(row, *index)) {
      candidates.push_back(*fix);
    } else {
      ++log.dropped[drop_reason::kNoFix];
    }
  }
  if (!index) throw_input_error(path, -1, "empty file: no header line naming the columns");
  accept_fixes(candidates, options, log);
  return log;
}

}  // namespace lidar_slam
