#pragma once
// `lidar_slam ground`: run several ground extractors over a sequence, score them (against
// labels when there are any, else from geometry) and write the tables and pictures.
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lidar_slam/config/config.h"
#include "lidar_slam/io/recording_frames.h"
#include "lidar_slam/report/ground_table.h"

namespace lidar_slam {

struct GroundRequest {
  std::string input;  ///< sequence folder (see FrameSource)
  std::string topic;  ///< bag topic of the frames (--topic); empty: the only one
  FrameStamp stamp = FrameStamp::kHeader;  ///< a bag frame's time (--stamp header|bag)
  std::string labels_dir;  ///< per-frame .label files; empty = the sequence's own labels/ if any
  std::string out_dir;     ///< results folder (created)
  bool force = false;      ///< replace an earlier ground job's non-empty out_dir
  std::vector<std::string> methods{"lego", "refined", "gpf"};
  std::size_t first_frame = 0;  ///< --frames A:B (B exclusive)
  std::size_t end_frame = std::numeric_limits<std::size_t>::max();
  std::optional<std::size_t> view_frame;  ///< frame drawn as PLY/PNG; default the first scored
  /// Called after each frame with (frames done, frames total); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct GroundSummary {
  std::vector<MethodGroundSummary> methods;
  std::vector<FrameGroundScore> frames;
  bool labelled = false;
  std::size_t view_frame = 0;
  std::vector<std::string> files;  ///< written, relative to out_dir
};

/// Throws a usage Error for an unknown method or a frame outside the sequence, an input Error
/// for unreadable frames or labels that do not match their frame.
GroundSummary run_ground_job(const Config& config, const GroundRequest& request);

/// "lego,refined" -> {"lego", "refined"}; throws a usage Error on an unknown or empty name.
std::vector<std::string> parse_ground_methods(const std::string& list);

}  // namespace lidar_slam
