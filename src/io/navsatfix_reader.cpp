// GPS from the sensor_msgs NavSatFix messages of a ROS 2 bag (.db3 or .mcap) or a ROS 1 .bag:
// one decoder (ros_messages.h) over either serialisation.
#include <cstdio>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/bag_reader.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/ros1_bag.h"
#include "lidar_slam/io/ros_messages.h"

namespace lidar_slam {
namespace {

struct FixCollector {
  GpsLog log;
  std::vector<GpsFix> candidates;
  std::size_t unknown_sigma = 0;

  // One message; `number` is how errors and the log's line field name it.
  void add(CdrReader& cdr, std::size_t number) {
    ++log.rows_read;
    const double stamp = read_ros_header(cdr);
    GpsFix fix = decode_nav_sat_fix(cdr);
    fix.stamp = stamp;
    fix.line = number;
    if (fix.fix == FixQuality::kNone) {  // drivers send NaN positions with NO_FIX
      ++log.dropped[drop_reason::kNoFix];
      return;
    }
    const std::string problem = geodetic_problem(fix.lat_deg, fix.lon_deg, fix.alt_m);
    if (!problem.empty()) cdr.fail(problem);
    unknown_sigma += fix.accuracy_m < 0 ? 1 : 0;
    candidates.push_back(fix);
  }

  GpsLog finish(const BagReader& bag, const BagTopic& topic, const GpsReadOptions& options) {
    log.path = bag.path();
    log.format = "navsatfix";
    accept_fixes(candidates, options, log);
    log.notes.push_back("NavSatFix messages of " + topic.name + ", stamped from their headers");
    if (!bag.note().empty()) log.notes.push_back(bag.note());
    if (unknown_sigma > 0) {
      log.notes.push_back(std::to_string(unknown_sigma) +
                          " fixes with covariance type unknown: accuracy unknown");
    }
    return std::move(log);
  }
};

// The NavSatFix topic --gps-topic names (or the only one of `type`) of either bag kind.
const BagTopic& fix_topic(const BagReader& bag, const std::string& name, const std::string& type) {
  const BagTopic& topic = bag.find_topic(name, type);
  if (topic.type == type) return topic;
  throw_input_error(bag.path(), -1,
                    "topic " + topic.name + " is " + topic.type + ", not " + type +
                        "; the bag holds: " + list_topics(bag.topics()));
}

}  // namespace

GpsLog read_ros2_navsatfix(const std::string& path, const GpsReadOptions& options) {
  const std::unique_ptr<BagReader> reader = open_bag(path);
  BagReader& bag = *reader;
  const BagTopic& topic = fix_topic(bag, options.topic, kNavSatFixType);
  FixCollector collector;
  bag.start(topic);
  BagMessage m;
  while (bag.next(m)) {
    CdrReader cdr(m.data.data(), m.data.size(), bag.path(), "message " + std::to_string(m.id));
    collector.add(cdr, static_cast<std::size_t>(m.id));
  }
  return collector.finish(bag, topic, options);
}

GpsLog read_ros1_navsatfix(const std::string& path, const GpsReadOptions& options) {
  Ros1Bag bag(path);
  const BagTopic topic = fix_topic(bag, options.topic, kRos1NavSatFixType);
  FixCollector collector;
  const std::size_t n = bag.select(topic);
  std::vector<std::uint8_t> data;
  for (std::size_t i = 0; i < n; ++i) {
    bag.read(i, data);
    CdrReader cdr = CdrReader::ros1(data.data(), data.size(), bag.path(),
                                    "message " + std::to_string(i) + " of " + topic.name);
    collector.add(cdr, i);
  }
  return collector.finish(bag, topic, options);
}

}  // namespace lidar_slam
