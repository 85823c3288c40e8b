#include "lidar_slam/eval/evaluate.h"

#include <cmath>
#include <sstream>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

ReferenceAccuracy accuracy_of(const ReferenceSample& s) {
  ReferenceAccuracy a;
  a.accuracy_m = s.accuracy_m;
  a.hdop = s.hdop;
  a.fix = s.has_fix ? fix_name(s.fix) : "";
  return a;
}

std::vector<AttitudeFix> attitude_fixes(const std::vector<MatchedFrame>& matched,
                                        const std::vector<Eigen::Vector3d>& est,
                                        const std::vector<Eigen::Vector3d>& ref) {
  std::vector<AttitudeFix> fixes;
  for (std::size_t k = 0; k < matched.size(); ++k) {
    fixes.push_back({est[k], ref[k], matched[k].reference.accuracy_m});
  }
  return fixes;
}

/// The start pinned on the first fix, the rotation from the start attitude.
Alignment align_start(const StartAttitude& start, const Eigen::Vector3d& est0,
                      const Eigen::Vector3d& ref0) {
  Alignment a;
  a.mode = AlignMode::kStartAttitude;
  a.rotation = start.rotation;
  a.translation = ref0 - start.rotation * est0;
  a.frames_used = start.window_frames;
  a.detail = "first fix pinned; " + start.detail;
  return a;
}

Alignment fit(const std::vector<MatchedFrame>& matched, const std::vector<Eigen::Vector3d>& est,
              const std::vector<Eigen::Vector3d>& ref, AlignMode mode, const Reference& reference,
              const EvalSettings& settings, std::optional<StartAttitude>& start) {
  switch (mode) {
    case AlignMode::kOrigin: {
      if (!reference.has_orientation) {
        throw_usage_error(
            "--align origin needs a reference with orientation (OXTS or poses); this one has "
            "positions only: use start-attitude, first-metres, se3 or sim3");
      }
      start = reference_start_attitude(matched.front().reference.pose().rotation(), reference.kind);
      return align_origin(matched.front().estimate, matched.front().reference.pose());
    }
    case AlignMode::kStartAttitude: {
      const auto fixes = attitude_fixes(matched, est, ref);
      const Eigen::Matrix3d first = matched.front().estimate.rotation();
      start = settings.given_attitude
                  ? given_start_attitude(*settings.given_attitude, fixes, first,
                                         settings.start_attitude)
                  : estimate_start_attitude(fixes, first, settings.start_attitude);
      return align_start(*start, est.front(), ref.front());
    }
    case AlignMode::kFirstMetres:
      return align_first_metres(est, ref, settings.first_metres);
    case AlignMode::kSe3:
      return align_umeyama(est, ref, false);
    case AlignMode::kSim3:
      return align_umeyama(est, ref, true);
  }
  throw Error(ErrorKind::kInternal, "unknown alignment mode");
}

void check_given_attitude(const EvalSettings& settings, AlignMode mode, bool oriented) {
  if (!settings.given_attitude) return;
  if (oriented) {
    throw_usage_error(
        "--start-attitude is for position-only references (NMEA, CSV): "
        "this reference has its own orientation, which is used");
  }
  if (mode != AlignMode::kStartAttitude) {
    throw_usage_error("--start-attitude needs --align auto or start-attitude");
  }
}

DriftUncertainty uncertainty_of(const EvalResult& r, const ReferenceSample& first,
                                const ReferenceSample& last, const StartAttitudeOptions& o) {
  const Eigen::Vector3d start_to_end =
      r.frames.back().estimate.translation() - r.frames.front().estimate.translation();
  const Eigen::Vector3d drift =
      r.frames.back().estimate.translation() - r.frames.back().reference.translation();
  if (r.alignment.mode == AlignMode::kStartAttitude) {
    return drift_uncertainty(*r.start_attitude, start_to_end, drift, fix_noise(last.accuracy_m, o),
                             r.drift.distance_m);
  }
  if (r.alignment.mode == AlignMode::kOrigin) {
    if (!first.has_fix) {
      return drift_uncertainty_fixed(Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), drift,
                                     r.drift.distance_m);
    }
    if (first.accuracy_m > 0.0 && last.accuracy_m > 0.0) {
      return drift_uncertainty_fixed(fix_noise(first.accuracy_m, o), fix_noise(last.accuracy_m, o),
                                     drift, r.drift.distance_m);
    }
  }
  DriftUncertainty u;
  u.note = std::string("not propagated for ") + align_mode_name(r.alignment.mode) + " alignment" +
           (r.alignment.mode == AlignMode::kOrigin ? " without stated accuracy" : "");
  return u;
}

