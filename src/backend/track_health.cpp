#include "lidar_slam/backend/track_health.h"

#include <cmath>
#include <cstdio>

namespace lidar_slam {

const char* cause_name(FrameCause cause) {
  switch (cause) {
    case FrameCause::kOdometryFewFeatures:
      return "odometry_few_features";
    case FrameCause::kOdometryFallback:
      return "odometry_fallback";
    case FrameCause::kUnregistered:
      return "unregistered";
    case FrameCause::kMapUnmatched:
      return "map_unmatched";
    case FrameCause::kNonFinite:
      return "non_finite";
    case FrameCause::kDegenerate:
      return "degenerate";
    case FrameCause::kImplausibleMotion:
      return "implausible_motion";
    case FrameCause::kMostlyMoving:
      return "mostly_moving";
    case FrameCause::kMapDegenerate:
      return "map_degenerate";
    case FrameCause::kCount:
      break;
  }
  return "unknown";
}

bool degrades(FrameCause cause) {
  return cause == FrameCause::kUnregistered || cause == FrameCause::kMapUnmatched ||
         cause == FrameCause::kNonFinite || cause == FrameCause::kImplausibleMotion ||
         cause == FrameCause::kMostlyMoving;
}

std::string TrackHealth::implausible_step(double stamp, const Eigen::Isometry3d& pose) const {
  const double dt = stamp - last_stamp_;
  if (last_dt_ <= 0.0 || !(dt > 0.0)) return {};
  const Eigen::Isometry3d step = last_pose_.inverse() * pose;
  const double scale = dt / last_dt_;
  const double moved = (step.translation() - last_step_.translation() * scale).norm();
  const double allowed = kMotionSlackM + kMaxAcceleration * dt * dt;
  char text[160];
  if (moved > allowed) {
    std::snprintf(text, sizeof text,
                  "the step differs from the previous one by %.2f m in %.3f s (at most %.2f m)",
                  moved, dt, allowed);
    return text;
  }
  const double turned_deg =
      Eigen::AngleAxisd(last_step_.rotation().transpose() * step.rotation()).angle() * 180.0 /
      3.14159265358979323846;
  const double allowed_deg = kRotationSlackDeg + kMaxAngularAccelDeg * dt * dt;
  if (turned_deg > allowed_deg) {
    std::snprintf(text, sizeof text,
                  "the step turns %.1f deg from the previous one in %.3f s (at most %.1f deg)",
                  turned_deg, dt, allowed_deg);
    return text;
  }
  return {};
}

void TrackHealth::mark_lost(std::size_t index, const std::string& reason) {
  if (lost_) return;
  lost_ = true;
  lost_frame_ = index;
  lost_reason_ = reason;
}

void TrackHealth::add(std::size_t index, double stamp, const FrameEstimate& e) {
  std::array<bool, static_cast<std::size_t>(FrameCause::kCount)> has{};
  const bool odometry_failed = e.odometry.kept_prior || e.odometry.fell_back;
  has[static_cast<std::size_t>(FrameCause::kOdometryFewFeatures)] = e.odometry.kept_prior;
  has[static_cast<std::size_t>(FrameCause::kOdometryFallback)] = e.odometry.fell_back;
  has[static_cast<std::size_t>(FrameCause::kUnregistered)] =
      frames_ > 0 && odometry_failed && !(e.mapped && e.mapping.updated);
  has[static_cast<std::size_t>(FrameCause::kMapUnmatched)] = e.mapped && !e.mapping.updated;
  has[static_cast<std::size_t>(FrameCause::kNonFinite)] = e.non_finite;
  has[static_cast<std::size_t>(FrameCause::kDegenerate)] = e.degenerate;
  has[static_cast<std::size_t>(FrameCause::kMapDegenerate)] =
      e.mapped && e.mapping.weak_directions > 0;
  has[static_cast<std::size_t>(FrameCause::kMostlyMoving)] = e.moving_share > kMostlyMovingShare;
  const std::string implausible = frames_ > 0 ? implausible_step(stamp, e.pose) : std::string();
  has[static_cast<std::size_t>(FrameCause::kImplausibleMotion)] = !implausible.empty();
  bool any = false;
  for (std::size_t k = 0; k < has.size(); ++k) {
    counts_[k] += has[k] ? 1 : 0;
    any = any || (has[k] && degrades(static_cast<FrameCause>(k)));
  }
  degraded_ += any ? 1 : 0;
  odometry_failed_ += frames_ > 0 && odometry_failed ? 1 : 0;
  unmatched_run_ =
      has[static_cast<std::size_t>(FrameCause::kMapUnmatched)] ? unmatched_run_ + 1 : 0;
  if (!implausible.empty()) mark_lost(index, implausible);
  if (unmatched_run_ >= kLostUnmatchedFrames) {
    mark_lost(index,
              "the map matched none of the last " + std::to_string(unmatched_run_) + " scans");
  }
  if (frames_ > 0) {
    last_step_ = last_pose_.inverse() * e.pose;
    last_dt_ = stamp - last_stamp_;
  }
  last_pose_ = e.pose;
  last_stamp_ = stamp;
  ++frames_;
}

std::string TrackHealth::status() const {
  const auto n = static_cast<double>(frames_);
  const bool degraded =
      static_cast<double>(degraded_) > kDegradedShare * n ||
      static_cast<double>(odometry_failed_) > kOdometryFailedShare * n ||
      static_cast<double>(count(FrameCause::kDegenerate)) > kDegenerateShare * n ||
      static_cast<double>(count(FrameCause::kMapDegenerate)) > kMapDegenerateShare * n;
  return lost_ || degraded ? "degraded" : "ok";
}

std::string TrackHealth::causes_text() const {
  std::string text;
  for (std::size_t k = 0; k < counts_.size(); ++k) {
    if (counts_[k] == 0) continue;
    text += (text.empty() ? "" : ", ") + std::string(cause_name(static_cast<FrameCause>(k))) + " " +
            std::to_string(counts_[k]);
  }
  return text.empty() ? "none" : text;
}

}  // namespace lidar_slam
