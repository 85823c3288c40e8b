#pragma once
// ROS 2 bags in the sqlite3 storage (rosbag2's .db3, Humble's default): the tables topics
// (id, name, type, serialization_format) and messages (id, topic_id, timestamp, data).
// Messages are stepped through one at a time; a bag is never loaded whole.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lidar_slam/io/bag_reader.h"

namespace lidar_slam {

class Ros2Db3 : public BagReader {
 public:
  /// A .db3 file, or a bag folder whose metadata.yaml lists one .db3 file.
  explicit Ros2Db3(const std::string& path);
  ~Ros2Db3() override;
  Ros2Db3(const Ros2Db3&) = delete;
  Ros2Db3& operator=(const Ros2Db3&) = delete;

  const std::string& path() const override { return path_; }
  const std::vector<BagTopic>& topics() const override { return topics_; }

  /// Starts stepping through the messages of `topic` in time order. With `prefix_bytes` > 0
  /// only that many first bytes of each message are read (an index pass over the headers).
  void start(const BagTopic& topic, std::size_t prefix_bytes = 0) override;
  /// The next message of the started topic; false after the last.
  bool next(BagMessage& message) override;
  /// The message of row id `id` (one named by an earlier next()); an input Error if absent.
  void read_message(std::int64_t id, BagMessage& message) override;

 private:
  struct Db;
  std::unique_ptr<Db> db_;
  std::string path_;
  std::vector<BagTopic> topics_;
};

}  // namespace lidar_slam
