#pragma once
// What a recording file holds, for `lidar_slam info`: its format, topics, sensor, sweeps,
// GPS track and the commands that read it.
#include <cstddef>
#include <string>
#include <vector>

#include "lidar_slam/io/bag_reader.h"

namespace lidar_slam {

struct RecordingInfo {
  std::string path;
  std::string format;            ///< "Velodyne pcap", "ROS 2 bag (sqlite3|mcap)", "ROS 1 bag (...)"
  std::vector<BagTopic> topics;  ///< bags only
  std::string bag_note;          ///< what the bag reader passed over (a truncated end)
  std::string sensor;            ///< e.g. "HDL-32E, strongest return" (empty when none)
  std::size_t data_packets = 0;
  std::size_t frames = 0;                      ///< sweeps
  double first_stamp = 0.0, last_stamp = 0.0;  ///< epoch seconds of the first and last sweep
  std::string time_source;
  std::string skipped;        ///< what the reader passed over
  std::string rate_note;      ///< set when the packet rate does not fit the model (see info)
  std::size_t gps_fixes = 0;  ///< accepted fixes of the recording's own GPS track
  std::size_t gps_fixes_during_sweeps = 0;  ///< of those, between the first and last sweep
  std::string gps_note;                     ///< why there is none, or how it was read
  std::string config;                       ///< the shipped config for the sensor
  std::vector<std::string> commands;        ///< lidar_slam commands that read it
};

/// Reads the recording through once (its index pass); input Errors as the readers throw.
RecordingInfo inspect_recording(const std::string& path);

}  // namespace lidar_slam
