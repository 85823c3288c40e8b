#pragma once
// RTKLIB .pos fixtures written from KITTI drive 0005's OXTS, in the layout rtkpost writes
// (header lines, then "yyyy/mm/dd hh:mm:ss.sss lat lon height Q ns sdn sde sdu sdne sdeu sdun
// age ratio"), with known Q values: the test writer, independent of the reader.
#include <GeographicLib/Geocentric.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "lidar_slam/io/gps_log.h"

namespace lidar_slam::testing {

/// The Q of epoch i: mostly fixed, then float, DGPS, single and PPP, so every mapping is hit.
inline int fixture_q(std::size_t i) {
  static const int kPattern[] = {1, 1, 1, 1, 1, 2, 2, 4, 5, 6};
  return kPattern[i % 10];
}

/// The sdn = sde the fixture states for a Q (metres).
inline double fixture_sigma(int q) {
  switch (q) {
    case 1:
      return 0.01;
    case 2:
      return 0.2;
    case 4:
      return 0.5;
    case 5:
      return 2.0;
    default:
      return 0.1;  // PPP
  }
}

enum class PosStyle { kGpstLatLon, kUtcLatLon, kGpstEcef, kGpsWeekLatLon };

inline std::string calendar(double t) {
  const double whole = std::floor(t);
  const auto secs = static_cast<long long>(whole);
  const long long days = secs / 86400;
  long long rem = secs % 86400;
  // civil_from_days (H. Hinnant), the inverse of days_from_civil.
  long long z = days + 719468;
  const long long era = z / 146097;
  const long long doe = z - era * 146097;
  const long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long long mp = (5 * doy + 2) / 153;
  const long long d = doy - (153 * mp + 2) / 5 + 1;
  const long long m = mp < 10 ? mp + 3 : mp - 9;
  const long long y = yoe + era * 400 + (m <= 2 ? 1 : 0);
  char text[64];
  std::snprintf(text, sizeof text, "%04lld/%02lld/%02lld %02lld:%02lld:%06.3f", y, m, d, rem / 3600,
                (rem % 3600) / 60, static_cast<double>(rem % 60) + (t - whole));
  return text;
}

/// Writes `fixes` (UTC stamps) as a .pos file; GPST styles add `leap` seconds.
inline void write_rtklib_pos(const std::string& path, const std::vector<GpsFix>& fixes,
                             PosStyle style, int leap) {
  std::ofstream out(path);
  const bool ecef = style == PosStyle::kGpstEcef;
  const char* clock = style == PosStyle::kUtcLatLon ? "UTC " : "GPST";
  out << "% program   : RTKPOST ver.2.4.3 b34 (fixture)\n% pos mode  : Kinematic\n"
      << "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,"
         "ns=# of satellites)\n";
  out << "%  " << clock
      << (ecef ? "                  x-ecef(m)      y-ecef(m)      z-ecef(m)   Q  ns   sdx(m)   "
                 "sdy(m)   sdz(m)  sdxy(m)  sdyz(m)  sdzx(m) age(s)  ratio\n"
               : "                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   "
                 "sde(m)   sdu(m)  sdne(m)  sdeu(m)  sdun(m) age(s)  ratio\n");
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const GpsFix& f = fixes[i];
    const int q = fixture_q(i);
    const double s = fixture_sigma(q);
    const double t = f.stamp + (style == PosStyle::kUtcLatLon ? 0 : leap);
    char time[64];
    if (style == PosStyle::kGpsWeekLatLon) {
      const double since = t - 315964800.0;  // 1980-01-06
      const int week = static_cast<int>(since / 604800.0);
      std::snprintf(time, sizeof time, "%4d %10.3f", week, since - week * 604800.0);
    } else {
      std::snprintf(time, sizeof time, "%s", calendar(t).c_str());
    }
    char line[256];
    if (ecef) {
      double x, y, z;
      GeographicLib::Geocentric::WGS84().Forward(f.lat_deg, f.lon_deg, f.alt_m, x, y, z);
      // A horizontal-only sigma s turned to ECEF at the fix (east and north each s).
      const double la = f.lat_deg * M_PI / 180, lo = f.lon_deg * M_PI / 180;
      const double e[3] = {-std::sin(lo), std::cos(lo), 0};
      const double n[3] = {-std::sin(la) * std::cos(lo), -std::sin(la) * std::sin(lo),
                           std::cos(la)};
      auto c = [&](int a, int b) { return s * s * (e[a] * e[b] + n[a] * n[b]); };
      auto sd = [](double v) { return v < 0 ? -std::sqrt(-v) : std::sqrt(v); };
      std::snprintf(line, sizeof line,
                    "%s %14.4f %14.4f %14.4f %3d %3d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %6.2f "
                    "%6.1f\n",
                    time, x, y, z, q, 9, sd(c(0, 0)), sd(c(1, 1)), sd(c(2, 2)), sd(c(0, 1)),
                    sd(c(1, 2)), sd(c(2, 0)), 0.0, 0.0);
    } else {
      std::snprintf(line, sizeof line,
                    "%s %14.9f %14.9f %10.4f %3d %3d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %6.2f "
                    "%6.1f\n",
                    time, f.lat_deg, f.lon_deg, f.alt_m, q, 9, s, s, 2 * s, 0.0, 0.0, 0.0, 0.0,
                    0.0);
    }
    out << line;
  }
}

}  // namespace lidar_slam::testing
