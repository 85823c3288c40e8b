// rosbag_storage does the container (chunks, bz2 and lz4, the index); its exceptions become
// input Errors naming the file, and a message's bytes are copied out unparsed so that the
// decoders of ros_messages.h read them (one home for PointCloud2 and NavSatFix).
#include "lidar_slam/io/ros1_bag.h"

#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <exception>
#include <map>

#include "lidar_slam/common/error.h"

namespace lidar_slam {

struct Ros1Bag::Impl {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  std::vector<rosbag::MessageInstance> selected;
};

namespace {

double seconds(const ros::Time& t) {
  return static_cast<double>(t.sec) + static_cast<double>(t.nsec) / 1e9;
}

// Runs a library call, turning what it throws into an input Error about `path`.
template <class F>
auto library_call(const std::string& path, const std::string& doing, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw_input_error(path, -1, doing + ": " + e.what() + " (rosbag_storage)");
  }
}

}  // namespace

Ros1Bag::Ros1Bag(const std::string& path) : path_(path) {
  layout_ = check_ros1_bag_records(path);
  // After the walk: constructing a rosbag::Bag makes pluginlib search the file system for
  // encryptor plugins (8,800 stat calls), which a broken file need not cost.
  impl_ = std::make_unique<Impl>();
  library_call(path, "opening the bag", [&] {
    impl_->bag.open(path, rosbag::bagmode::Read);
    rosbag::View all(impl_->bag);
    std::map<std::string, BagTopic> by_name;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      BagTopic& t = by_name[c->topic];
      t.name = c->topic;
      t.type = c->datatype;
      t.serialization = "ros1";
    }
    // One count per topic, however many connections (recorder restarts) carry it.
    for (auto& [name, t] : by_name) {
      rosbag::View of_topic(impl_->bag, rosbag::TopicQuery(name));
      t.messages = of_topic.size();
      if (t.messages > 0) {
        t.first_ns = static_cast<std::int64_t>(of_topic.getBeginTime().toNSec());
        t.last_ns = static_cast<std::int64_t>(of_topic.getEndTime().toNSec());
      }
      topics_.push_back(t);
    }
    return 0;
  });
}

Ros1Bag::~Ros1Bag() = default;

std::size_t Ros1Bag::select(const BagTopic& topic) {
  return library_call(path_, "indexing " + topic.name, [&] {
    impl_->view = std::make_unique<rosbag::View>(impl_->bag, rosbag::TopicQuery(topic.name));
    impl_->selected.clear();
    for (const rosbag::MessageInstance& m : *impl_->view) impl_->selected.push_back(m);
    return impl_->selected.size();
  });
}

double Ros1Bag::receive_time(std::size_t i) const {
  return seconds(impl_->selected.at(i).getTime());
}

void Ros1Bag::read(std::size_t i, std::vector<std::uint8_t>& data) const {
  const rosbag::MessageInstance& m = impl_->selected.at(i);
  library_call(path_, "reading message " + std::to_string(i) + " of " + m.getTopic(), [&] {
    data.resize(m.size());
    ros::serialization::OStream stream(data.data(), static_cast<std::uint32_t>(data.size()));
    m.write(stream);
    return 0;
  });
}

void Ros1Bag::start(const BagTopic& topic, std::size_t) {
  select(topic);
  next_ = 0;
}

bool Ros1Bag::next(BagMessage& message) {
  if (next_ >= impl_->selected.size()) return false;
  read_message(static_cast<std::int64_t>(next_++), message);
  return true;
}

void Ros1Bag::read_message(std::int64_t id, BagMessage& message) {
  const auto i = static_cast<std::size_t>(id);
  const ros::Time& t = impl_->selected.at(i).getTime();
  message.id = id;
  message.stamp_ns = static_cast<std::int64_t>(t.sec) * 1000000000 + t.nsec;
  read(i, message.data);
}

}  // namespace lidar_slam
