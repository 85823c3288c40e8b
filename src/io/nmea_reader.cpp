// NMEA 0183 logs: positions from GGA, the date from RMC, the accuracy from GST. GGA carries
// only the time of day, so each GGA takes the date of the latest RMC before it.
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/nmea_sentence.h"
#include "lidar_slam/io/time_parse.h"
#include "nmea_lines.h"

namespace lidar_slam {
namespace {

constexpr double kDay = 86400.0;

using Fields = std::vector<std::string_view>;

struct Gga {
  GpsFix fix;
  double time_of_day = 0.0;
  std::size_t rmc_before = 0;  ///< number of RMC dates seen before this GGA
};

struct RmcDate {
  double day_start = 0.0;  ///< epoch seconds of the date's midnight
  double time_of_day = 0.0;
  /// Its position (no height: RMC has none), used when the log has no GGA at all.
  GpsFix fix;
};

// Everything a reader collects in one pass over the file.
struct Sentences {
  std::vector<Gga> ggas;
  std::vector<RmcDate> dates;
  std::size_t rows = 0;
  std::map<std::string, std::size_t> dropped;
  std::size_t rmc_rows = 0;                        ///< RMC sentences, rows when no GGA
  std::map<std::string, std::size_t> rmc_dropped;  ///< RMCs without a position
};

class LineParser {
 public:
  LineParser(const std::string& file, std::size_t line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(file_, static_cast<std::int64_t>(line_), message);
  }

  double number(const Fields& f, std::size_t i, const char* what) const {
    const auto v = csv_text::parse_number(f[i]);
    if (!v) fail(std::string(what) + " '" + std::string(f[i]) + "' is not a number");
    return *v;
  }

  int integer(const Fields& f, std::size_t i, const char* what) const {
    const auto v = csv_text::parse_integer(f[i]);
    if (!v) fail(std::string(what) + " '" + std::string(f[i]) + "' is not an integer");
    return *v;
  }

  // hhmmss[.sss] -> seconds of the day.
  double time_of_day(const Fields& f, std::size_t i) const {
    const std::string_view t = csv_text::trim(f[i]);
    const auto v = csv_text::parse_number(t);
    if (!v || t.size() < 6 || *v < 0) fail("time '" + std::string(t) + "' is not hhmmss.sss");
    const double hours = std::floor(*v / 10000.0);
    const double minutes = std::floor((*v - hours * 10000.0) / 100.0);
    const double seconds = *v - hours * 10000.0 - minutes * 100.0;
    if (hours > 23 || minutes > 59 || seconds >= 61)
      fail("time '" + std::string(t) + "' out of range");
    return hours * 3600.0 + minutes * 60.0 + seconds;
  }

  // (d)ddmm.mmmm + hemisphere -> signed degrees.
  double angle(const Fields& f, std::size_t i, double max_degrees, char positive,
               char negative) const {
    const double v = number(f, i, "coordinate");
    const double degrees = std::floor(v / 100.0);
    const double minutes = v - degrees * 100.0;
    if (v < 0 || minutes >= 60.0 || degrees > max_degrees) {
      fail("coordinate '" + std::string(f[i]) + "' is not (d)ddmm.mmmm");
    }
    const std::string_view h = csv_text::trim(f[i + 1]);
    if (h.size() != 1 || (h[0] != positive && h[0] != negative)) {
      fail("hemisphere '" + std::string(h) + "' is not " + positive + " or " + negative);
    }
    const double value = degrees + minutes / 60.0;
    return h[0] == negative ? -value : value;
  }

