// GPS from the sensor_msgs/msg/NavSatFix messages of a ROS 2 bag (.db3 or .mcap).
#include <cstdio>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/bag_reader.h"
#include "lidar_slam/io/cdr_reader.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/ros_messages.h"

namespace lidar_slam {

GpsLog read_ros2_navsatfix(const std::string& path, const GpsReadOptions& options) {
  const std::unique_ptr<BagReader> reader = open_bag(path);
  BagReader& bag = *reader;
  const BagTopic& topic = bag.find_topic(options.topic, kNavSatFixType);
  if (topic.type != kNavSatFixType) {
    throw_input_error(bag.path(), -1,
                      "topic " + topic.name + " is " + topic.type + ", not " + kNavSatFixType +
                          "; the bag holds: " + list_topics(bag.topics()));
  }
  GpsLog log;
  log.path = bag.path();
  log.format = "navsatfix";
  std::vector<GpsFix> candidates;
  bag.start(topic);
  BagMessage m;
  std::size_t unknown_sigma = 0;
  while (bag.next(m)) {
    ++log.rows_read;
    CdrReader cdr(m.data.data(), m.data.size(), bag.path(), "message " + std::to_string(m.id));
    const double stamp = read_ros_header(cdr);
    GpsFix fix = decode_nav_sat_fix(cdr);
    fix.stamp = stamp;
    fix.line = static_cast<std::size_t>(m.id);
    if (fix.fix == FixQuality::kNone) {  // drivers send NaN positions with NO_FIX
      ++log.dropped[drop_reason::kNoFix];
      continue;
    }
    const std::string problem = geodetic_problem(fix.lat_deg, fix.lon_deg, fix.alt_m);
    if (!problem.empty()) cdr.fail(problem);
    unknown_sigma += fix.accuracy_m < 0 ? 1 : 0;
    candidates.push_back(fix);
  }
  accept_fixes(candidates, options, log);
  log.notes.push_back("NavSatFix messages of " + topic.name + ", stamped from their headers");
  if (!bag.note().empty()) log.notes.push_back(bag.note());
  if (unknown_sigma > 0) {
    log.notes.push_back(std::to_string(unknown_sigma) +
                        " fixes with covariance type unknown: accuracy unknown");
  }
  return log;
}

}  // namespace lidar_slam
