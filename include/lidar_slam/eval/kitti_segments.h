#pragma once
// The KITTI odometry benchmark's segment metric: relative error over path segments of
// 100, 200, ..., 800 m, in % of the segment length and degrees per metre.
#include <string>
#include <vector>

#include "lidar_slam/eval/metrics.h"

namespace lidar_slam {

struct KittiSegmentOptions {
  std::vector<double> lengths_m{100, 200, 300, 400, 500, 600, 700, 800};
  std::size_t step_frames = 10;  ///< a segment starts every step_frames matched frames
};

struct KittiSegmentMetrics {
  std::vector<double> lengths_m;  ///< lengths actually used
  bool scaled = false;            ///< lengths scaled down because the path is short
  double scale = 1.0;
  std::size_t segments = 0;
  double translation_pct = 0.0;
  bool has_rotation = false;
  double rotation_deg_per_m = 0.0;
  std::string note;
};

/// When no standard length fits (path <= the shortest) the lengths are multiplied by
/// distance / 1000 (a 69 m drive gets 6.9 .. 55.5 m), and the note says so.
KittiSegmentMetrics kitti_segment_error(const std::vector<AlignedFrame>& frames,
                                        bool with_orientation,
                                        const KittiSegmentOptions& options = {});

}  // namespace lidar_slam
