// Velodyne packets inside a ROS 2 bag: velodyne_msgs/msg/VelodyneScan is a std_msgs/Header
// (stamp: int32 sec, uint32 nanosec; frame_id: string) and a sequence of VelodynePacket
// (stamp: builtin_interfaces/Time; data: uint8[1206]).
#include <optional>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/bag_reader.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/velodyne_sweeps.h"

namespace lidar_slam {
namespace {

constexpr const char* kScanType = "velodyne_msgs/msg/VelodyneScan";
constexpr std::size_t kPacketCdrBytes = 8 + kVelodyneDataBytes;

class BagPackets : public VelodynePacketStream {
 public:
  BagPackets(const std::string& path, const std::string& topic)
      : bag_(open_bag(path)), topic_(bag_->find_topic(topic, kScanType)) {
    if (topic_.type != kScanType) {
      throw_input_error(bag_->path(), -1,
                        "topic " + topic_.name + " is " + topic_.type + ", not " + kScanType);
    }
    rewind();
  }

  bool next(VelodyneDatagram& d) override {
    while (left_ == 0) {
      if (!bag_->next(message_)) return false;
      start_message();
    }
    --left_;
    ++packet_;
    reader_->align4();
    const std::int32_t sec = reader_->i32();
    const std::uint32_t nsec = reader_->u32();
    d.payload = reader_->bytes(kVelodyneDataBytes);
    d.size = kVelodyneDataBytes;
    d.host_time = sec + nsec * 1e-9;
    d.offset = -1;
    d.where = "message " + std::to_string(message_.id) + ", packet " + std::to_string(packet_);
    return true;
  }

  void rewind() override {
    bag_->start(topic_);
    left_ = 0;
    reader_.reset();
  }

  const std::string& path() const override { return bag_->path(); }
  std::string skipped_summary() const override { return "topic " + topic_.name; }

 private:
  void start_message() {
    reader_.emplace(message_.data.data(), message_.data.size(), bag_->path(),
                    "message " + std::to_string(message_.id));
    reader_->i32();     // header.stamp.sec
    reader_->u32();     // header.stamp.nanosec
    reader_->string();  // header.frame_id
    left_ = reader_->sequence_count(kPacketCdrBytes);
    packet_ = 0;
  }

  std::unique_ptr<BagReader> bag_;
  BagTopic topic_;
  BagMessage message_;
  std::optional<CdrReader> reader_;
  std::uint32_t left_ = 0;
  std::uint32_t packet_ = 0;
};

}  // namespace

std::unique_ptr<VelodynePacketStream> open_ros2_velodyne_packets(const std::string& path,
                                                                 const std::string& topic) {
  return std::make_unique<BagPackets>(path, topic);
}

}  // namespace lidar_slam
