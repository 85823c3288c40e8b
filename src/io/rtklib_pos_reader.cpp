#include <GeographicLib/Geocentric.hpp>

#include <Eigen/Core>
#include <cmath>
#include <set>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/rtklib_pos.h"
#include "lidar_slam/io/time_parse.h"

namespace lidar_slam {
namespace {

constexpr double kDay = 86400.0;
constexpr double kPi = 3.14159265358979323846;

using Fields = std::vector<std::string_view>;

// What the column header says about the lines after it.
struct Layout {
  bool utc = false;    // times in UTC, else GPST
  bool ecef = false;   // x/y/z, else latitude/longitude/height
  bool dms = false;    // latitude/longitude as d m s
  bool known = false;  // a column header was seen
};

Layout read_layout(std::string_view header) {
  Layout l;
  const auto has = [&](const char* s) { return header.find(s) != std::string_view::npos; };
  l.known = has("latitude") || has("x-ecef");
  l.utc = has("UTC") && !has("GPST");
  l.ecef = has("x-ecef");
  l.dms = has("latitude(d'");
  return l;
}

class PosLine {
 public:
  PosLine(const std::string& file, std::size_t line, Fields f)
      : file_(file), line_(line), f_(std::move(f)) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw_input_error(file_, static_cast<std::int64_t>(line_), message);
  }
  std::size_t size() const { return f_.size(); }
  std::string_view at(std::size_t i) const { return f_[i]; }

  double number(std::size_t i, const char* what) const {
    if (i >= f_.size()) fail(std::string("no ") + what + " (line too short)");
    const auto v = csv_text::parse_number(f_[i]);
    if (!v || !std::isfinite(*v))
      fail(std::string(what) + " '" + std::string(f_[i]) + "' is not a number");
    return *v;
  }

  int integer(std::size_t i, const char* what) const {
    if (i >= f_.size()) fail(std::string("no ") + what + " (line too short)");
    const auto v = csv_text::parse_integer(f_[i]);
    if (!v) fail(std::string(what) + " '" + std::string(f_[i]) + "' is not an integer");
    return *v;
  }

 private:
  const std::string& file_;
  std::size_t line_;
  Fields f_;
};

// yyyy/mm/dd hh:mm:ss.sss (two fields) or week + seconds of week: seconds since the Unix
// epoch on the file's clock, and how many fields it took.
std::pair<double, std::size_t> read_time(const PosLine& p) {
  if (p.size() > 0 && p.at(0).find('/') != std::string_view::npos) {
    const std::string date(p.at(0));
    // yyyy/mm/dd: checked before it is cut up (a shorter date would cut out of range).
    const bool shaped = date.size() == 10 && date[4] == '/' && date[7] == '/';
    const std::string text = shaped ? date.substr(0, 4) + "-" + date.substr(5, 2) + "-" +
                                          date.substr(8, 2) + " " +
                                          std::string(p.size() > 1 ? p.at(1) : "")
                                    : std::string();
    const auto t = shaped ? parse_datetime_seconds(text) : std::nullopt;
    if (!t) p.fail("time '" + date + " ...' is not yyyy/mm/dd hh:mm:ss.sss");
    return {*t, 2};
  }
  const int week = p.integer(0, "GPS week");
  const double tow = p.number(1, "seconds of week");
  // Week 9999 is the year 2171: past it the line is not a GPS time (and week * 7 would overflow).
  if (week < 0 || week > 9999 || tow < 0 || tow >= 7 * kDay)
    p.fail("GPS week/seconds out of range (week 0-9999, seconds 0-604800)");
  const double gps_epoch = static_cast<double>(days_from_civil(1980, 1, 6)) * kDay;
  return {gps_epoch + static_cast<double>(week) * 7.0 * kDay + tow, 2};
}

// d m s (signed degrees) from three fields.
double dms(const PosLine& p, std::size_t i, const char* what) {
  const double d = p.number(i, what), m = p.number(i + 1, what), s = p.number(i + 2, what);
  const bool negative = p.at(i).front() == '-';
  const double v = std::abs(d) + m / 60.0 + s / 3600.0;
  return negative ? -v : v;
}

double signed_square(double sd) { return sd * std::abs(sd); }  // RTKLIB writes sign*sqrt|c|

// The ECEF covariance (sdx sdy sdz sdxy sdyz sdzx) turned into east-north at the fix:
// horizontal 1-sigma = sqrt((c_ee + c_nn) / 2).
double ecef_horizontal_sigma(const PosLine& p, std::size_t at, double lat, double lon) {
  Eigen::Matrix3d c;
  const double xx = signed_square(p.number(at, "sdx")), yy = signed_square(p.number(at + 1, "sdy"));
  const double zz = signed_square(p.number(at + 2, "sdz"));
  const double xy = signed_square(p.number(at + 3, "sdxy"));
  const double yz = signed_square(p.number(at + 4, "sdyz"));
  const double zx = signed_square(p.number(at + 5, "sdzx"));
  c << xx, xy, zx, xy, yy, yz, zx, yz, zz;
  const double sl = std::sin(lat * kPi / 180), cl = std::cos(lat * kPi / 180);
  const double so = std::sin(lon * kPi / 180), co = std::cos(lon * kPi / 180);
  Eigen::Matrix<double, 2, 3> r;
  r << -so, co, 0, -sl * co, -sl * so, cl;  // east, north rows
  const Eigen::Matrix2d h = r * c * r.transpose();
  return std::sqrt(std::max(0.0, 0.5 * (h(0, 0) + h(1, 1))));
}

struct Epoch {
  GpsFix fix;
  bool has_sigma = false;
};

Epoch read_epoch(const PosLine& p, const Layout& l, std::size_t line) {
  Epoch e;
  auto [t, at] = read_time(p);
  e.fix.stamp = t;
  e.fix.line = line;
  if (l.ecef) {
    const double x = p.number(at, "x-ecef"), y = p.number(at + 1, "y-ecef");
    const double z = p.number(at + 2, "z-ecef");
    GeographicLib::Geocentric::WGS84().Reverse(x, y, z, e.fix.lat_deg, e.fix.lon_deg, e.fix.alt_m);
    at += 3;
  } else if (l.dms) {
    e.fix.lat_deg = dms(p, at, "latitude");
    e.fix.lon_deg = dms(p, at + 3, "longitude");
    e.fix.alt_m = p.number(at + 6, "height");
    at += 7;
  } else {
    e.fix.lat_deg = p.number(at, "latitude");
    e.fix.lon_deg = p.number(at + 1, "longitude");
    e.fix.alt_m = p.number(at + 2, "height");
    at += 3;
  }
  if (std::abs(e.fix.lat_deg) > 90 || std::abs(e.fix.lon_deg) > 180)
    p.fail("position out of range");
  e.fix.fix = fix_from_rtklib_q(p.integer(at, "Q"));
  e.fix.satellites = p.integer(at + 1, "ns");
  if (p.size() >= at + 8) {
    e.has_sigma = true;
    if (l.ecef) {
      e.fix.accuracy_m = ecef_horizontal_sigma(p, at + 2, e.fix.lat_deg, e.fix.lon_deg);
    } else {
      const double sdn = p.number(at + 2, "sdn"), sde = p.number(at + 3, "sde");
      e.fix.accuracy_m = std::sqrt(0.5 * (sdn * sdn + sde * sde));
    }
  }
  return e;
}

}  // namespace

