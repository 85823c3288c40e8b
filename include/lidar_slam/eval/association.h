#pragma once
// Which trajectory frames can be scored: each frame time (plus a clock offset) must fall
// between two reference samples that are close enough in time; the reference is interpolated
// there. Frames that cannot be matched are counted by reason, so "no matching timestamps" always
// comes with the two time ranges that explain it.
#include <Eigen/Geometry>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/eval/reference.h"

namespace lidar_slam {

struct AssociationOptions {
  double clock_offset_s = 0.0;  ///< added to every trajectory time before matching
  double max_gap_s = 0.5;       ///< neighbouring reference samples farther apart reject a frame
};

struct MatchedFrame {
  std::size_t frame = 0;  ///< index in the trajectory
  double stamp = 0.0;     ///< trajectory time + clock offset (reference clock)
  Eigen::Isometry3d estimate = Eigen::Isometry3d::Identity();
  ReferenceSample reference;  ///< interpolated at `stamp`
};

struct Association {
  std::vector<MatchedFrame> matched;
  std::size_t unmatched = 0;
  std::map<std::string, std::size_t> reasons;  ///< reason -> frames rejected for it
  double clock_offset_s = 0.0;
  double max_gap_s = 0.0;
  /// Time ranges (trajectory after the offset); NaN when empty.
  double trajectory_first = 0.0, trajectory_last = 0.0;
  double reference_first = 0.0, reference_last = 0.0;
};

Association associate(const Trajectory& trajectory, const Reference& reference,
                      const AssociationOptions& options);

/// Linear position, slerp orientation, nearest-sample accuracy; `stamp` must lie in
/// [a.stamp, b.stamp].
ReferenceSample interpolate(const ReferenceSample& a, const ReferenceSample& b, double stamp);

/// "trajectory 12.0 .. 27.5 s, reference 1317042272.3 .. 1317042288.1 s: ..." with a hint
/// (e.g. that one is epoch time and the other is not), for the no-match error message.
std::string explain_time_ranges(const Association& association);

}  // namespace lidar_slam
