#include "lidar_slam/eval/reference.h"

#include <cmath>
#include <cstdio>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

ReferenceSample sample_of(const GpsFix& fix) {
  ReferenceSample s;
  s.stamp = fix.stamp;
  s.position = fix.enu;
  s.accuracy_m = fix.accuracy_m;
  s.hdop = fix.hdop;
  s.fix = fix.fix;
  s.has_fix = true;
  return s;
}

/// The velocity in ENU: vf/vl/vu are level and heading-aligned, so only yaw turns them.
Eigen::Vector3d enu_velocity(const GpsFix& fix) {
  const double c = std::cos(fix.yaw), s = std::sin(fix.yaw);
  return {c * fix.vf - s * fix.vl, s * fix.vf + c * fix.vl, fix.vu};
}

void require_attitude(const GpsLog& log) {
  if (log.fixes.empty()) throw_input_error(log.path, -1, "the GPS log holds no accepted fix");
  if (!log.fixes.front().has_attitude) {
    throw_input_error(log.path, -1,
                      "the log has no attitude/velocities (not OXTS); use it as positions only");
  }
}

}  // namespace

Eigen::Isometry3d ReferenceSample::pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = orientation.toRotationMatrix();
  pose.translation() = position;
  return pose;
}

Eigen::Quaterniond oxts_orientation(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

Reference oxts_gps_reference(const GpsLog& log) {
  require_attitude(log);
  Reference ref;
  ref.kind = "oxts-gps";
  ref.file = log.path;
  ref.has_orientation = true;
  for (const GpsFix& fix : log.fixes) {
    ReferenceSample s = sample_of(fix);
    s.orientation = oxts_orientation(fix.roll, fix.pitch, fix.yaw);
    ref.samples.push_back(s);
  }
  return ref;
}

Reference oxts_ins_reference(const GpsLog& log) {
  Reference ref = oxts_gps_reference(log);
  ref.kind = "oxts-ins";
  Eigen::Vector3d position = log.fixes.front().enu;
  double accuracy = 0.0, independent = 0.0;  // summed as correlated; root-sum-square
  bool stated = true;
  for (std::size_t i = 0; i < log.fixes.size(); ++i) {
    if (i > 0) {
      const GpsFix &a = log.fixes[i - 1], &b = log.fixes[i];
      const double dt = b.stamp - a.stamp;
      position += 0.5 * dt * (enu_velocity(a) + enu_velocity(b));
      stated = stated && a.velocity_accuracy_mps >= 0.0 && b.velocity_accuracy_mps >= 0.0;
      const double step = 0.5 * dt * (a.velocity_accuracy_mps + b.velocity_accuracy_mps);
      accuracy += step;
      independent += step * step;
    }
    ref.samples[i].position = position;
    // The fix's pos_accuracy is not this path's: its error is the integrated velocity error,
    // 0 at the pinned start. Summed as 1-sigmas (errors fully correlated, as a Kalman filter's
    // are over seconds), which bounds it whatever their correlation.
    ref.samples[i].accuracy_m = stated ? accuracy : -1.0;
  }
  if (!stated) return ref;
  char text[320];
  std::snprintf(text, sizeof(text),
                "the INS path's error: OXTS vel_accuracy (north/east) integrated from the start "
                "as fully correlated, %.3f m at the end (%.3f m were the errors independent from "
                "record to record; the record does not say which); vertical taken as the "
                "horizontal, heading error not in the record",
                accuracy, std::sqrt(independent));
  ref.accuracy_note = text;
  return ref;
}

Reference position_reference(const GpsLog& log) {
  if (log.fixes.empty()) throw_input_error(log.path, -1, "the GPS log holds no accepted fix");
  Reference ref;
  ref.kind = log.format;
  ref.file = log.path;
  for (const GpsFix& fix : log.fixes) ref.samples.push_back(sample_of(fix));
  return ref;
}

Reference pose_reference(const Trajectory& poses, const std::string& file) {
  if (poses.empty()) throw_input_error(file, -1, "the ground-truth pose file holds no pose");
  Reference ref;
  ref.kind = "poses";
  ref.file = file;
  ref.has_orientation = true;
  for (const StampedPose& p : poses) {
    ReferenceSample s;
    s.stamp = p.stamp;
    s.position = p.pose.translation();
    s.orientation = Eigen::Quaterniond(p.pose.rotation()).normalized();
    ref.samples.push_back(s);
  }
  for (std::size_t i = 1; i < ref.samples.size(); ++i) {
    if (!(ref.samples[i].stamp > ref.samples[i - 1].stamp)) {
      throw_input_error(file, static_cast<std::int64_t>(i + 1),
                        "ground-truth stamps must increase");
    }
  }
  return ref;
}

void move_reference_to_body(Reference& reference, const Eigen::Isometry3d& ref_T_body,
                            const std::string& note) {
  if (!reference.has_orientation) {
    throw Error(ErrorKind::kInternal, "move_reference_to_body needs an oriented reference");
  }
  for (ReferenceSample& s : reference.samples) {
    const Eigen::Isometry3d body = s.pose() * ref_T_body;
    s.position = body.translation();
    s.orientation = Eigen::Quaterniond(body.rotation()).normalized();
  }
  reference.body_note = note;
}

double path_length(const std::vector<ReferenceSample>& samples) {
  double length = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    length += (samples[i].position - samples[i - 1].position).norm();
  }
  return length;
}

void stamp_rows_like(Reference& reference, const Trajectory& trajectory) {
  if (!reference.row_stamps) return;
  if (reference.samples.size() != trajectory.size()) {
    throw_input_error(
        reference.file, -1,
        "is a KITTI pose file without times: its " + std::to_string(reference.samples.size()) +
            " poses cannot be paired row by row with the trajectory's " +
            std::to_string(trajectory.size()) + " frames; give their times with --gt-times FILE");
  }
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    reference.samples[i].stamp = trajectory[i].stamp;
  }
  reference.row_stamps = false;
  reference.body_note +=
      (reference.body_note.empty() ? "" : "; ") + std::string("associated row by row (") +
      std::to_string(trajectory.size()) + " poses, one per trajectory frame; no --gt-times)";
}

}  // namespace lidar_slam
