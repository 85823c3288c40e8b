#pragma once
// Which frames of a run the back end could not estimate properly, counted by cause, and
// whether the track was lost: what marks a run that ran to the end but is not to be trusted
// (`status: degraded` or `lost` in run.json) instead of letting it pass as a good one.
#include <array>
#include <cstddef>
#include <string>

#include "lidar_slam/backend/pipeline.h"

namespace lidar_slam {

/// What went wrong with a frame; a frame may have several. Only the causes that leave a frame
/// without a registration (degrades()) are held against the run: an odometry step short of
/// features that the map then corrects is the pipeline working (the offroad trail's lego run
/// drifts 0.37 % with 9 % of such frames), and so is projecting out weak directions (the demo
/// drives 0.056 % with 11 % of its frames degenerate). Those are counted and reported only.
enum class FrameCause {
  kOdometryFewFeatures,  ///< odometry kept its prior: too few residuals
  kOdometryFallback,     ///< odometry's solution was not finite, the prior replaced it
  kDegenerate,           ///< weak directions were projected out
  kMapDegenerate,        ///< of those, the scan-to-map solve had weak directions
  kUnregistered,         ///< odometry kept its prior and no map match replaced it
  kMapUnmatched,         ///< scan-to-map ran and kept the prediction
  kNonFinite,            ///< the pose was not finite and the last one was kept
  kImplausibleMotion,    ///< the step left what the previous step and a vehicle allow
  kMostlyMoving,         ///< more than kMostlyMovingShare of the scan was dropped as moving
  kCount
};

/// True for the causes that make a frame degraded.
bool degrades(FrameCause cause);

const char* cause_name(FrameCause cause);

/// Share of degraded frames above which the run is degraded.
constexpr double kDegradedShare = 0.05;
/// Share of frames whose odometry failed (kOdometryFewFeatures or kOdometryFallback) above
/// which the run is degraded even when the map corrected them: the run is then map matching
/// from a constant-velocity guess. The offroad trail's gpf run (0.32 % drift) has 19 % such
/// frames; a 20 Hz HDL-32E read with 1800 columns, 98 %.
constexpr double kOdometryFailedShare = 0.5;
/// Share of frames with weak directions (odometry or map) above which the run is degraded: a
/// degenerate frame is often the projection doing its job (the demo: 10 %, the offroad trail,
/// 0.456 % drift: 55 %), but a run degenerate nearly throughout (a real drive in dense
/// traffic: 77 of 78 frames, 66 % drift, issue 24) was never constrained in some direction.
constexpr double kDegenerateShare = 0.9;
/// Share of frames whose scan-to-map solve had weak directions above which the run is
/// degraded: the map is what holds the drift down. The offroad trail has 27 %; a truck
/// alongside on a highway (70 % drift) 70 %, KITTI 0005 in a synthetic jam (77 %) 87 %.
constexpr double kMapDegenerateShare = 0.5;
/// A scan more than this share of whose non-ground points moved with the vehicle
/// (MovingPointFilter) is kMostlyMoving: what is left to register is a minority.
constexpr double kMostlyMovingShare = 0.5;
/// Consecutive scan-to-map runs without a match after which the track is lost.
constexpr int kLostUnmatchedFrames = 3;
/// A step may differ from the previous one (scaled to its interval) by this much plus what
/// the accelerations below give over the interval: beyond, no vehicle moved that way.
constexpr double kMotionSlackM = 0.3;          ///< metres, estimation noise
constexpr double kMaxAcceleration = 10.0;      ///< m/s^2, about 1 g
constexpr double kRotationSlackDeg = 5.0;      ///< degrees, estimation noise
constexpr double kMaxAngularAccelDeg = 180.0;  ///< deg/s^2

class TrackHealth {
 public:
  /// Adds frame `index` (of the sequence) stamped `stamp` seconds, estimated as `e`.
  void add(std::size_t index, double stamp, const FrameEstimate& e);

  std::size_t frames() const { return frames_; }
  /// Frames with a cause that degrades().
  std::size_t degraded_frames() const { return degraded_; }
  std::size_t count(FrameCause cause) const { return counts_[static_cast<std::size_t>(cause)]; }
  bool lost() const { return lost_; }
  std::size_t lost_frame() const { return lost_frame_; }
  const std::string& lost_reason() const { return lost_reason_; }
  /// Frames whose odometry kept its prior or fell back.
  std::size_t odometry_failed_frames() const { return odometry_failed_; }
  /// "degraded" when lost, or past kDegradedShare degraded (kMostlyMoving degrades),
  /// kOdometryFailedShare odometry-failed, kDegenerateShare degenerate or
  /// kMapDegenerateShare map-degenerate frames; else "ok".
  std::string status() const;
  /// The causes seen with their frame counts: "few_features 38, map_unmatched 2".
  std::string causes_text() const;

 private:
  /// Empty when the step from the last pose is within bounds, else why not.
  std::string implausible_step(double stamp, const Eigen::Isometry3d& pose) const;
  void mark_lost(std::size_t index, const std::string& reason);

  std::array<std::size_t, static_cast<std::size_t>(FrameCause::kCount)> counts_{};
  std::size_t frames_ = 0;
  std::size_t degraded_ = 0;
  std::size_t odometry_failed_ = 0;
  int unmatched_run_ = 0;
  bool lost_ = false;
  std::size_t lost_frame_ = 0;
  std::string lost_reason_;
  Eigen::Isometry3d last_pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d last_step_ = Eigen::Isometry3d::Identity();
  double last_stamp_ = 0.0;
  double last_dt_ = 0.0;  ///< seconds of last_step_; 0 before two frames
};

}  // namespace lidar_slam
