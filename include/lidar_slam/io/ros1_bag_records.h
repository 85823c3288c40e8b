#pragma once
// The record structure of a ROS 1 bag (format 2.0, wiki.ros.org/Bags/Format/2.0), checked
// before the rosbag library reads it: the library's own errors name no offset ("wanted 4
// bytes, read 0 bytes"), so a truncated file or a broken record header is found here and
// named at its byte offset. Every record is header_len, header, data_len, data; a header is
// fields of (uint32 length, "name=value"), one of them op.
#include <cstdint>
#include <string>

namespace lidar_slam {

/// What the walk found, for `info` and the bag's own consistency checks.
struct Ros1BagLayout {
  std::uint64_t chunks = 0;       ///< chunk records (op 5)
  std::uint64_t connections = 0;  ///< connection records in the index section (op 7)
  std::uint64_t index_pos = 0;    ///< where the index section starts (the bag header's)
  std::string compression;        ///< "none", "bz2", "lz4" or a list of them ("bz2, lz4")
};

/// Walks every top-level record of the bag at `path` and the records inside each chunk
/// (decompressed: rosbag_storage trusts the index's offsets into a chunk and the lengths it
/// finds there); an input Error at the offset of the first record that is cut short,
/// malformed, of an unknown op or compression, or inconsistent with the bag header or the
/// index (an index_pos of 0 is a recording that was never closed: rosbag reindex).
Ros1BagLayout check_ros1_bag_records(const std::string& path);

}  // namespace lidar_slam
