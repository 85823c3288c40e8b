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
/// PCD v0.5-0.7 through PCL: ascii, binary, binary_compressed; fields x y z, optional
/// intensity, ring, time/t. Trailing bytes after the declared data are tolerated (the KITTI
/// drive in shared/data has them); a file shorter than its header promises is an error.
Scan read_pcd(const std::string& path);
/// Dispatches on the extension (.bin or .pcd).
Scan read_scan(const std::string& path);

void write_kitti_bin(const std::string& path, const std::vector<Point>& points);
/// Binary PCD with fields x y z intensity ring time.
void write_pcd(const std::string& path, const std::vector<Point>& points);

}  // namespace lidar_slam
