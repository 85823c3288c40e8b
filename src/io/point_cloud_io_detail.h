#pragma once
// Internals shared by the .bin and PCD readers and writers; not part of the public interface.
#include <cstdint>
#include <string>

#include "lidar_slam/common/scan.h"

namespace lidar_slam::detail {

/// Appends p to scan.points unless it is not a return: non-finite coordinates or intensity
/// (counted in dropped_nonfinite) or exactly the origin (counted in dropped_origin; converters
/// write such points for missing returns).
void add_return(Scan& scan, const Point& p);

/// Size in bytes of a regular file; an input error when it is missing or not a file.
std::uint64_t file_size_or_throw(const std::string& path);

/// The lower-case extension of path including the dot (".pcd"), or empty.
std::string lower_extension(const std::string& path);

/// PCL reports failures on stderr, but library code prints nothing and every PCL failure is
/// turned into an Error, so PCL's console is switched off (process-wide, once).
void silence_pcl();

}  // namespace lidar_slam::detail
