#include "lidar_slam/io/gps_log.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <filesystem>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/ros1_frames.h"
#include "lidar_slam/io/rtklib_pos.h"
#include "lidar_slam/io/velodyne_gps.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

int fix_rank(FixQuality q) {
  switch (q) {
    case FixQuality::kNone:
      return 0;
    case FixQuality::kSingle:
      return 1;
    case FixQuality::kDgps:
      return 2;
    case FixQuality::kRtkFloat:
      return 3;
    case FixQuality::kRtkFixed:
      return 4;
  }
  return 0;
}

FixQuality parse_fix_name(const std::string& name) {
  if (name == "none") return FixQuality::kNone;
  if (name == "single") return FixQuality::kSingle;
  if (name == "dgps") return FixQuality::kDgps;
  if (name == "float") return FixQuality::kRtkFloat;
  if (name == "fixed") return FixQuality::kRtkFixed;
  throw Error(ErrorKind::kInput,
              "fix quality '" + name + "' is not one of none, single, dgps, float, fixed");
}

const char* fix_name(FixQuality q) {
  switch (q) {
    case FixQuality::kNone:
      return "none";
    case FixQuality::kSingle:
      return "single";
    case FixQuality::kDgps:
      return "dgps";
    case FixQuality::kRtkFloat:
      return "float";
    case FixQuality::kRtkFixed:
      return "fixed";
  }
  return "none";
}

FixQuality fix_from_nmea_quality(int quality) {
  switch (quality) {
    case 1:
      return FixQuality::kSingle;
    case 2:
      return FixQuality::kDgps;
    case 3:
      return FixQuality::kSingle;  // PPS: a military single-receiver fix
    case 4:
      return FixQuality::kRtkFixed;
    case 5:
      return FixQuality::kRtkFloat;
    default:
      return FixQuality::kNone;  // 0 invalid, 6 dead reckoning, 7 manual, 8 simulated
  }
}

FixQuality fix_from_oxts_posmode(int posmode) {
  // OXTS (NCOM) position modes are not NMEA quality codes: 0 none, 1 search, 2 Doppler,
  // 3 SPS, 4 differential, 5 RTK float, 6 RTK integer (= NMEA 4, fixed).
  switch (posmode) {
    case 0:
    case 1:
    case 2:
      return FixQuality::kNone;  // no GPS position; the INS is dead-reckoning
    case 3:
      return FixQuality::kSingle;
    case 4:
      return FixQuality::kDgps;
    case 5:
      return FixQuality::kRtkFloat;
    case 6:
      return FixQuality::kRtkFixed;
    default:
      // -1 is what KITTI's logger wrote when no status packet arrived for the record, and
      // higher codes (SBAS, OmniSTAR, post-processed variants) are not documented with the
      // data. The INS position is still valid, so such a record counts as a plain fix, never
      // as better than one.
      return FixQuality::kSingle;
  }
}

std::string geodetic_problem(double lat_deg, double lon_deg, double height_m) {
  if (!std::isfinite(lat_deg) || std::fabs(lat_deg) > 90.0) {
    return "latitude " + csv_text::format("%.10g", lat_deg) + " deg is outside -90..90";
  }
  if (!std::isfinite(lon_deg) || std::fabs(lon_deg) > 180.0) {
    return "longitude " + csv_text::format("%.10g", lon_deg) + " deg is outside -180..180";
  }
  if (!std::isfinite(height_m) || height_m < kMinHeightM || height_m > kMaxHeightM) {
    return "height " + csv_text::format("%.10g", height_m) + " m is outside " +
           csv_text::format("%g..%g", kMinHeightM, kMaxHeightM) + " m";
  }
  return {};
}