FixQuality fix_from_rtklib_q(int q) {
  switch (q) {
    case 1:
      return FixQuality::kRtkFixed;
    case 2:
      return FixQuality::kRtkFloat;
    case 3:  // SBAS
    case 4:  // DGPS
    case 6:  // PPP
      return FixQuality::kDgps;
    case 5:
      return FixQuality::kSingle;
    default:
      return FixQuality::kNone;
  }
}

int gps_leap_seconds(double gps_time) {
  // Dates (UTC) from which GPST - UTC took each value, 1 through 18.
  static const int kSteps[][3] = {
      {1981, 7, 1}, {1982, 7, 1}, {1983, 7, 1}, {1985, 7, 1}, {1988, 1, 1}, {1990, 1, 1},
      {1991, 1, 1}, {1992, 7, 1}, {1993, 7, 1}, {1994, 7, 1}, {1996, 1, 1}, {1997, 7, 1},
      {1999, 1, 1}, {2006, 1, 1}, {2009, 1, 1}, {2012, 7, 1}, {2015, 7, 1}, {2017, 1, 1}};
  int leap = 0;
  for (const auto& s : kSteps) {
    const double utc_start = static_cast<double>(days_from_civil(s[0], s[1], s[2])) * kDay;
    if (gps_time - leap - 1 >= utc_start) ++leap;  // the GPS clock at that instant is ahead
  }
  return leap;
}

GpsLog read_rtklib_pos(const std::string& path, const GpsReadOptions& options) {
  GpsLog log;
  log.path = path;
  log.format = "rtklib";
  Layout layout;
  std::vector<GpsFix> candidates;
  std::set<int> leaps;
  std::size_t with_sigma = 0;
  for (const auto& line : csv_text::read_text_lines(path)) {
    const std::string_view text = csv_text::trim(line.text);
    if (text.empty()) continue;
    if (text.front() == '%') {
      if (read_layout(text).known) layout = read_layout(text);
      continue;
    }
    if (!layout.known) {
      throw_input_error(path, static_cast<std::int64_t>(line.number),
                        "data before the '%' column header (GPST/UTC latitude... or x-ecef...)");
    }
    ++log.rows_read;
    Epoch e = read_epoch(PosLine(path, line.number, csv_text::split_whitespace(text)), layout,
                         line.number);
    if (!layout.utc) {
      const int leap = gps_leap_seconds(e.fix.stamp);
      leaps.insert(leap);
      e.fix.stamp -= leap;
    }
    with_sigma += e.has_sigma ? 1 : 0;
    if (e.fix.fix == FixQuality::kNone) {
      ++log.dropped[drop_reason::kNoFix];
      continue;
    }
    candidates.push_back(e.fix);
  }
  if (!layout.utc && !leaps.empty()) {
    std::string list;
    for (int l : leaps) list += (list.empty() ? "" : ", ") + std::to_string(l);
    log.notes.push_back("times in GPST, turned to UTC by subtracting " + list + " leap seconds");
  }
  if (layout.utc) log.notes.push_back("times in UTC");
  if (with_sigma < log.rows_read)
    log.notes.push_back("some epochs without sdn/sde: accuracy unknown");
  accept_fixes(candidates, options, log);
  return log;
}

}  // namespace lidar_slam
