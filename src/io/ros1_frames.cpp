// Frames of a ROS 1 .bag. The index pass reads each message's header for its stamp (ROS 1
// messages hold no offset table, and rosbag_storage reads a message whole), then a frame's
// message is read again when the frame is.
#include "lidar_slam/io/ros1_frames.h"

#include <fstream>
#include <mutex>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/ros1_bag.h"
#include "lidar_slam/io/ros_messages.h"

namespace lidar_slam {
namespace {

class Ros1CloudFrames : public RecordingFrames {
 public:
  Ros1CloudFrames(std::unique_ptr<Ros1Bag> bag, BagTopic topic, FrameStamp stamp)
      : bag_(std::move(bag)), topic_(std::move(topic)) {
    index(stamp);
  }

  std::size_t size() const override { return stamps_.size(); }
  const std::vector<double>& stamps() const override { return stamps_; }
  const std::string& time_source() const override { return time_source_; }
  std::string frame_name(std::size_t i) const override {
    return bag_->path() + " (" + topic_.name + " message " + std::to_string(i) + ")";
  }

  void read(std::size_t i, Scan& scan) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Point> points = std::move(scan.points);
    scan = Scan{};
    scan.points = std::move(points);
    scan.path = frame_name(i);
    CdrReader cdr = message(i);
    read_ros_header(cdr);
    decode_point_cloud2(cdr, scan);
  }

 private:
  // Message i, read into data_ (the caller holds mutex_ or is the constructor).
  CdrReader message(std::size_t i) const {
    bag_->read(i, data_);
    return CdrReader::ros1(data_.data(), data_.size(), bag_->path(),
                           "message " + std::to_string(i) + " of " + topic_.name);
  }

  void index(FrameStamp stamp) {
    const std::size_t n = bag_->select(topic_);
    if (n == 0) throw_input_error(bag_->path(), -1, "topic " + topic_.name + " has no messages");
    for (std::size_t i = 0; i < n; ++i) {
      double t = bag_->receive_time(i);
      if (stamp == FrameStamp::kHeader) {
        CdrReader cdr = message(i);
        t = read_ros_header(cdr);
      }
      if (!stamps_.empty() && !(t > stamps_.back())) {
        throw_input_error(bag_->path(), -1,
                          "message " + std::to_string(i) + " of " + topic_.name + ": " +
                              (stamp == FrameStamp::kHeader ? "header stamp " : "receive time ") +
                              std::to_string(t) + " is not after the previous message's " +
                              std::to_string(stamps_.back()) + " (frame times must increase)");
      }
      stamps_.push_back(t);
    }
    time_source_ = std::string(stamp == FrameStamp::kHeader ? "PointCloud2 header stamps of "
                                                            : "bag receive times of ") +
                   topic_.name + " (" + std::to_string(n) + " messages, --stamp " +
                   (stamp == FrameStamp::kHeader ? "header" : "bag") + ")";
  }

  std::unique_ptr<Ros1Bag> bag_;
  BagTopic topic_;
  std::vector<double> stamps_;
  std::string time_source_;
  mutable std::mutex mutex_;
  mutable std::vector<std::uint8_t> data_;
};

}  // namespace

std::unique_ptr<RecordingFrames> open_ros1_frames(const std::string& path,
                                                  const RecordingOptions& options) {
  auto bag = std::make_unique<Ros1Bag>(path);
  const BagTopic topic = bag->find_topic(options.topic, kRos1PointCloud2Type);
  if (topic.type != kRos1PointCloud2Type) {
    throw_input_error(bag->path(), -1,
                      "topic " + topic.name + " is " + topic.type + ", not " +
                          kRos1PointCloud2Type + "; the bag holds: " + list_topics(bag->topics()));
  }
  return std::make_unique<Ros1CloudFrames>(std::move(bag), topic, options.stamp);
}

bool starts_like_ros1_bag(const std::string& path) {
  static constexpr char kLine[] = "#ROSBAG V2.0";
  char head[sizeof(kLine) - 1] = {};
  std::ifstream in(path, std::ios::binary);
  in.read(head, sizeof head);
  return in && std::string(head, sizeof head) == kLine;
}

}  // namespace lidar_slam
