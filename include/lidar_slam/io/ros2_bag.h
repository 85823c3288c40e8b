#pragma once
// ROS 2 bags in the sqlite3 storage (rosbag2's .db3, Humble's default): the tables topics
// (id, name, type, serialization_format) and messages (id, topic_id, timestamp, data).
// Messages are stepped through one at a time; a bag is never loaded whole.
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
};

struct BagMessage {
  std::int64_t id = 0;             ///< the row id: how errors name the message
  std::int64_t stamp_ns = 0;       ///< the bag's receive time, nanoseconds since the epoch
  std::vector<std::uint8_t> data;  ///< the serialised message
};

class Ros2Db3 {
 public:
  /// A .db3 file, or a bag folder whose metadata.yaml lists one .db3 file.
  explicit Ros2Db3(const std::string& path);
  ~Ros2Db3();
  Ros2Db3(const Ros2Db3&) = delete;
  Ros2Db3& operator=(const Ros2Db3&) = delete;

  const std::string& path() const { return path_; }
  const std::vector<BagTopic>& topics() const { return topics_; }
  /// The topic named `name`, or when `name` is empty the only topic of type `type`; an input
  /// Error listing the bag's topics otherwise.
  const BagTopic& find_topic(const std::string& name, const std::string& type) const;

  /// Starts stepping through the messages of `topic` in time order. With `prefix_bytes` > 0
  /// only that many first bytes of each message are read (an index pass over the headers).
  void start(const BagTopic& topic, std::size_t prefix_bytes = 0);
  /// The next message of the started topic; false after the last.
  bool next(BagMessage& message);
  /// The message of row id `id` (one named by an earlier next()); an input Error if absent.
  void read_message(std::int64_t id, BagMessage& message);

 private:
  struct Db;
  std::unique_ptr<Db> db_;
  std::string path_;
  std::vector<BagTopic> topics_;
};

/// "/a (type, 4 messages), /b (...)": what a missing-topic error lists.
std::string list_topics(const std::vector<BagTopic>& topics);

}  // namespace lidar_slam
