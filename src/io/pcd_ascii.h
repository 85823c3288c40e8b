#pragma once
// The ASCII body of a PCD, parsed here rather than by PCL: PCL's ASCII reader trusts the
// header's POINTS and the row lengths, and a 121-byte file with POINTS 0 made it read memory
// the input never set (issue 26). Parsing it here gives every error its line.
#include <cstdint>
#include <string>
#include <vector>

#include <pcl/PCLPointCloud2.h>

#include "pcd_layout.h"

namespace lidar_slam::detail {

/// A PCD body as packed points, and for ASCII bodies the line each point came from.
struct PcdBody {
  pcl::PCLPointCloud2 blob;         ///< layout.fields packed in header order, one row
  std::vector<std::int64_t> lines;  ///< 1-based line of point i (ASCII only, else empty)
};

/// Reads the ASCII data of path that layout (from check_pcd_layout) describes. Every non-blank
/// line after DATA is one point holding exactly layout.values numbers, each of which must fit
/// its field's TYPE and SIZE ("nan" and "inf" are accepted for F fields); the file must hold
/// exactly layout.points such lines. Anything else is an input Error at its line.
PcdBody read_ascii_body(const std::string& path, const PcdLayout& layout);

}  // namespace lidar_slam::detail
