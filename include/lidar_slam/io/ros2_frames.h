#pragma once
// The frames of a ROS 2 bag: sensor_msgs/msg/PointCloud2 messages, one frame each, or
// velodyne_msgs/msg/VelodyneScan packets cut into sweeps (velodyne_sweeps.h).
#include <memory>
#include <string>

#include "lidar_slam/io/recording_frames.h"

namespace lidar_slam {

/// The frames on `topic` of a .db3 bag (the file or its folder). An empty topic picks the
/// bag's only PointCloud2 topic, else its only VelodyneScan topic; an input Error listing the
/// topics when there is none or more than one, or when `topic` is of another type.
/// PointCloud2 frames are stamped from their header, or with FrameStamp::kBag from the
/// bag's receive time; those stamps must increase.
std::unique_ptr<RecordingFrames> open_ros2_frames(const std::string& path, const std::string& topic,
                                                  FrameStamp stamp = FrameStamp::kHeader);

}  // namespace lidar_slam
