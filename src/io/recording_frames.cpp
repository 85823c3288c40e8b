// Which reader a recording file goes to: by its extension, as users name them.
#include "lidar_slam/io/recording_frames.h"

#include <filesystem>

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
    return open_ros2_frames(path, options.topic);
  }
  const std::string ext = detail::lower_extension(path);
  if (ext == ".pcap" || ext == ".pcapng") {
    return std::make_unique<VelodyneSweeps>(open_pcap_packets(path));
  }
  if (ext == ".db3") return open_ros2_frames(path, options.topic);
  if (ext == ".mcap") return open_ros2_frames(path, options.topic);  // ROS 2's MCAP storage
  return nullptr;
}

}  // namespace lidar_slam
