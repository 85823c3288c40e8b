#include "lidar_slam/io/recording_info.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/ros1_bag.h"
#include "lidar_slam/io/ros1_frames.h"
#include "lidar_slam/io/ros_messages.h"
#include "lidar_slam/io/velodyne_sweeps.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {
namespace {

// The shipped config of the sensor, for the printed commands.
std::string config_of(VelodyneModel model) {
  switch (model) {
    case VelodyneModel::kHdl32e:
      return "configs/hdl32e.yaml";
    case VelodyneModel::kVlp16:
      return "configs/vlp16.yaml";
    default:
      return "CONFIG.yaml";  // no shipped config: sensor rows and elevations to fill in
  }
}

// Data packets per second each model sends in single-return mode (the manuals' figures:
// 1808 HDL-32E, 754 VLP-16 and Puck Hi-Res, 1507 VLP-32C); dual return doubles them.
double packets_per_second(VelodyneModel model, VelodyneReturnMode mode) {
  double rate = 754.0;
  if (model == VelodyneModel::kHdl32e) rate = 1808.0;
  if (model == VelodyneModel::kVlp32c) rate = 1507.0;
  return mode == VelodyneReturnMode::kDual ? 2 * rate : rate;
}

// A packet rate far from the model's says the factory byte, or the capture, is not what it
// seems (the example velodyne_vlp16.pcap says HDL-32E at the VLP-16's rate).
std::string rate_note(const VelodyneCaptureSummary& s) {
  const double span = s.last_time - s.first_time;
  if (s.data_packets < 20 || !(span > 0)) return {};
  const double measured = static_cast<double>(s.data_packets - 1) / span;
  const double expected = packets_per_second(s.model, s.mode);
  if (std::abs(measured / expected - 1.0) < 0.2) return {};
  char text[200];
  std::snprintf(text, sizeof text,
                "%.0f data packets/s, where a %s sends %.0f: the factory byte may be wrong, or "
                "packets were lost",
                measured, velodyne_model_name(s.model), expected);
  return text;
}

void add_sweeps(const VelodyneSweeps& sweeps, RecordingInfo& info) {
  const VelodyneCaptureSummary& s = sweeps.summary();
  info.sensor = std::string(velodyne_model_name(s.model)) + ", " +
                velodyne_return_mode_name(s.mode) + " return";
  info.data_packets = s.data_packets;
  info.frames = sweeps.size();
  info.first_stamp = sweeps.stamps().front();
  info.last_stamp = sweeps.stamps().back();
  info.time_source = sweeps.time_source();
  info.skipped = s.skipped;
  info.config = config_of(s.model);
  info.rate_note = rate_note(s);
}

void add_pcap_gps(RecordingInfo& info) {
  try {
    const GpsLog log = read_gps_log(info.path);
    info.gps_fixes = log.fixes.size();
    info.gps_note = log.notes.empty() ? "" : log.notes.back();
    for (const GpsFix& f : log.fixes) {
      const bool inside = f.stamp >= info.first_stamp && f.stamp <= info.last_stamp;
      info.gps_fixes_during_sweeps += inside ? 1 : 0;
    }
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::kInput) throw;
    info.gps_note = e.message();
  }
}

// A PointCloud2 topic says nothing of its sensor: the config is the user's to pick.
void add_cloud_commands(const std::string& quoted, RecordingInfo& info) {
  std::vector<std::string> fixes;
  for (const BagTopic& t : info.topics) {
    if (t.type == kNavSatFixType || t.type == kRos1NavSatFixType) fixes.push_back(t.name);
  }
  for (const BagTopic& t : info.topics) {
    if (t.type != kPointCloud2Type && t.type != kRos1PointCloud2Type) continue;
    const std::string input = " --input " + quoted + " --topic " + t.name;
    info.commands.push_back("lidar_slam run --config CONFIG.yaml" + input + " --out run");
    for (const std::string& fix : fixes) {
      info.commands.push_back("lidar_slam compare --config CONFIG.yaml" + input + " --gps " +
                              quoted + " --gps-topic " + fix + " --out compare");
    }
  }
}

// A ROS 1 bag: its topics (with their time spans) and chunk compression.
void add_ros1_bag(const std::string& path, RecordingInfo& info) {
  const Ros1Bag bag(path);
  info.format = "ROS 1 bag (format 2.0, " + bag.layout().compression + " chunks)";
  info.topics = bag.topics();
}

}  // namespace

RecordingInfo inspect_recording(const std::string& path) {
  RecordingInfo info;
  info.path = path;
  const std::string ext = detail::lower_extension(path);
  const std::string quoted = "'" + path + "'";
  if (ext == ".pcap" || ext == ".pcapng") {
    info.format = "Velodyne pcap";
    add_sweeps(VelodyneSweeps(open_pcap_packets(path)), info);
    add_pcap_gps(info);
    info.commands.push_back("lidar_slam run --config " + info.config + " --input " + quoted +
                            " --out run");
    // A drift comparison needs fixes while the sweeps run (two at least, to interpolate).
    if (info.gps_fixes_during_sweeps >= 2) {
      info.commands.push_back("lidar_slam compare --config " + info.config + " --input " + quoted +
                              " --gps " + quoted + " --out compare");
    }
    return info;
  }
  if (ext == ".bag" || starts_like_ros1_bag(path)) {
    add_ros1_bag(path, info);
    add_cloud_commands(quoted, info);
    return info;
  }
  std::error_code ec;
  if (ext != ".db3" && ext != ".mcap" && !std::filesystem::is_directory(path, ec)) {
    throw_input_error(path, -1,
                      "not a recording lidar_slam reads (.pcap, .pcapng, a ROS 1 .bag, a ROS 2 "
                      ".db3 or .mcap bag or its folder)");
  }
  const std::unique_ptr<BagReader> bag = open_bag(path);
  info.format = std::string("ROS 2 bag (") + (bag_file_of(path).storage) + ")";
  info.topics = bag->topics();
  info.bag_note = bag->note();
  for (const BagTopic& t : info.topics) {
    if (t.type != "velodyne_msgs/msg/VelodyneScan") continue;
    add_sweeps(VelodyneSweeps(open_ros2_velodyne_packets(path, t.name)), info);
    info.commands.push_back("lidar_slam run --config " + info.config + " --input " + quoted +
                            " --out run");
    break;
  }
  add_cloud_commands(quoted, info);
  return info;
}

}  // namespace lidar_slam
