#pragma once
// One SLAM run over a sequence, writing a results folder. Shared by `run` and `compare`.
#include <cstddef>
#include <limits>
#include <string>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/io/recording_frames.h"

namespace lidar_slam {

struct RunRequest {
  std::string input;          ///< sequence folder (see FrameSource)
  std::string out_dir;        ///< results folder
  std::string ground_method;  ///< overrides config.ground.method when non-empty
  std::string times_file;     ///< optional explicit frame times
  std::string topic;          ///< bag topic of the frames (--topic); empty: the only one
  FrameStamp stamp = FrameStamp::kHeader;  ///< a bag frame's time (--stamp header|bag)
  std::size_t first_frame = 0;             ///< --frames A:B (B exclusive)
  std::size_t end_frame = std::numeric_limits<std::size_t>::max();
  std::size_t stride = 1;  ///< --stride N: every N-th frame on disk; --frames counts kept ones
  bool force = false;      ///< allow writing into an existing results folder
  bool save_map = false;   ///< write map.pcd
  bool quiet = false;      ///< no progress bar
  /// Threads of the frame pipeline (app/frame_pipeline.h): a task arena of this many, at most
  /// the cores; 0 runs in the caller's arena (compare's, shared by its methods). The outputs
  /// are the same bytes for any number.
  std::size_t jobs = 1;
  std::string command_line;  ///< recorded in run.json
};

struct RunSummary {
  std::string out_dir;
  std::string ground_method;
  std::size_t frames = 0;
  double seconds = 0.0;
  double hz = 0.0;
  double path_length_m = 0.0;
  std::size_t degenerate_frames = 0;
  std::size_t skipped_frames = 0;
  bool complete = false;      ///< false when interrupted
  std::string status = "ok";  ///< "ok" or "degraded" (backend/track_health.h)
  std::string degradation;    ///< the degraded frames' causes with counts, "none" when none
  /// One line on the points dropped as moving with the vehicle (moving_note in run_job.cpp).
  std::string moving_note;
  Trajectory trajectory;
};

/// Runs the whole pipeline and writes trajectory.tum, trajectory.kitti, times.txt,
/// config.yaml, run.json (and map.pcd). Throws Error on bad input.
RunSummary run_slam(const Config& config, const RunRequest& request);

}  // namespace lidar_slam
