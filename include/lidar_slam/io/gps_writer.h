#pragma once
// Writes GPS fixes as NMEA 0183 or CSV, in forms that read_gps_log reads back to the precision
// of the format (the simulator writes its RTK-GPS logs with these).
#include <string>
#include <vector>

#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {

/// One $GPGGA + $GPRMC pair per fix, with valid checksums (plus $GPGST carrying the accuracy
/// when a fix states one). Stamps are epoch seconds, 1970-2069 (RMC's two-digit year; a clock
/// starting at 0 is 1970-01-01): RMC gets the UTC date, times are written
/// to 1 ms, latitude/longitude minutes to 1e-7 (0.2 mm), altitude to 0.1 mm. The altitude
/// field holds the ellipsoidal height and the geoid separation is written as 0, so
/// altitude + separation gives alt_m back. A fix of quality none is written with quality 0
/// (and RMC status V), which readers drop as "no fix".
void write_nmea(const std::string& path, const std::vector<GpsFix>& fixes);

/// "time,lat,lon,alt,fix,accuracy": time %.9f, degrees to 1e-10, altitude to 0.1 mm, fix on
/// the NMEA scale, accuracy empty when unknown.
void write_gps_csv(const std::string& path, const std::vector<GpsFix>& fixes);

}  // namespace lidar_slam
