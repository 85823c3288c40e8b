#pragma once
// Internals shared by the .bin and PCD readers and writers; not part of the public interface.
#include <cmath>
#include <cstdint>
#include <string>

#include "lidar_slam/common/scan.h"

namespace lidar_slam::detail {

/// Appends p to scan.points unless it is not a return: non-finite coordinates or intensity
/// (counted in dropped_nonfinite) or exactly the origin (counted in dropped_origin; converters
/// write such points for missing returns). Inline: it runs once per point of every scan.
inline void add_return(Scan& scan, const Point& p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
      !std::isfinite(p.intensity)) {
    ++scan.dropped_nonfinite;
    return;
  }
  if (p.x == 0.F && p.y == 0.F && p.z == 0.F) {
    ++scan.dropped_origin;
    return;
  }
  scan.points.push_back(p);
}

/// 64 times the densest sweep of common LiDARs (128 beams x 2048 columns = 0.26 M points):
/// beyond this a file is corrupt or not a single scan, and no buffer may be sized from it.
constexpr std::uint64_t kMaxScanPoints = std::uint64_t{1} << 24;
constexpr std::uint64_t kMaxScanBytes = std::uint64_t{1} << 30;

/// An input error at `line` of path (-1: the whole file) when a scan would hold more than
/// kMaxScanPoints points or kMaxScanBytes bytes; what names where the figures come from.
void check_scan_size(const std::string& path, std::int64_t line, std::uint64_t points,
                     std::uint64_t bytes, const std::string& what);

/// Size in bytes of a regular file; an input error when it is missing or not a file.
std::uint64_t file_size_or_throw(const std::string& path);

/// The lower-case extension of path including the dot (".pcd"), or empty.
std::string lower_extension(const std::string& path);

/// PCL reports failures on stderr, but library code prints nothing and every PCL failure is
/// turned into an Error, so PCL's console is switched off (process-wide, once).
void silence_pcl();

}  // namespace lidar_slam::detail
