// KITTI raw OXTS folders: data/NNNNNNNNNN.txt holds one record of 30 numbers per frame (names
// in dataformat.txt) and timestamps.txt the date-time of each record, line i for file i.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/time_parse.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

// Field positions in a record, in the order of dataformat.txt.
enum OxtsField : std::size_t {
  kLat = 0,
  kLon,
  kAlt,
  kRoll,
  kPitch,
  kYaw,
  kVn,
  kVe,
  kVf,
  kVl,
  kVu,
  kPosAccuracy = 23,
  kVelAccuracy,
  kNavstat,
  kNumsats,
  kPosmode,
  kVelmode,
  kOrimode,
  kFieldCount
};

bool is_folder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

fs::path oxts_folder(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (is_folder(p / "data") && fs::is_regular_file(p / "timestamps.txt", ec)) return p;
  if (is_folder(p / "oxts")) return p / "oxts";
  throw_input_error(path, -1, "not a KITTI OXTS folder (needs data/ and timestamps.txt)");
}

// The error-code overloads throughout: an unreadable folder is bad input, and the throwing
// ones would end the process as an internal error.
std::vector<fs::path> record_files(const fs::path& data_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(data_dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_regular_file(type_ec) && it->path().extension() == ".txt") {
      files.push_back(it->path());
    }
  }
  if (ec) throw_input_error(data_dir.string(), -1, "cannot list the folder: " + ec.message());
  // Directory order is arbitrary; the zero-padded names sort into record order.
  std::sort(files.begin(), files.end());
  return files;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The number a file name of digits spells, compared as text: a name of 21 digits is just
// not record i (std::stoull would throw out_of_range).
bool names_record(const std::string& digits, std::size_t i) {
  const std::size_t first = digits.find_first_not_of('0');
  const std::string number = first == std::string::npos ? "0" : digits.substr(first);
  return number == std::to_string(i);
}

// Record i must be file i: a gap would silently pair records with the wrong timestamps.
void check_numbering(const std::vector<fs::path>& files) {
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string stem = files[i].stem().string();
    if (all_digits(stem) && !names_record(stem, i)) {
      throw_input_error(files[i].string(), -1,
                        "record files are not numbered 0.." + std::to_string(files.size() - 1) +
                            " (expected record " + std::to_string(i) + " here)");
    }
  }
}

// The times of timestamps.txt, and the line of each (for the message when they do not match
// the record files one to one).
struct Timestamps {
  std::vector<double> stamps;
  std::vector<std::int64_t> lines;
  std::int64_t last_line = 0;
};

Timestamps read_timestamps(const fs::path& file) {
  Timestamps t;
  for (const auto& line : csv_text::read_text_lines(file.string())) {
    t.last_line = static_cast<std::int64_t>(line.number);
    if (csv_text::trim(line.text).empty()) continue;
    const auto seconds = parse_datetime_seconds(line.text);
    if (!seconds) {
      throw_input_error(file.string(), t.last_line,
                        "expected a date-time 'YYYY-MM-DD HH:MM:SS.fffffffff'");
    }
    t.stamps.push_back(*seconds);
    t.lines.push_back(t.last_line);
  }
  return t;
}

// One time per record file: the first time without a record, or the line after the last
// time when records are left without one.
void check_one_time_per_record(const fs::path& file, const Timestamps& t, std::size_t records) {
  if (t.stamps.size() == records) return;
  const std::int64_t line = t.stamps.size() > records ? t.lines[records] : t.last_line + 1;
  throw_input_error(file.string(), line,
                    "has " + std::to_string(t.stamps.size()) + " times but data/ has " +
                        std::to_string(records) + " records");
}

// Status fields are integers that KITTI sometimes prints as "4.00000000000000".
int status_value(double value, const std::string& file, std::size_t line, const char* name) {
  if (value != std::floor(value) || std::fabs(value) > 1e9) {
    throw_input_error(
        file, static_cast<std::int64_t>(line),
        std::string(name) + " " + csv_text::format("%g", value) + " is not an integer");
  }
  return static_cast<int>(value);
}

GpsFix read_record(const fs::path& file, std::size_t index) {
  const std::string name = file.string();
  std::vector<double> values;
  std::size_t value_line = 0;
  for (const auto& line : csv_text::read_text_lines(name)) {
    const auto fields = csv_text::split_whitespace(line.text);
    if (fields.empty()) continue;
    const auto at = static_cast<std::int64_t>(line.number);
    if (value_line != 0) throw_input_error(name, at, "a record file holds one line of values");
    value_line = line.number;
    if (fields.size() != kFieldCount) {
      throw_input_error(name, at,
                        "expected " + std::to_string(kFieldCount) +
                            " values (see dataformat.txt), found " + std::to_string(fields.size()));
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const auto v = csv_text::parse_number(fields[k]);
      if (!v) {
        throw_input_error(
            name, at,
            "value " + std::to_string(k + 1) + " '" + std::string(fields[k]) + "' is not a number");
      }
      values.push_back(*v);
    }
  }
  if (values.empty()) throw_input_error(name, 1, "empty record");

  // Out of range, GeographicLib's ENU conversion returns NaN (found by fuzz_oxts).
  const std::string problem = geodetic_problem(values[kLat], values[kLon], values[kAlt]);
  if (!problem.empty()) throw_input_error(name, static_cast<std::int64_t>(value_line), problem);
  GpsFix fix;
  fix.line = index;
  fix.lat_deg = values[kLat];
  fix.lon_deg = values[kLon];
  fix.alt_m = values[kAlt];
  fix.has_attitude = true;
  fix.roll = values[kRoll];
  fix.pitch = values[kPitch];
  fix.yaw = values[kYaw];
  fix.vf = values[kVf];
  fix.vl = values[kVl];
  fix.vu = values[kVu];
  fix.accuracy_m = values[kPosAccuracy];
  fix.velocity_accuracy_mps = values[kVelAccuracy];
  fix.navstat = status_value(values[kNavstat], name, value_line, "navstat");
  fix.satellites = status_value(values[kNumsats], name, value_line, "numsats");
  fix.posmode = status_value(values[kPosmode], name, value_line, "posmode");
  fix.fix = fix_from_oxts_posmode(fix.posmode);
  return fix;
}

}  // namespace

GpsLog read_oxts(const std::string& path, const GpsReadOptions& options) {
  const fs::path folder = oxts_folder(path);
  const fs::path timestamps_file = folder / "timestamps.txt";
  const std::vector<fs::path> files = record_files(folder / "data");
  if (files.empty()) throw_input_error((folder / "data").string(), -1, "no record files (*.txt)");
  check_numbering(files);
  const Timestamps times = read_timestamps(timestamps_file);
  check_one_time_per_record(timestamps_file, times, files.size());
  const std::vector<double>& stamps = times.stamps;

  std::vector<GpsFix> candidates;
  candidates.reserve(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    GpsFix fix = read_record(files[i], i);
    fix.stamp = stamps[i];
    candidates.push_back(fix);
  }

  GpsLog log;
  log.path = folder.string();
  log.format = "oxts";
  log.rows_read = candidates.size();
  accept_fixes(candidates, options, log);
  return log;
}

}  // namespace lidar_slam
