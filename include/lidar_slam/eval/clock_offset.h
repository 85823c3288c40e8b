#pragma once
// Finds a constant clock offset between trajectory and reference: the offset that minimises
// the ATE after an SE(3) fit (SE(3) rather than the configured alignment, so the search does
// not depend on which single frame anchors an origin alignment).
#include <cstddef>

#include "lidar_slam/eval/evaluate.h"

namespace lidar_slam {

struct ClockOffsetSearch {
  double range_s = 1.0;  ///< searched around settings.association.clock_offset_s, both ways
  double step_s = 0.01;  ///< grid step before the golden-section refinement
  double tolerance_s = 1e-4;
  /// Candidates matching fewer frames than this fraction of the best-covered candidate are
  /// skipped: otherwise dropping awkward frames at the ends would pass for a better fit.
  double min_match_fraction = 0.9;
};

struct ClockOffsetEstimate {
  double offset_s = 0.0;
  double ate_rmse_m = 0.0;
  std::size_t evaluations = 0;
};

/// Throws an input Error when no candidate offset matches at least three frames.
ClockOffsetEstimate estimate_clock_offset(const Trajectory& trajectory, const Reference& reference,
                                          const EvalSettings& settings,
                                          const ClockOffsetSearch& search = {});

}  // namespace lidar_slam
