#pragma once
// How good one ground labelling is: against per-point labels when a sequence has them, else
// from geometry alone (how flat and how low the points called ground are).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam {

/// Ground class scores over the range-image cells that hold a return (points the projection
/// dropped are not scored). precision / recall / f1 are NaN when undefined (nothing predicted,
/// or nothing to find).
struct LabelScore {
  std::size_t true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
  /// Cells whose label is a SemanticKITTI moving class (non-ground, so they are also counted
  /// above), and how many of those the method called ground.
  std::size_t moving = 0, moving_called_ground = 0;
  double precision = 0, recall = 0, f1 = 0;
};

/// `labels` holds one SemanticKITTI label per scan point (RangeImage::source_index order).
/// Throws an internal Error when a cell points past the labels.
LabelScore score_against_labels(const RangeImage& image, const GroundLabels& ground,
                                const std::vector<std::uint32_t>& labels);
/// precision, recall and f1 from the four counts.
void finish_scores(LabelScore& score);

struct GeometryScoreOptions {
  double cell_size = 1.0;        ///< metres, square xy cells for local planes and levels
  int min_cell_points = 5;       ///< cells with fewer ground points fit no plane
  double elevated_height = 0.3;  ///< metres above the local ground level counts as elevated
  double plane_min_range = 3.0;  ///< metres, annulus of the sensor-height plane fit
  double plane_max_range = 20.0;
};

struct GeometryScore {
  std::size_t ground_points = 0;
  /// RMS distance (m) of ground points to least-squares planes fitted per xy cell.
  double plane_noise_rms = 0;
  /// Share of ground points more than elevated_height above the local ground level: the 5th
  /// percentile height of all returns in the cell, lowest over the cell and its 8 neighbours,
  /// so a car roof or table top filling a cell is still measured against the floor beside it.
  double elevated_share = 0;
  /// Height (m, vehicle frame) at the origin of the plane fitted to the ground points in the
  /// plane_min_range..plane_max_range annulus; NaN with fewer than 3 points.
  double plane_height = 0;
};

GeometryScore score_geometry(const RangeImage& image, const GroundLabels& ground,
                             const GeometryScoreOptions& options = {});

}  // namespace lidar_slam
