#pragma once
// Frames that live inside one recording file (a Velodyne capture, a bag) rather than one file
// per frame. FrameSource hands reads to it; it streams, holding only an index in memory.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "lidar_slam/common/scan.h"

namespace lidar_slam {

class RecordingFrames {
 public:
  virtual ~RecordingFrames() = default;
  virtual std::size_t size() const = 0;
  /// Seconds since the Unix epoch, strictly increasing.
  virtual const std::vector<double>& stamps() const = 0;
  /// How the stamps were obtained, for run.json and `info`.
  virtual const std::string& time_source() const = 0;
  /// "FILE (sweep N)": what messages and reports call frame i.
  virtual std::string frame_name(std::size_t i) const = 0;
  /// Reads frame i (points, ring and per-point time); an input Error on bad data.
  virtual void read(std::size_t i, Scan& scan) const = 0;
  /// What the reader passed over that the user must hear of (a truncated bag's lost end);
  /// empty when nothing was.
  virtual std::string note() const { return {}; }
};

/// Which time a bag's PointCloud2 frame gets (--stamp).
enum class FrameStamp {
  kHeader,  ///< the message's header stamp: when the sensor took the sweep (the default)
  kBag,     ///< the bag's receive time: when the recorder got the message (for drivers that
            ///< leave the header stamp zero or stamp in their own clock)
};

/// Options for the recording readers.
struct RecordingOptions {
  /// Topic holding the frames in a bag (empty: the only PointCloud2 topic, else the only
  /// VelodyneScan topic).
  std::string topic;
  /// Time of a PointCloud2 frame (bags only; a pcap's sweeps are timed by their packets).
  FrameStamp stamp = FrameStamp::kHeader;
};

/// The frames of `path` when it is a recording file this tool reads (.pcap, .pcapng, a ROS 2
/// .db3 bag of PointCloud2 or Velodyne packets, a ROS 1 .bag of PointCloud2), else nullptr (a
/// folder of frame files, say).
std::unique_ptr<RecordingFrames> open_recording_frames(const std::string& path,
                                                       const RecordingOptions& options = {});

}  // namespace lidar_slam
