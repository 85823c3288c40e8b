#pragma once
// LeGO-LOAM's point segmentation (shared/reference/lego_loam.md section 3): a BFS over the
// range image joins neighbours whose beta angle exceeds theta, small segments become outliers,
// and the kept cells form the row-ordered "segmented cloud" that feature extraction walks.
#include <vector>

#include "lidar_slam/config/frontend_options.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam {

/// LeGO-LOAM's labelMat values besides segment ids 1, 2, ...
namespace segment_label {
constexpr int kUnlabelled = 0;
constexpr int kGroundOrEmpty = -1;
constexpr int kOutlier = 999999;
}  // namespace segment_label

/// One entry of the segmented cloud.
struct SegmentedPoint {
  int cell = 0;
  int row = 0;
  int col = 0;
  float range = 0.F;
  bool ground = false;
};

struct SegmentedCloud {
  std::vector<SegmentedPoint> points;  ///< row by row, columns ascending
  /// Per row: first and last index usable for features (LeGO's start/endRingIndex: the first
  /// 4 and last 6 entries of a row are left out).
  std::vector<int> start_ring_index;
  std::vector<int> end_ring_index;
  std::vector<int> outlier_cells;  ///< outliers kept for the map (rows above ground_scan_index)
  std::vector<int> labels;         ///< per cell, LeGO's labelMat
};

/// ground_scan_index decides which outliers are kept (rows above it), as in LeGO-LOAM.
SegmentedCloud segment_image(const RangeImage& image, const GroundLabels& ground,
                             const SegmentationOptions& options, int ground_scan_index);

/// The same into `out`, reusing its storage and `queue` (the BFS's scratch space): a front
/// end that keeps both between scans allocates nothing here once warm.
void segment_image(const RangeImage& image, const GroundLabels& ground,
                   const SegmentationOptions& options, int ground_scan_index, SegmentedCloud& out,
                   std::vector<int>& queue);

}  // namespace lidar_slam
