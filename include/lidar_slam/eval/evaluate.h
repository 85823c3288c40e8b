#pragma once
// One evaluation: associate frame times with the reference, align, measure. Pure: no files.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/eval/alignment.h"
#include "lidar_slam/eval/association.h"
#include "lidar_slam/eval/drift_uncertainty.h"
#include "lidar_slam/eval/kitti_segments.h"
#include "lidar_slam/eval/metrics.h"
#include "lidar_slam/eval/reference.h"
#include "lidar_slam/eval/start_attitude.h"

namespace lidar_slam {

struct EvalSettings {
  AssociationOptions association;
  std::string align = "auto";  ///< see parse_align_mode
  FirstMetresOptions first_metres;
  StartAttitudeOptions start_attitude;
  /// --start-attitude: the vehicle's attitude at the start, replacing the estimate.
  std::optional<GivenAttitude> given_attitude;
  double rpe_delta_m = 10.0;
  /// The point of the vehicle a position-only reference measures (GPS antenna), in the
  /// vehicle frame; applied to the trajectory. Oriented references are moved to the vehicle
  /// beforehand (move_reference_to_body), so this is ignored for them.
  Eigen::Vector3d antenna_in_body = Eigen::Vector3d::Zero();
};

/// The reference's own accuracy where a drift is read: first and last matched frame.
struct ReferenceAccuracy {
  double accuracy_m = -1.0;  ///< -1 when the log does not state it
  double hdop = -1.0;
  std::string fix;  ///< fix name, or "" when the reference has none (ground truth)
};

struct EvalResult {
  std::string reference_kind;
  std::string reference_file;
  bool reference_has_orientation = false;
  std::string reference_body_note;
  /// How the reference's accuracy figures were obtained when not the log's own (Reference).
  std::string reference_accuracy_note;
  std::size_t trajectory_frames = 0;
  Association association;  ///< matched frames before alignment, unmatched counts
  Alignment alignment;
  /// The vehicle's attitude at the start and where it came from (estimated, given, reference);
  /// unset for se3, sim3 and first-metres, which fit no start attitude.
  std::optional<StartAttitude> start_attitude;
  DriftUncertainty drift_uncertainty;
  std::vector<AlignedFrame> frames;
  DriftMetrics drift;
  AteMetrics ate;
  RpeMetrics rpe;
  KittiSegmentMetrics kitti;
  ReferenceAccuracy accuracy_start, accuracy_end;
  /// Root-sum-square of the start and end accuracy (the start anchors the alignment, the end
  /// measures the drift); -1 when either is unknown.
  double reference_uncertainty_m = -1.0;
  bool drift_within_uncertainty = false;
  std::string accuracy_note;
};

/// Throws an input Error when fewer than two frames match, explaining the time ranges.
EvalResult evaluate(const Trajectory& trajectory, const Reference& reference,
                    const EvalSettings& settings);

}  // namespace lidar_slam
