#pragma once
// The frames of a ROS 1 .bag: sensor_msgs/PointCloud2 messages, one frame each.
#include <memory>
#include <string>

#include "lidar_slam/io/recording_frames.h"

namespace lidar_slam {

/// The PointCloud2 frames on options.topic of a ROS 1 bag (empty: the bag's only PointCloud2
/// topic), stamped by options.stamp; those stamps must increase. An input Error naming the
/// file (and the byte offset when its records are broken), listing the topics when the topic
/// is missing or of another type.
std::unique_ptr<RecordingFrames> open_ros1_frames(const std::string& path,
                                                  const RecordingOptions& options);

/// True when `path` starts with the ROS 1 bag line "#ROSBAG V2.0" (whatever its extension).
bool starts_like_ros1_bag(const std::string& path);

}  // namespace lidar_slam
