// Frames of a ROS 2 bag (.db3 or .mcap). PointCloud2 topics are indexed by their headers alone (the
// first 12 bytes of each message), and a frame's message is read when the frame is.
#include "lidar_slam/io/ros2_frames.h"

#include <mutex>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/bag_reader.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/ros_messages.h"
#include "lidar_slam/io/velodyne_sweeps.h"

namespace lidar_slam {
namespace {

constexpr const char* kScanType = "velodyne_msgs/msg/VelodyneScan";
constexpr std::size_t kHeaderStampBytes = 12;  // encapsulation, stamp.sec, stamp.nanosec

class CloudFrames : public RecordingFrames {
 public:
  CloudFrames(std::unique_ptr<BagReader> bag, BagTopic topic, FrameStamp stamp)
      : bag_(std::move(bag)), topic_(std::move(topic)) {
    index(stamp);
  }

  std::size_t size() const override { return ids_.size(); }
  const std::vector<double>& stamps() const override { return stamps_; }
  const std::string& time_source() const override { return time_source_; }
  std::string frame_name(std::size_t i) const override {
    return bag_->path() + " (" + topic_.name + " message " + std::to_string(ids_[i]) + ")";
  }

  std::string note() const override { return bag_->note(); }

  void read(std::size_t i, Scan& scan) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    bag_->read_message(ids_[i], message_);
    std::vector<Point> points = std::move(scan.points);
    scan = Scan{};
    scan.points = std::move(points);
    scan.path = frame_name(i);
    CdrReader cdr(message_.data.data(), message_.data.size(), bag_->path(),
                  "message " + std::to_string(ids_[i]));
    read_ros_header(cdr);
    decode_point_cloud2(cdr, scan);
  }

 private:
  void index(FrameStamp from) {
    bag_->start(topic_, kHeaderStampBytes);
    BagMessage m;
    while (bag_->next(m)) {
      CdrReader cdr(m.data.data(), m.data.size(), bag_->path(), "message " + std::to_string(m.id));
      const std::int32_t sec = cdr.i32();
      const std::uint32_t nanosec = cdr.u32();
      if (nanosec >= 1000000000U) cdr.fail("header stamp nanosec " + std::to_string(nanosec));
      const double stamp = from == FrameStamp::kHeader
                               ? ros_time_seconds(sec, nanosec)
                               : static_cast<double>(m.stamp_ns / 1000000000) +
                                     static_cast<double>(m.stamp_ns % 1000000000) / 1e9;
      if (!stamps_.empty() && !(stamp > stamps_.back())) {
        throw_input_error(
            bag_->path(), -1,
            "message " + std::to_string(m.id) + " of " + topic_.name +
                (from == FrameStamp::kHeader ? ": header stamp " : ": receive time ") +
                std::to_string(stamp) + " is not after the previous message's " +
                std::to_string(stamps_.back()) + " (frame times must increase)");
      }
      ids_.push_back(m.id);
      stamps_.push_back(stamp);
    }
    if (ids_.empty())
      throw_input_error(bag_->path(), -1, "topic " + topic_.name + " has no messages");
    time_source_ = std::string(from == FrameStamp::kHeader ? "PointCloud2 header stamps of "
                                                           : "bag receive times of ") +
                   topic_.name + " (" + std::to_string(ids_.size()) + " messages, --stamp " +
                   (from == FrameStamp::kHeader ? "header" : "bag") + ")";
    if (!bag_->note().empty()) time_source_ += "; " + bag_->note();
  }

  std::unique_ptr<BagReader> bag_;
  BagTopic topic_;
  std::vector<std::int64_t> ids_;
  std::vector<double> stamps_;
  std::string time_source_;
  mutable std::mutex mutex_;
  mutable BagMessage message_;
};

// The topic an empty --topic means: the only PointCloud2 one, else the only VelodyneScan one.
const BagTopic& default_topic(const BagReader& bag) {
  std::size_t clouds = 0, scans = 0;
  for (const BagTopic& t : bag.topics()) {
    clouds += t.type == kPointCloud2Type ? 1 : 0;
    scans += t.type == kScanType ? 1 : 0;
  }
  if (clouds == 1) return bag.find_topic("", kPointCloud2Type);
  if (clouds == 0 && scans == 1) return bag.find_topic("", kScanType);
  throw_input_error(
      bag.path(), -1,
      std::string(clouds > 1 ? "several PointCloud2 topics" : "no single frame topic") +
          " (PointCloud2 or VelodyneScan): pick one with --topic; the bag holds: " +
          list_topics(bag.topics()));
}

}  // namespace

std::unique_ptr<RecordingFrames> open_ros2_frames(const std::string& path, const std::string& topic,
                                                  FrameStamp stamp) {
  std::unique_ptr<BagReader> bag = open_bag(path);
  const BagTopic chosen = topic.empty() ? default_topic(*bag) : bag->find_topic(topic, "");
  if (chosen.serialization != "cdr") {
    throw_input_error(
        bag->path(), -1,
        "topic " + chosen.name + " is serialised as '" + chosen.serialization + "', not cdr");
  }
  if (chosen.type == kPointCloud2Type) {
    return std::make_unique<CloudFrames>(std::move(bag), chosen, stamp);
  }
  if (chosen.type == kScanType) {
    if (stamp == FrameStamp::kBag) {
      throw_usage_error("--stamp bag is for PointCloud2 topics: " + chosen.name +
                        "'s sweeps are timed by their packets");
    }
    return std::make_unique<VelodyneSweeps>(open_ros2_velodyne_packets(path, chosen.name));
  }
  throw_input_error(bag->path(), -1,
                    "topic " + chosen.name + " is " + chosen.type + ", not " + kPointCloud2Type +
                        " or " + kScanType + "; the bag holds: " + list_topics(bag->topics()));
}

}  // namespace lidar_slam
