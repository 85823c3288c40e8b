#pragma once
// What the bag readers share: ROS 2's sqlite3 storage (ros2_bag.h) and MCAP (mcap_bag.h) both
// hold topics of serialised messages, stepped through one at a time and read again by id, so
// the message decoders (ros2_frames, navsatfix_reader, velodyne_bag_packets) serve both.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lidar_slam {

struct BagTopic {
  std::string name;
  std::string type;           ///< e.g. velodyne_msgs/msg/VelodyneScan
  std::string serialization;  ///< cdr
  std::int64_t id = 0;
  std::uint64_t messages = 0;
  std::int64_t first_ns = 0;  ///< bag time of the first message, ns since the epoch (0: none)
  std::int64_t last_ns = 0;   ///< bag time of the last message
};

struct BagMessage {
  std::int64_t id = 0;             ///< how errors and read_message name the message
  std::int64_t stamp_ns = 0;       ///< the bag's receive time, nanoseconds since the epoch
  std::vector<std::uint8_t> data;  ///< the serialised message
};

class BagReader {
 public:
  virtual ~BagReader() = default;
  virtual const std::string& path() const = 0;
  virtual const std::vector<BagTopic>& topics() const = 0;
  /// What the reader had to pass over to read the bag (a truncated end, say); empty when
  /// nothing was.
  virtual const std::string& note() const;
  /// The topic named `name`, or when `name` is empty the only topic of type `type`; an input
  /// Error listing the bag's topics otherwise.
  const BagTopic& find_topic(const std::string& name, const std::string& type) const;
  /// Starts stepping through the messages of `topic` in time order. With `prefix_bytes` > 0
  /// only that many first bytes of each message need be returned (an index pass).
  virtual void start(const BagTopic& topic, std::size_t prefix_bytes = 0) = 0;
  /// The next message of the started topic; false after the last.
  virtual bool next(BagMessage& message) = 0;
  /// The message `id` (one named by an earlier next()).
  virtual void read_message(std::int64_t id, BagMessage& message) = 0;
};

/// "/a (type, 4 messages), /b (...)": what a missing-topic error lists.
std::string list_topics(const std::vector<BagTopic>& topics);

/// The storage file of a bag and its kind ("sqlite3" or "mcap"): the file itself (MCAP by its
/// magic, else sqlite3), or the one file a bag folder's metadata.yaml lists.
struct BagFile {
  std::string path;
  std::string storage;
};
BagFile bag_file_of(const std::string& path);

/// The bag at `path` (a .db3 or .mcap file, or a bag folder): Ros2Db3 or McapBag.
std::unique_ptr<BagReader> open_bag(const std::string& path);

}  // namespace lidar_slam
