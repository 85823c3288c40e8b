#pragma once
// Single-scan readers and writers. Readers drop NaN/Inf points and points at the origin
// (counted in Scan), and throw an input Error naming the file and byte offset on bad data.
#include <cstdint>
#include <string>
#include <vector>

#include "lidar_slam/common/scan.h"

namespace lidar_slam {

/// KITTI .bin: float32 x y z reflectance per point, little endian. The size must be a
/// multiple of 16 bytes.
Scan read_kitti_bin(const std::string& path);
/// The same into `scan` (replacing all of it), reusing the storage of its points.
void read_kitti_bin(const std::string& path, Scan& scan);
/// PCD v0.5-0.7: ascii, binary, binary_compressed; fields x y z (float), optional intensity
/// (any type), ring (any integer type), time or t (float or double, seconds in the sweep).
/// The header is checked against the file size first (a header promising more points than
/// the file holds is an error at the byte where the data ends; absurd counts never reach an
/// allocation); binary data is then read in one piece, ascii by read_pcd's own row parser
/// (every row must hold the header's values, and the file exactly POINTS rows; errors name
/// the line), binary_compressed by PCL.
/// Trailing bytes after the declared data are tolerated (the KITTI drive in shared/data has
/// them).
Scan read_pcd(const std::string& path);
/// Dispatches on the extension (.bin or .pcd).
Scan read_scan(const std::string& path);
/// The same into `scan` (replacing all of it); a .bin reuses the storage of its points.
void read_scan(const std::string& path, Scan& scan);

void write_kitti_bin(const std::string& path, const std::vector<Point>& points);
/// Binary PCD with fields x y z intensity (float32), ring (int16, -1 = none), time (float32,
/// NaN = none), so reading the file back returns every return (finite, not at the origin)
/// unchanged.
void write_pcd(const std::string& path, const std::vector<Point>& points);

}  // namespace lidar_slam
