#pragma once
// ROS 1 bags (format 2.0; chunks none, bz2, lz4) read through Debian's rosbag_storage
// library, after ros1_bag_records.h has checked the file's record structure. Only the
// index is held in memory: a message's chunk is read when the message is.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lidar_slam/io/bag_reader.h"
#include "lidar_slam/io/ros1_bag_records.h"

namespace lidar_slam {

constexpr const char* kRos1PointCloud2Type = "sensor_msgs/PointCloud2";
constexpr const char* kRos1NavSatFixType = "sensor_msgs/NavSatFix";

class Ros1Bag : public BagReader {
 public:
  /// An input Error naming the file (and the byte offset when the records are broken).
  explicit Ros1Bag(const std::string& path);
  ~Ros1Bag();
  Ros1Bag(const Ros1Bag&) = delete;
  Ros1Bag& operator=(const Ros1Bag&) = delete;

  const std::string& path() const override { return path_; }
  const Ros1BagLayout& layout() const { return layout_; }
  /// Topics with their ROS 1 types (sensor_msgs/PointCloud2), serialisation "ros1" and
  /// message counts.
  const std::vector<BagTopic>& topics() const override { return topics_; }

  /// Selects the messages of `topic` in receive-time order and returns how many there are.
  std::size_t select(const BagTopic& topic);
  /// The bag's receive time of selected message i, seconds since the epoch.
  double receive_time(std::size_t i) const;
  /// The serialised bytes of selected message i (its chunk is read and decompressed).
  void read(std::size_t i, std::vector<std::uint8_t>& data) const;

  /// BagReader's stepping, over select() and read(): a message's id is its index.
  void start(const BagTopic& topic, std::size_t prefix_bytes = 0) override;
  bool next(BagMessage& message) override;
  void read_message(std::int64_t id, BagMessage& message) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  Ros1BagLayout layout_;
  std::vector<BagTopic> topics_;
  std::size_t next_ = 0;  // the message next() returns
};

}  // namespace lidar_slam
