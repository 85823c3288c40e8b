#pragma once
// What a PCD header promises, checked against the file before any data is allocated:
// PCL's reader sizes its buffer from POINTS alone, so a corrupt or hostile header would
// otherwise end in an allocation failure instead of a message naming the file.
#include <cstdint>
#include <string>
#include <vector>

#include <pcl/PCLPointCloud2.h>
#include <pcl/PCLPointField.h>

namespace lidar_slam::detail {

struct PcdLayout {
  std::uint64_t points = 0;                ///< POINTS (or WIDTH x HEIGHT)
  std::vector<pcl::PCLPointField> fields;  ///< FIELDS with PCL datatypes and packed offsets
  std::uint64_t point_step = 0;            ///< bytes per point: sum of SIZE x COUNT
  std::uint64_t values = 0;                ///< numbers per point: sum of COUNT
  std::string data;                        ///< ascii | binary | binary_compressed
  std::uint64_t data_offset = 0;           ///< first byte after the DATA line
  std::uint64_t file_size = 0;
  std::int64_t data_line = 0;  ///< 1-based line number of the DATA line
  /// 1-based lines of FIELDS, TYPE and of the point count (POINTS, else WIDTH), for messages.
  std::int64_t fields_line = 0, types_line = 0, points_line = 0;
};

/// Parses the text header of path and checks that the promised data fits in the file.
/// Throws an input Error naming the file and line (header) or byte offset (data).
PcdLayout check_pcd_layout(const std::string& path);

/// A blob with layout's fields for layout.points packed points, its data zero-filled.
pcl::PCLPointCloud2 packed_blob(const PcdLayout& layout);

}  // namespace lidar_slam::detail