 private:
  const std::string& file_;
  std::size_t line_;
};

bool empty_field(const Fields& f, std::size_t i) {
  return i >= f.size() || csv_text::trim(f[i]).empty();
}

// GGA: 1 time, 2-5 lat/lon, 6 quality, 7 satellites, 8 HDOP, 9 altitude (MSL), 11 geoid
// separation. Returns nullopt (and counts why) when the sentence holds no usable position.
std::optional<Gga> parse_gga(const Fields& f, const LineParser& p, std::size_t line, Sentences& s) {
  if (f.size() < 10) p.fail("GGA has " + std::to_string(f.size()) + " fields, expected 15");
  const int quality = empty_field(f, 6) ? 0 : p.integer(f, 6, "fix quality");
  if (quality == 0 || empty_field(f, 2) || empty_field(f, 4)) {
    ++s.dropped[drop_reason::kNoFix];
    return std::nullopt;
  }
  Gga g;
  g.time_of_day = p.time_of_day(f, 1);
  g.fix.line = line;
  g.fix.lat_deg = p.angle(f, 2, 90.0, 'N', 'S');
  g.fix.lon_deg = p.angle(f, 4, 180.0, 'E', 'W');
  g.fix.fix = fix_from_nmea_quality(quality);
  if (!empty_field(f, 7)) g.fix.satellites = p.integer(f, 7, "satellites");
  if (!empty_field(f, 8)) g.fix.hdop = p.number(f, 8, "HDOP");
  if (empty_field(f, 9)) p.fail("GGA without altitude");
  // GGA gives the height above the geoid plus the geoid's height above the ellipsoid; their
  // sum is the ellipsoidal height that LocalCartesian expects. Without the separation the
  // geoid height is the best there is.
  g.fix.alt_m = p.number(f, 9, "altitude");
  if (!empty_field(f, 11)) g.fix.alt_m += p.number(f, 11, "geoid separation");
  // "9000.5,N" passes the ddmm check but is 90.008 deg, which GeographicLib turns into NaN.
  const std::string problem = geodetic_problem(g.fix.lat_deg, g.fix.lon_deg, g.fix.alt_m);
  if (!problem.empty()) p.fail(problem);
  return g;
}

// RMC's position: 2 status (A valid), 3-6 lat/lon, 12 mode (NMEA 2.3: A autonomous,
// D differential; E estimated, N none).
FixQuality rmc_fix(const Fields& f) {
  if (empty_field(f, 2) || csv_text::trim(f[2]) != "A" || empty_field(f, 3) || empty_field(f, 5)) {
    return FixQuality::kNone;
  }
  if (empty_field(f, 12)) return FixQuality::kSingle;
  const std::string_view mode = csv_text::trim(f[12]);
  if (mode == "D") return FixQuality::kDgps;
  return mode == "A" ? FixQuality::kSingle : FixQuality::kNone;
}

// RMC: 1 time, 9 date ddmmyy. The date dates the GGAs; the position serves only logs
// without GGA.
std::optional<RmcDate> parse_rmc(const Fields& f, const LineParser& p, std::size_t line,
                                 Sentences& s) {
  if (f.size() < 10) p.fail("RMC has " + std::to_string(f.size()) + " fields, expected 12+");
  if (empty_field(f, 9) || empty_field(f, 1)) return std::nullopt;
  const std::string_view d = csv_text::trim(f[9]);
  const auto v = csv_text::parse_integer(d);
  if (d.size() != 6 || !v) p.fail("date '" + std::string(d) + "' is not ddmmyy");
  const int day = *v / 10000, month = (*v / 100) % 100, yy = *v % 100;
  if (day < 1 || day > 31 || month < 1 || month > 12)
    p.fail("date '" + std::string(d) + "' out of range");
  // NMEA's two-digit year, pivoting like Unix time (1970-2069): GPS logs are all after 1980,
  // and simulated logs whose clock starts at 0 (1970-01-01) round-trip.
  const int year = yy >= 70 ? 1900 + yy : 2000 + yy;
  RmcDate r;
  r.day_start = static_cast<double>(days_from_civil(year, month, day)) * kDay;
  r.time_of_day = p.time_of_day(f, 1);
  ++s.rmc_rows;
  r.fix.fix = rmc_fix(f);
  r.fix.line = line;
  if (r.fix.fix == FixQuality::kNone) {
    ++s.rmc_dropped[drop_reason::kNoFix];
  } else {
    r.fix.lat_deg = p.angle(f, 3, 90.0, 'N', 'S');
    r.fix.lon_deg = p.angle(f, 5, 180.0, 'E', 'W');
    const std::string problem = geodetic_problem(r.fix.lat_deg, r.fix.lon_deg, r.fix.alt_m);
    if (!problem.empty()) p.fail(problem);
  }
  return r;
}

// GST: 1 time, 6 and 7 the 1-sigma errors of latitude and longitude in metres; the
// horizontal sigma is their root mean square. Belongs to the GGA of the same time.
void apply_gst(const Fields& f, const LineParser& p, Sentences& s) {
  if (f.size() < 8 || empty_field(f, 1) || empty_field(f, 6) || empty_field(f, 7) ||
      s.ggas.empty()) {
    return;  // a GST without errors or without a GGA to belong to carries nothing
  }
  const double time_of_day = p.time_of_day(f, 1);
  Gga& last = s.ggas.back();
  if (std::fabs(last.time_of_day - time_of_day) > 1e-6) return;
  const double sd_lat = p.number(f, 6, "latitude sigma");
  const double sd_lon = p.number(f, 7, "longitude sigma");
  last.fix.accuracy_m = std::sqrt(0.5 * (sd_lat * sd_lat + sd_lon * sd_lon));
}

Sentences scan_sentences(const std::string& path, const std::vector<csv_text::TextLine>& lines) {
  Sentences s;
  for (const auto& line : lines) {
    if (csv_text::trim(line.text).empty()) continue;
    const auto framed = nmea_unframe(line.text);
    if (!framed) {
      ++s.rows;
      ++s.dropped[drop_reason::kNotASentence];
      continue;
    }
    if (!framed->checksum_ok) {
      ++s.rows;
      ++s.dropped[drop_reason::kBadChecksum];
      continue;
    }
    const Fields f = csv_text::split_on(framed->body, ',');
    // Address = two-letter talker (GP, GN, GL, GA, BD...) + sentence type.
    const std::string_view address = f[0];
    if (address.size() != 5) continue;
    const std::string_view type = address.substr(2);
    const LineParser p(path, line.number);
    if (type == "GGA") {
      ++s.rows;
      if (auto g = parse_gga(f, p, line.number, s)) {
        g->rmc_before = s.dates.size();
        s.ggas.push_back(*g);
      }
    } else if (type == "RMC") {
      if (auto r = parse_rmc(f, p, line.number, s)) s.dates.push_back(*r);
    } else if (type == "GST") {
      apply_gst(f, p, s);
    }
  }
  return s;
}

// A GGA just after midnight can still meet the previous day's RMC (and the other way round);
// the two are never 12 h apart, so a larger gap is a day boundary.
double dated_stamp(const Gga& g, const RmcDate& date) {
  double stamp = date.day_start + g.time_of_day;
  const double rmc_stamp = date.day_start + date.time_of_day;
  if (stamp - rmc_stamp > kDay / 2) stamp -= kDay;
  if (stamp - rmc_stamp < -kDay / 2) stamp += kDay;
  return stamp;
}

// A log of RMC only (as a Velodyne's GPS input gets): the RMC positions, at height 0.
std::vector<GpsFix> rmc_candidates(const Sentences& s, GpsLog& log) {
  log.rows_read = s.rows + s.rmc_rows;
  for (const auto& [reason, count] : s.rmc_dropped) log.dropped[reason] += count;
  log.notes.push_back("no GGA sentence: positions from RMC, which has no height (taken as 0)");
  std::vector<GpsFix> candidates;
  for (const RmcDate& r : s.dates) {
    if (r.fix.fix == FixQuality::kNone) continue;
    GpsFix fix = r.fix;
    fix.stamp = r.day_start + r.time_of_day;
    candidates.push_back(fix);
  }
  return candidates;
}

}  // namespace

GpsLog read_nmea(const std::string& path, const GpsReadOptions& options) {
  return read_nmea_lines(path, csv_text::read_text_lines(path), options);
}

GpsLog read_nmea_lines(const std::string& path, const std::vector<csv_text::TextLine>& lines,
                       const GpsReadOptions& options) {
  Sentences s = scan_sentences(path, lines);
  GpsLog log;
  log.path = path;
  log.format = "nmea";
  log.rows_read = s.rows;
  log.dropped = s.dropped;
  log.dated = !s.dates.empty();
  if (!log.dated) {
    log.notes.push_back("no RMC sentence: stamps are seconds of day, without a date");
  }
  if (s.ggas.empty() && s.rmc_rows > 0) {
    accept_fixes(rmc_candidates(s, log), options, log);
    return log;
  }
  if (s.ggas.empty() && log.dropped.empty()) {
    log.notes.push_back("no GGA sentence: NMEA positions are read from GGA only");
  }

  std::vector<GpsFix> candidates;
  candidates.reserve(s.ggas.size());
  double day_offset = 0.0;
  double previous_time_of_day = -1.0;
  for (const Gga& g : s.ggas) {
    GpsFix fix = g.fix;
    if (log.dated) {
      // GGAs before the first RMC take its date: the receiver just had not sent one yet.
      fix.stamp = dated_stamp(g, s.dates[g.rmc_before == 0 ? 0 : g.rmc_before - 1]);
    } else {
      if (previous_time_of_day >= 0 && g.time_of_day < previous_time_of_day - kDay / 2) {
        day_offset += kDay;  // midnight passed
      }
      previous_time_of_day = g.time_of_day;
      fix.stamp = day_offset + g.time_of_day;
    }
    candidates.push_back(fix);
  }
  accept_fixes(candidates, options, log);
  return log;
}

}  // namespace lidar_slam
