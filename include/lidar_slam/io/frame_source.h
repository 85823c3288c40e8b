#pragma once
// A scan sequence on disk, streamed frame by frame: only the file list and the frame times
// are held in memory, never the clouds of the whole sequence.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "lidar_slam/common/scan.h"
#include "lidar_slam/io/recording_frames.h"

namespace lidar_slam {

struct FrameSourceOptions {
  /// Explicit times file (one number in seconds per line, or KITTI date-time lines).
  std::string times_file;
  /// Used when no time source is found: frame i is at i * scan_period.
  double scan_period = 0.1;
  /// Keep every stride-th frame (0, N, 2N, ...) of the sequence, with its own time: a 10 Hz
  /// drive read at stride 5 is the same drive sensed at 2 Hz. 1 keeps every frame.
  std::size_t stride = 1;
  /// Bag topic of the frames (--topic); empty picks the bag's only frame topic.
  std::string topic;
  /// A bag frame's time (--stamp): its header stamp or the bag's receive time.
  FrameStamp stamp = FrameStamp::kHeader;
};

/// Accepts: a folder of .bin or .pcd files; a KITTI raw drive folder (velodyne_points/data/);
/// a simulator output folder (frames/ + times.txt + labels/). Frames are sorted by the number
/// in their file name (numerically: 2 before 10). Times, first found wins: --times file,
/// times.txt (seconds), velodyne_points/timestamps.txt (date-time), the drive's
/// oxts/timestamps.txt (KITTI sync data: frame i is OXTS record i), i * scan period.
/// A times file must hold one strictly increasing time per frame; decreasing or duplicate
/// times are input errors at their line (the file must be fixed, not guessed around).
/// A recording file (see open_recording_frames: a Velodyne .pcap) is read through its own
/// reader, which sets the times; paths() then holds the frames' names.
/// With a stride, the times are read and checked for the whole sequence and then thinned,
/// so frame i of the source is frame i * stride on disk; size() counts the kept frames.
class FrameSource {
 public:
  static FrameSource open(const std::string& input, const FrameSourceOptions& options = {});

  std::size_t size() const { return paths_.size(); }
  const std::vector<std::string>& paths() const { return paths_; }
  /// Seconds: since the Unix epoch (UTC) for date-time sources (KITTI timestamps.txt), as
  /// written for plain-number files, i * scan_period otherwise. Strictly increasing.
  const std::vector<double>& stamps() const { return stamps_; }
  /// Human-readable description of where the times came from.
  const std::string& time_source() const { return time_source_; }
  /// What the recording's reader passed over (a truncated bag); empty when nothing was.
  const std::string& note() const { return note_; }
  /// DIR/labels (per-frame .label files named like the frames) when it exists; always empty
  /// for KITTI raw drives.
  const std::string& labels_dir() const { return labels_dir_; }
  /// The folder holding calib_imu_to_velo.txt: calib/ in the drive (or DIR) or the date
  /// folder above it (the original KITTI layout), or empty when neither has it.
  const std::string& calib_dir() const { return calib_dir_; }
  /// The folder the frames live in.
  const std::string& frames_dir() const { return frames_dir_; }
  /// Every stride-th frame on disk is kept (FrameSourceOptions::stride).
  std::size_t stride() const { return stride_; }

  /// Reads frame i (stamp and index filled in). Throws an input Error on bad data.
  Scan read(std::size_t i) const;
  /// The same into `scan`, reusing its storage where the format allows (.bin).
  void read(std::size_t i, Scan& scan) const;

 private:
  static FrameSource open_every_frame(const std::string& input, const FrameSourceOptions& options);

  std::vector<std::string> paths_;
  std::vector<double> stamps_;
  std::string time_source_;
  std::string note_;
  std::string labels_dir_;
  std::string calib_dir_;
  std::string frames_dir_;
  std::size_t stride_ = 1;
  std::shared_ptr<const RecordingFrames> recording_;  // set for a recording file
};

}  // namespace lidar_slam
