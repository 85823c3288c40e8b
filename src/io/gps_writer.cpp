#include "lidar_slam/io/gps_writer.h"

#include <cmath>
#include <cstdint>
#include <string>

#include "csv_text.h"
#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/io/nmea_sentence.h"

namespace lidar_slam {
namespace {

struct CivilDate {
  int year, month, day;
};

// Inverse of days_from_civil (Hinnant's algorithm), for the RMC date.
CivilDate civil_from_days(std::int64_t days) {
  days += 719468;
  const std::int64_t era = (days >= 0 ? days : days - 146096) / 146097;
  const auto doe = static_cast<unsigned>(days - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned day = doy - (153 * mp + 2) / 5 + 1;
  const unsigned month = mp < 10 ? mp + 3 : mp - 9;
  const auto year = static_cast<int>(static_cast<std::int64_t>(yoe) + era * 400 + (month <= 2));
  return {year, static_cast<int>(month), static_cast<int>(day)};
}

struct UtcTime {
  CivilDate date;
  std::string hhmmss;  ///< "hhmmss.sss"
};

// Rounds to whole milliseconds first, so 23:59:59.9996 becomes the next day's 00:00:00.000
// instead of an invalid "240000.000".
UtcTime utc_time(double stamp) {
  const auto ms = static_cast<std::int64_t>(std::llround(stamp * 1000.0));
  const std::int64_t ms_per_day = 86400000;
  std::int64_t day = ms / ms_per_day;
  std::int64_t ms_of_day = ms % ms_per_day;
  if (ms_of_day < 0) {
    ms_of_day += ms_per_day;
    --day;
  }
  const auto h = ms_of_day / 3600000, m = (ms_of_day / 60000) % 60, s = (ms_of_day / 1000) % 60;
  const auto frac = ms_of_day % 1000;
  return {civil_from_days(day),
          csv_text::format("%02lld%02lld%02lld.%03lld", static_cast<long long>(h),
                           static_cast<long long>(m), static_cast<long long>(s),
                           static_cast<long long>(frac))};
}

// "ddmm.mmmmmmm,N" with the minutes rounded in integer units of 1e-7', so rounding can never
// print 60 minutes.
std::string nmea_angle(double degrees, int degree_digits, char positive, char negative) {
  constexpr std::int64_t kUnitsPerMinute = 10000000;
  const auto units = static_cast<std::int64_t>(std::llround(std::fabs(degrees) * 60.0 * 1e7));
  const auto whole_degrees = units / (60 * kUnitsPerMinute);
  const auto rest = units % (60 * kUnitsPerMinute);
  return csv_text::format(
      "%0*lld%02lld.%07lld,%c", degree_digits, static_cast<long long>(whole_degrees),
      static_cast<long long>(rest / kUnitsPerMinute),
      static_cast<long long>(rest % kUnitsPerMinute), degrees < 0 ? negative : positive);
}

// RMC's mode indicator (NMEA 2.3): A autonomous, D differential, F RTK float, R RTK fixed.
char rmc_mode(FixQuality q) {
  switch (q) {
    case FixQuality::kNone:
      return 'N';
    case FixQuality::kSingle:
      return 'A';
    case FixQuality::kDgps:
      return 'D';
    case FixQuality::kRtkFloat:
      return 'F';
    case FixQuality::kRtkFixed:
      return 'R';
  }
  return 'N';
}

std::string nmea_epoch(const GpsFix& fix) {
  const UtcTime t = utc_time(fix.stamp);
  const std::string lat = nmea_angle(fix.lat_deg, 2, 'N', 'S');
  const std::string lon = nmea_angle(fix.lon_deg, 3, 'E', 'W');
  const std::string sats = fix.satellites >= 0 ? csv_text::format("%02d", fix.satellites) : "";
  const std::string hdop = fix.hdop >= 0 ? csv_text::format("%.2f", fix.hdop) : "";
  std::string out =
      nmea_frame(csv_text::format("GPGGA,%s,%s,%s,%d,%s,%s,%.4f,M,0.0000,M,,", t.hhmmss.c_str(),
                                  lat.c_str(), lon.c_str(), static_cast<int>(fix.fix), sats.c_str(),
                                  hdop.c_str(), fix.alt_m)) +
      "\r\n";
  if (fix.accuracy_m >= 0) {
    out += nmea_frame(csv_text::format("GPGST,%s,,,,,%.4f,%.4f,", t.hhmmss.c_str(), fix.accuracy_m,
                                       fix.accuracy_m)) +
           "\r\n";
  }
  out += nmea_frame(csv_text::format("GPRMC,%s,%c,%s,%s,,,%02d%02d%02d,,,%c", t.hhmmss.c_str(),
                                     fix.fix == FixQuality::kNone ? 'V' : 'A', lat.c_str(),
                                     lon.c_str(), t.date.day, t.date.month, t.date.year % 100,
                                     rmc_mode(fix.fix))) +
         "\r\n";
  return out;
}

}  // namespace

void write_nmea(const std::string& path, const std::vector<GpsFix>& fixes) {
  std::string text;
  for (const GpsFix& fix : fixes) text += nmea_epoch(fix);
  write_text_atomically(path, text);
}

void write_gps_csv(const std::string& path, const std::vector<GpsFix>& fixes) {
  std::string text = "time,lat,lon,alt,fix,accuracy\n";
  for (const GpsFix& fix : fixes) {
    const std::string accuracy =
        fix.accuracy_m >= 0 ? csv_text::format("%.4f", fix.accuracy_m) : "";
    text += csv_text::format("%.9f,%.10f,%.10f,%.4f,%d,%s\n", fix.stamp, fix.lat_deg, fix.lon_deg,
                             fix.alt_m, static_cast<int>(fix.fix), accuracy.c_str());
  }
  write_text_atomically(path, text);
}

}  // namespace lidar_slam