void accept_fixes(const std::vector<GpsFix>& candidates, const GpsReadOptions& options,
                  GpsLog& log) {
  const int min_rank = fix_rank(options.min_fix);
  GeographicLib::LocalCartesian enu_frame;
  for (const GpsFix& candidate : candidates) {
    // Each reader checks its fixes where it parses them; this catches one that does not.
    const std::string problem =
        geodetic_problem(candidate.lat_deg, candidate.lon_deg, candidate.alt_m);
    if (!problem.empty()) {
      throw_input_error(log.path, static_cast<std::int64_t>(candidate.line), problem);
    }
    if (fix_rank(candidate.fix) < min_rank) {
      ++log.dropped[drop_reason::kBelowMinFix];
      continue;
    }
    // The reference is interpolated by time, which needs strictly increasing stamps. A repeated
    // stamp is the same epoch sent twice (or by two talkers) and a step back is a replayed or
    // out-of-order record; keeping the first keeps the order the receiver produced, whereas
    // sorting would make up a path the vehicle never drove.
    if (!log.fixes.empty() && candidate.stamp <= log.fixes.back().stamp) {
      ++log.dropped[candidate.stamp == log.fixes.back().stamp ? drop_reason::kDuplicateTime
                                                              : drop_reason::kTimeBackwards];
      continue;
    }
    GpsFix fix = candidate;
    if (log.fixes.empty()) {
      log.origin_lat = fix.lat_deg;
      log.origin_lon = fix.lon_deg;
      log.origin_alt = fix.alt_m;
      enu_frame.Reset(fix.lat_deg, fix.lon_deg, fix.alt_m);
    }
    enu_frame.Forward(fix.lat_deg, fix.lon_deg, fix.alt_m, fix.enu.x(), fix.enu.y(), fix.enu.z());
    // The readers reject every position geodetic_problem names, so a NaN here is a bug.
    if (!fix.enu.allFinite()) {
      throw Error(ErrorKind::kInternal,
                  "GPS fix of line " + std::to_string(fix.line) + " has a non-finite ENU position",
                  {log.path});
    }
    log.fixes.push_back(fix);
  }
}

namespace {

bool looks_like_oxts_folder(const std::filesystem::path& dir) {
  std::error_code ec;  // an unreadable folder is not an OXTS folder, not an internal error
  return std::filesystem::is_directory(dir / "data", ec) &&
         std::filesystem::is_regular_file(dir / "timestamps.txt", ec);
}

// CSV lines never start with '$', so one sentence among the first lines makes the file NMEA;
// looking past the first line tolerates a receiver's start-up banner.
bool starts_like_nmea(const std::string& path) {
  constexpr int kLinesLookedAt = 20;
  int looked_at = 0;
  for (const auto& line : csv_text::read_text_lines(path)) {
    std::string_view text = csv_text::trim(line.text);
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
    if (text.empty()) continue;
    if (text.front() == '$') return true;
    if (++looked_at == kLinesLookedAt) break;
  }
  return false;
}

}  // namespace

GpsLog read_gps_log(const std::string& path, const GpsReadOptions& options) {
  std::error_code ec;
  const std::filesystem::path p(path);
  if (!std::filesystem::exists(p, ec)) throw_input_error(path, -1, "no such file or folder");
  if (std::filesystem::is_directory(p, ec)) {
    if (looks_like_oxts_folder(p) || looks_like_oxts_folder(p / "oxts")) {
      return read_oxts(path, options);
    }
    if (std::filesystem::is_regular_file(p / "metadata.yaml", ec)) {
      return read_ros2_navsatfix(path, options);
    }
    throw_input_error(path, -1,
                      "folder is not a KITTI OXTS folder (no data/ + timestamps.txt, no oxts/) "
                      "nor a ROS 2 bag (no metadata.yaml)");
  }
  const std::string ext = detail::lower_extension(path);
  if (ext == ".pcap" || ext == ".pcapng") return read_velodyne_pcap_gps(path, options);
  if (ext == ".pos") return read_rtklib_pos(path, options);
  if (ext == ".db3") return read_ros2_navsatfix(path, options);
  if (ext == ".mcap") return read_ros2_navsatfix(path, options);  // ROS 2's MCAP storage
  if (ext == ".bag" || starts_like_ros1_bag(path)) return read_ros1_navsatfix(path, options);
  return starts_like_nmea(path) ? read_nmea(path, options) : read_gps_csv(path, options);
}

}  // namespace lidar_slam
