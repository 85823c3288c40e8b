#pragma once
// The reference a trajectory is scored against, in one form whatever its source: time-ordered
// samples with a position, an orientation when the source has one, and the source's own
// accuracy figures, so a drift can be read next to the uncertainty of what it is measured with.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lidar_slam/common/trajectory.h"
#include "lidar_slam/io/gps_log.h"

namespace lidar_slam {

struct ReferenceSample {
  double stamp = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Identity when the reference has no orientation.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double accuracy_m = -1.0;  ///< horizontal 1-sigma as stated by the log, -1 when not stated
  double hdop = -1.0;        ///< -1 when not stated
  FixQuality fix = FixQuality::kNone;
  bool has_fix = false;  ///< false for pose files (ground truth has no fix quality)

  Eigen::Isometry3d pose() const;
};

struct Reference {
  /// oxts-ins | oxts-gps | nmea | csv | poses
  std::string kind;
  std::string file;
  bool has_orientation = false;
  /// How the evaluated body was placed relative to what the log measures (lever arm, calib).
  std::string body_note;
  /// The samples' stamps are row numbers, not times (a KITTI pose file without --gt-times):
  /// evaluate() pairs them with the trajectory's frames row by row, or refuses.
  bool row_stamps = false;
  /// How the samples' accuracy_m was obtained when not the log's own figure ("" when it is).
  std::string accuracy_note;
  std::vector<ReferenceSample> samples;
};

/// OXTS positions from the geodetic fixes (`kind` oxts-gps); orientation from roll/pitch/yaw.
Reference oxts_gps_reference(const GpsLog& log);
/// OXTS positions from the velocities vf, vl, vu (level, heading-aligned frame) rotated by yaw
/// and integrated with the trapezoid rule over the OXTS stamps, starting at the first fix
/// (`kind` oxts-ins). Smoother than the fixes over a short drive, but unbounded over a long one.
/// Each sample's accuracy_m is the record's vel_accuracy integrated from the start (0 there),
/// not the fix's pos_accuracy: -1 from the first record that states none.
Reference oxts_ins_reference(const GpsLog& log);
/// Positions only (NMEA, CSV): no orientation.
Reference position_reference(const GpsLog& log);
/// Ground-truth poses (TUM/KITTI files, the simulator's poses.tum).
Reference pose_reference(const Trajectory& poses, const std::string& file);

/// OXTS orientation: R = Rz(yaw) * Ry(pitch) * Rx(roll), body x forward, y left, z up.
Eigen::Quaterniond oxts_orientation(double roll, double pitch, double yaw);

/// Moves an oriented reference from the point it measures to the evaluated body:
/// pose_world_body = pose_world_ref * ref_T_body. Throws kInternal on a reference without
/// orientation (use the antenna lever arm on the trajectory side instead).
void move_reference_to_body(Reference& reference, const Eigen::Isometry3d& ref_T_body,
                            const std::string& note);

/// For a reference with row_stamps: the trajectory's stamps, row by row, and a note saying
/// so. Throws an input Error naming --gt-times when the counts differ (no rate is assumed).
void stamp_rows_like(Reference& reference, const Trajectory& trajectory);

/// Path length of the reference samples (3-D), for reports.
double path_length(const std::vector<ReferenceSample>& samples);

}  // namespace lidar_slam
