#pragma once
// The rotation from a trajectory's world frame (its first sensor frame, tilted like the ground
// the vehicle starts on) to the ENU frame of a position-only reference (NMEA, CSV).
// Positions alone fix it only through the shape of the path: a straight stretch gives the
// heading and the slope of travel, the roll about the travel direction needs a turn or a climb.
// So it is fitted on the first stretch, grown until the rotation is well conditioned, and the
// drift is then read from the start as in the paper (not fitted over the whole path).
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace lidar_slam {

/// One Euler angle of the vehicle's attitude at the start, R = Rz(yaw) Ry(pitch) Rx(roll).
struct AttitudeAngle {
  double deg = 0.0;
  double sigma_deg = 0.0;  ///< 1-sigma; 0 when given or taken from an oriented reference
  /// false: the window could not observe it and it was set by a constraint (see
  /// StartAttitude::constraint), with sigma_deg the bound assumed for it.
  bool observable = true;
};

struct StartAttitudeOptions {
  double min_window_m = 10.0;   ///< shortest window (eval.first_metres), m of reference path
  double max_window_m = 200.0;  ///< the window never grows past this, m
  /// ... nor past this fraction of the matched path, so the drift is still read over the rest.
  double max_window_fraction = 0.5;
  /// The heading/slope window grows until their 1-sigma (reference noise) is below this, deg.
  double target_sigma_deg = 0.05;
  /// The trajectory's own error in the roll fit and in the uncertainty, as a fraction of the
  /// path length from the start. This is the a priori figure of a first pass (1 %: LiDAR
  /// odometry without loop closure); evaluate() refits with the drift rate that pass measures.
  double estimate_error_fraction = 0.01;
  /// false: keep estimate_error_fraction (no second pass), as a test of the reference-noise
  /// part alone needs.
  bool measure_error_fraction = true;
  /// An angle with a larger 1-sigma is reported as not observable (it is still estimated
  /// unless its 1-sigma exceeds unobservable_bound_deg), degrees.
  double observable_sigma_deg = 1.0;
  /// 1-sigma of the prior on the vehicle's start roll (0: level about its travel direction),
  /// fused with what the path's turns say about it, degrees.
  double unobservable_bound_deg = 10.0;
  /// Length of the path segments whose directions the roll is fitted on, m of reference path.
  double roll_segment_m = 10.0;
  /// The roll window never grows past this fraction of the matched path.
  double roll_window_fraction = 1.0;
  /// The trajectory's tilt error (about a horizontal axis) at distance s taken as this rate
  /// times s, in the roll fit and its uncertainty: the a priori figure of a first pass (1 deg
  /// per 100 m); evaluate() refits with the rate that pass measures on the path's segments
  /// (see measured_attitude_rate), deg per m.
  double attitude_error_deg_per_m = 0.01;
  /// The same for its heading error (about the vertical), deg per m.
  double heading_error_deg_per_m = 0.01;
  /// Reference horizontal 1-sigma where the log states none, m.
  double default_sigma_m = 0.05;
  /// Vertical 1-sigma of a GNSS fix relative to its stated horizontal one (about 2 for RTK).
  double vertical_factor = 2.0;
};

/// The user's --start-attitude: vehicle frame, degrees; yaw estimated from the path when unset.
struct GivenAttitude {
  double roll_deg = 0.0;
  double pitch_deg = 0.0;
  std::optional<double> yaw_deg;
};

/// Parses "roll,pitch[,yaw]" in degrees; throws a usage Error naming --start-attitude.
GivenAttitude parse_given_attitude(const std::string& text);

/// One matched frame as the start-attitude fit sees it.
struct AttitudeFix {
  Eigen::Vector3d estimate;   ///< antenna position carried by the estimated pose, world frame
  Eigen::Vector3d reference;  ///< reference position, ENU
  double sigma_h_m = -1.0;    ///< stated horizontal 1-sigma, -1 when not stated
};

struct StartAttitude {
  /// estimated | given | given roll/pitch, estimated yaw | reference
  std::string source;
  AttitudeAngle roll, pitch, yaw;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< world -> ENU
  double window_m = 0.0;          ///< reference path length of the window fitted
  std::size_t window_frames = 0;  ///< matched frames in it (the start included)
  /// The angle left unobservable ("" when none) and how it was set.
  std::string unobservable;
  std::string constraint;
  std::string detail;  ///< one sentence for reports
  /// The trajectory's error over the window used, as a fraction of the path (see
  /// StartAttitudeOptions::estimate_error_fraction); 0 when nothing was fitted.
  double error_fraction = 0.0;
  /// Error model, used by drift_uncertainty: the rotation error theta (ENU, radians, applied
  /// on the left) is sum_k gain[k] * (noise_k - noise_0) over the window's reference noises,
  /// plus a free angle of 1-sigma constrained_sigma_rad about constrained_axis.
  std::vector<Eigen::Matrix3d> gain;
  Eigen::Vector3d constrained_axis = Eigen::Vector3d::Zero();
  double constrained_sigma_rad = 0.0;
  /// Per-fix reference noise covariance (ENU, m^2), for the window frames.
  std::vector<Eigen::Matrix3d> noise;
  /// The trajectory drift model's effect: theta += drift_gain * xi, xi ~ N(0, I): one column
  /// block for its position error in the heading window, one for its attitude error in the
  /// roll window (taken as independent).
  Eigen::Matrix<double, 3, Eigen::Dynamic> drift_gain = Eigen::Matrix3d::Zero();
  /// The trajectory's attitude error rate the roll fit assumed, deg per m; 0 when not fitted.
  double attitude_error_deg_per_m = 0.0;
  double heading_window_m = 0.0;  ///< reference path length of the heading/slope window, m
  double roll_window_m = 0.0;     ///< reference path length of the roll window, m
};

/// Roll, pitch, yaw (radians) of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d euler_rpy(const Eigen::Matrix3d& r);
Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw);