void describe_accuracy(EvalResult& r) {
  const double a = r.accuracy_start.accuracy_m, b = r.accuracy_end.accuracy_m;
  std::ostringstream note;
  note.precision(3);
  note << std::fixed;
  if (r.reference_kind == "poses") {
    note << "ground-truth poses: no stated uncertainty";
  } else if (a < 0.0 || b < 0.0) {
    note << "the log states no position accuracy (fix " << r.accuracy_start.fix << " / "
         << r.accuracy_end.fix;
    if (r.accuracy_start.hdop >= 0.0) {
      note << ", HDOP " << r.accuracy_start.hdop << " / " << r.accuracy_end.hdop;
    }
    note << " at start / end): the drift cannot be compared with the reference's own error";
  } else {
    r.reference_uncertainty_m = std::hypot(a, b);
    r.drift_within_uncertainty = r.drift.final_drift_m < r.reference_uncertainty_m;
    note << "reference accuracy " << a << " m at start, " << b << " m at end (fix "
         << r.accuracy_start.fix << " / " << r.accuracy_end.fix;
    if (r.accuracy_start.hdop >= 0.0) {
      note << ", HDOP " << r.accuracy_start.hdop << " / " << r.accuracy_end.hdop;
    }
    note << "), combined " << r.reference_uncertainty_m << " m";
    if (r.drift_within_uncertainty) {
      note << ": the final drift of " << r.drift.final_drift_m
           << " m is below the reference's own uncertainty, so it cannot be told from "
              "reference error";
    }
  }
  r.accuracy_note = note.str();
}

}  // namespace

EvalResult evaluate(const Trajectory& trajectory, const Reference& given,
                    const EvalSettings& settings) {
  Reference reference = given;
  stamp_rows_like(reference, trajectory);
  EvalResult r;
  r.reference_kind = reference.kind;
  r.reference_file = reference.file;
  r.reference_has_orientation = reference.has_orientation;
  r.reference_body_note = reference.body_note;
  r.trajectory_frames = trajectory.size();
  r.association = associate(trajectory, reference, settings.association);
  const auto& matched = r.association.matched;
  if (matched.size() < 2) {
    throw_input_error(reference.file, -1,
                      (matched.empty() ? std::string("no matching timestamps: ")
                                       : std::string("only one frame matches in time: ")) +
                          explain_time_ranges(r.association));
  }

  // Points compared: the reference's position and, for a position-only reference, the antenna
  // carried by the estimated pose.
  const Eigen::Vector3d lever =
      reference.has_orientation ? Eigen::Vector3d::Zero() : settings.antenna_in_body;
  std::vector<Eigen::Vector3d> est, ref;
  for (const MatchedFrame& m : matched) {
    est.push_back(m.estimate * lever);
    ref.push_back(m.reference.position);
  }
  const AlignMode mode = parse_align_mode(settings.align, reference.has_orientation);
  check_given_attitude(settings, mode, reference.has_orientation);
  r.alignment = fit(matched, est, ref, mode, reference, settings, r.start_attitude);

  const std::vector<double> distance = cumulative_distance(ref);
  for (std::size_t k = 0; k < matched.size(); ++k) {
    AlignedFrame f;
    f.frame = matched[k].frame;
    f.stamp = matched[k].stamp;
    f.estimate = r.alignment.apply(matched[k].estimate);
    f.estimate.translation() = r.alignment.apply(est[k]);
    f.reference = matched[k].reference.pose();
    f.distance_m = distance[k];
    f.reference_accuracy_m = matched[k].reference.accuracy_m;
    r.frames.push_back(f);
  }
  r.drift = final_drift(r.frames);
  r.ate = absolute_trajectory_error(r.frames);
  r.rpe = relative_pose_error(r.frames, settings.rpe_delta_m, reference.has_orientation);
  r.kitti = kitti_segment_error(r.frames, reference.has_orientation);
  r.accuracy_start = accuracy_of(matched.front().reference);
  r.accuracy_end = accuracy_of(matched.back().reference);
  describe_accuracy(r);
  r.drift_uncertainty = uncertainty_of(r, matched.front().reference, matched.back().reference,
                                       settings.start_attitude);
  return r;
}

}  // namespace lidar_slam
