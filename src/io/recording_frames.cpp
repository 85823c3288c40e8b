// Which reader a recording file goes to: by its extension, as users name them.
#include "lidar_slam/io/recording_frames.h"

#include <filesystem>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/ros1_frames.h"
#include "lidar_slam/io/ros2_frames.h"
#include "lidar_slam/io/velodyne_sweeps.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

std::unique_ptr<RecordingFrames> open_recording_frames(const std::string& path,
                                                       const RecordingOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    // A rosbag2 folder; any other folder is a folder of frame files.
    if (!std::filesystem::is_regular_file(std::filesystem::path(path) / "metadata.yaml", ec)) {
      return nullptr;
    }
    return open_ros2_frames(path, options.topic, options.stamp);
  }
  const std::string ext = detail::lower_extension(path);
  if (ext == ".pcap" || ext == ".pcapng") {
    if (options.stamp == FrameStamp::kBag) {
      throw_usage_error("--stamp bag is for bags: a capture's sweeps are timed by their packets");
    }
    return std::make_unique<VelodyneSweeps>(open_pcap_packets(path));
  }
  if (ext == ".db3") return open_ros2_frames(path, options.topic, options.stamp);
  if (ext == ".mcap") return open_ros2_frames(path, options.topic, options.stamp);  // ROS 2's MCAP
  // ROS 1: by extension, or by its first line when renamed (rosbag writes .bag.active).
  if (ext == ".bag" || starts_like_ros1_bag(path)) return open_ros1_frames(path, options);
  return nullptr;
}

}  // namespace lidar_slam
