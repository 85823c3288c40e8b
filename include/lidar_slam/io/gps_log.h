#pragma once
// GPS/INS reference logs: KITTI OXTS folders, NMEA 0183 (GGA + RMC) and CSV with a header.
// Geodetic positions are converted to local east-north-up metres with GeographicLib's
// LocalCartesian, origin at the first accepted fix.
#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace lidar_slam {

/// Fix quality on NMEA GGA's scale, whatever the source format.
enum class FixQuality : int {
  kNone = 0,
  kSingle = 1,
  kDgps = 2,
  kRtkFixed = 4,
  kRtkFloat = 5,
};

/// Ranks fix qualities from worst to best (none < single < dgps < float < fixed).
int fix_rank(FixQuality q);
/// Parses none | single | dgps | float | fixed.
FixQuality parse_fix_name(const std::string& name);
const char* fix_name(FixQuality q);

struct GpsFix {
  double stamp = 0.0;  ///< seconds (same clock as the frame times of the matching sequence)
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;  ///< alt: ellipsoidal when known
  Eigen::Vector3d enu = Eigen::Vector3d::Zero();      ///< local ENU metres
  FixQuality fix = FixQuality::kSingle;
  int satellites = -1;
  double hdop = -1.0;
  double accuracy_m = -1.0;  ///< horizontal 1-sigma when the log states it, else -1
  std::size_t line = 0;      ///< source line (or record index for OXTS)
  // OXTS extras (has_attitude false for NMEA/CSV).
  bool has_attitude = false;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< radians; OXTS convention (yaw 0 = east)
  double vf = 0.0, vl = 0.0, vu = 0.0;        ///< m/s, level heading-aligned frame
  int posmode = -1, navstat = -1;
};

struct GpsLog {
  std::string path;
  std::string format;  ///< "oxts", "nmea" or "csv"
  std::vector<GpsFix> fixes;  ///< accepted fixes, time-ordered
  double origin_lat = 0.0, origin_lon = 0.0, origin_alt = 0.0;
  std::size_t rows_read = 0;
  /// Reason -> count of rows dropped (bad checksum, no fix, below min fix, duplicate time...).
  std::map<std::string, std::size_t> dropped;
};

struct GpsReadOptions {
  FixQuality min_fix = FixQuality::kSingle;
};

/// Detects the format: a folder with data/*.txt + timestamps.txt (or a drive folder with
/// oxts/) is OXTS; a file whose lines start with '$' is NMEA; otherwise CSV with a header.
GpsLog read_gps_log(const std::string& path, const GpsReadOptions& options = {});

}  // namespace lidar_slam
