#pragma once
// RTKLIB solution files (.pos, as rtkpost and rnx2rtkp write them): '%' header lines, the
// last of which names the columns, then one epoch per line. Read: time as GPST or UTC
// calendar date (yyyy/mm/dd hh:mm:ss.sss) or GPS week + seconds; position as latitude/
// longitude in degrees (decimal or d m s) + height, or ECEF x/y/z; then Q, ns and the
// standard deviations.
#include <string>

#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {

/// RTKLIB's Q: 1 fix, 2 float, 3 SBAS, 4 DGPS, 5 single, 6 PPP -> fixed, float, dgps, dgps,
/// single, dgps (PPP is no RTK solution, so a float or fixed minimum keeps RTK only); other
/// values -> none.
FixQuality fix_from_rtklib_q(int q);

/// GPST - UTC in whole seconds at a GPS time (seconds since the Unix epoch on the GPS clock):
/// 0 from 1980-01-06, 18 since 2017-01-01 (IERS bulletin C; none announced since).
int gps_leap_seconds(double gps_time);

/// Reads a .pos file: stamps in UTC (GPST minus the leap seconds, reported in the notes), the
/// horizontal 1-sigma from sdn/sde (or the ECEF covariance turned to east-north) as accuracy.
GpsLog read_rtklib_pos(const std::string& path, const GpsReadOptions& options = {});

}  // namespace lidar_slam
