#pragma once
// The `ground` command's tables: per frame and per method, as Markdown, CSV and JSON text.
#include <cstddef>
#include <string>
#include <vector>

#include "lidar_slam/report/ground_metrics.h"

namespace lidar_slam {

struct FrameGroundScore {
  std::size_t frame = 0;
  std::string method;
  bool labelled = false;
  LabelScore label;  ///< only meaningful when labelled
  GeometryScore geometry;
  double milliseconds = 0;  ///< extraction time; kept out of the tables so they are reproducible
};

/// Averages over the frames of one method (NaN values left out of the means).
struct MethodGroundSummary {
  std::string method;
  std::size_t frames = 0;
  bool labelled = false;
  double precision = 0, recall = 0, f1 = 0;  ///< means of the per-frame values
  LabelScore pooled;                         ///< counts summed over frames, scores from them
  double ground_points = 0;                  ///< mean per frame
  double plane_noise_rms = 0, elevated_share = 0, plane_height = 0;
};

/// One summary per method, in the order the methods first appear in `frames`.
std::vector<MethodGroundSummary> summarize_ground(const std::vector<FrameGroundScore>& frames);

std::string ground_table_markdown(const std::vector<MethodGroundSummary>& summaries);
std::string ground_table_csv(const std::vector<MethodGroundSummary>& summaries);
std::string ground_table_json(const std::vector<MethodGroundSummary>& summaries,
                              const std::vector<FrameGroundScore>& frames);
std::string ground_frames_csv(const std::vector<FrameGroundScore>& frames);

}  // namespace lidar_slam
