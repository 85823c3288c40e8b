#pragma once
// GPS/INS reference logs: KITTI OXTS folders, NMEA 0183 (GGA + RMC) and CSV with a header.
// Geodetic positions are converted to local east-north-up metres with GeographicLib's
// LocalCartesian, origin at the first accepted fix.
#include <Eigen/Core>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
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

/// NMEA GGA quality indicator -> FixQuality: 1 single, 2 dgps, 3 (PPS) single, 4 fixed,
/// 5 float; 0 and 6-8 (estimated, manual, simulated: not satellite fixes) -> none.
FixQuality fix_from_nmea_quality(int quality);
/// OXTS posmode -> FixQuality. OXTS numbers modes differently from NMEA (3 SPS, 4 differential,
/// 5 RTK float, 6 RTK integer); see the mapping in gps_log.cpp.
FixQuality fix_from_oxts_posmode(int posmode);

struct GpsFix {
  double stamp = 0.0;  ///< seconds (same clock as the frame times of the matching sequence)
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;  ///< alt: ellipsoidal when known
  Eigen::Vector3d enu = Eigen::Vector3d::Zero();     ///< local ENU metres
  FixQuality fix = FixQuality::kSingle;
  int satellites = -1;
  double hdop = -1.0;
  double accuracy_m = -1.0;  ///< horizontal 1-sigma when the log states it, else -1
  /// OXTS vel_accuracy: the INS's 1-sigma of its north/east velocity, m/s; -1 when not stated.
  double velocity_accuracy_mps = -1.0;
  std::size_t line = 0;  ///< source line (or record index for OXTS)
  // OXTS extras (has_attitude false for NMEA/CSV).
  bool has_attitude = false;
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< radians; OXTS convention (yaw 0 = east)
  double vf = 0.0, vl = 0.0, vu = 0.0;        ///< m/s, level heading-aligned frame
  int posmode = -1, navstat = -1;
};

struct GpsLog {
  std::string path;
  std::string format;         ///< "oxts", "nmea" or "csv"
  std::vector<GpsFix> fixes;  ///< accepted fixes, time-ordered
  double origin_lat = 0.0, origin_lon = 0.0, origin_alt = 0.0;
  std::size_t rows_read = 0;
  /// Reason -> count of rows dropped (bad checksum, no fix, below min fix, duplicate time...).
  /// rows_read == fixes.size() + the sum of these counts.
  std::map<std::string, std::size_t> dropped;
  /// False when the log has no date (NMEA without RMC): stamps are then seconds since the
  /// first day's midnight, not since the epoch.
  bool dated = true;
  /// Human-readable remarks about how the log was read (e.g. the missing date).
  std::vector<std::string> notes;
};

struct GpsReadOptions {
  // Callers write {FixQuality::kNone}: the constructor keeps that form warning-free.
  GpsReadOptions(FixQuality min_fix_ = FixQuality::kSingle, std::string topic_ = {})
      : min_fix(min_fix_), topic(std::move(topic_)) {}
  FixQuality min_fix = FixQuality::kSingle;
  /// Bag topic of the NavSatFix messages (--gps-topic); empty picks the bag's only one.
  std::string topic;
};

/// Reasons used in GpsLog::dropped.
namespace drop_reason {
constexpr const char* kBadChecksum = "bad checksum";
constexpr const char* kNoFix = "no fix";
constexpr const char* kBelowMinFix = "below min fix";
constexpr const char* kDuplicateTime = "duplicate time";
constexpr const char* kTimeBackwards = "time going backwards";
constexpr const char* kNotASentence = "not an NMEA sentence";
}  // namespace drop_reason

/// Detects the format: a folder with data/*.txt + timestamps.txt (or a drive folder with
/// oxts/) is OXTS; a .pcap/.pcapng file is a Velodyne capture whose position packets hold
/// NMEA (velodyne_gps.h); a .pos file is an RTKLIB solution (rtklib_pos.h); a ROS 2 .db3 bag
/// (or its folder) holds sensor_msgs/msg/NavSatFix messages; a file whose
/// lines start with '$' is NMEA; otherwise CSV with a
/// header.
GpsLog read_gps_log(const std::string& path, const GpsReadOptions& options = {});

/// The readers behind read_gps_log, for callers that know the format.
GpsLog read_oxts(const std::string& path, const GpsReadOptions& options = {});
GpsLog read_nmea(const std::string& path, const GpsReadOptions& options = {});
GpsLog read_gps_csv(const std::string& path, const GpsReadOptions& options = {});
/// NavSatFix messages of a ROS 2 .db3 bag, stamped from their headers; a fix's `line` is its
/// message's row id. Status -1 (no fix) is dropped as "no fix".
GpsLog read_ros2_navsatfix(const std::string& path, const GpsReadOptions& options = {});
/// The NavSatFix messages of a ROS 1 .bag (as read_ros2_navsatfix, stamped from headers).
GpsLog read_ros1_navsatfix(const std::string& path, const GpsReadOptions& options = {});

/// The band of plausible heights in metres (ellipsoidal or above mean sea level): the lowest
/// land, the Dead Sea shore at -430 m, plus the geoid's deepest undulation (-106 m) with margin;
/// the top above any road (5.8 km) and any survey flight. A height outside it is a unit or
/// field mistake, and in the ENU frame it would move every position of the log.
constexpr double kMinHeightM = -1000.0;
constexpr double kMaxHeightM = 20000.0;

/// Why (lat, lon, height) is not a position a reader may accept: a non-finite value, |lat| > 90,
/// |lon| > 180 (GeographicLib then returns NaN) or a height outside [kMinHeightM, kMaxHeightM].
/// Empty when it is one. Every GPS reader checks each fix with it, at the fix's line.
std::string geodetic_problem(double lat_deg, double lon_deg, double height_m);

/// The rules every reader ends with: drops candidates below options.min_fix, then those whose
/// time does not increase, then converts the rest to ENU about the first accepted fix.
/// Counts land in log.dropped; log.rows_read is left to the reader.
void accept_fixes(const std::vector<GpsFix>& candidates, const GpsReadOptions& options,
                  GpsLog& log);

}  // namespace lidar_slam