/// Reference noise covariance of one fix (ENU, m^2) under the options' model.
Eigen::Matrix3d fix_noise(double sigma_h_m, const StartAttitudeOptions& options);

/// Fits the rotation on the growing first stretch of `fixes`; `first_rotation` is the
/// estimated pose's rotation at fixes[0] (the vehicle's attitude is rotation * first_rotation).
/// Throws an input Error when fewer than 2 fixes are given.
StartAttitude estimate_start_attitude(const std::vector<AttitudeFix>& fixes,
                                      const Eigen::Matrix3d& first_rotation,
                                      const StartAttitudeOptions& options);

/// The trajectory's tilt and heading error rates under the start attitude `a` (deg per m):
/// the largest, over the path past a's heading window, of the median of 5 consecutive
/// segments' error angle (the estimate's segment rotated by a against the reference's, less
/// twice its reference-noise 1-sigma) over the distance from the start. The tilt is about the
/// horizontal axis normal to a's roll axis (about the roll axis itself, the roll fit may have
/// put the error); the median, so a jump at one turn (which does not persist) does not count.
Eigen::Vector2d measured_attitude_rate(const std::vector<AttitudeFix>& fixes,
                                       const StartAttitude& a, const StartAttitudeOptions& options);

/// The user's attitude; a missing yaw is fitted on the window as the estimate would.
StartAttitude given_start_attitude(const GivenAttitude& given,
                                   const std::vector<AttitudeFix>& fixes,
                                   const Eigen::Matrix3d& first_rotation,
                                   const StartAttitudeOptions& options);

/// Attitude of an oriented reference's first pose (nothing estimated).
StartAttitude reference_start_attitude(const Eigen::Matrix3d& reference_first_rotation,
                                       const std::string& kind);

}  // namespace lidar_slam
