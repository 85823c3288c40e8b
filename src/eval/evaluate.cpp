#include "lidar_slam/eval/evaluate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

/// The trajectory's largest drift rate from the start under the start attitude `a`: max over
/// the frames past its heading window of |aligned estimate - reference| / path length, less
/// the part an error of the roll about a's roll axis would give (that is the fit's, not the
/// trajectory's). Past the window, so the fit has not absorbed it; the largest, so a path that
/// comes back does not hide it.
double measured_drift_rate(const std::vector<Eigen::Vector3d>& est,
                           const std::vector<Eigen::Vector3d>& ref, const StartAttitude& a) {
  const std::vector<double> s = cumulative_distance(ref);
  double rate = 0.0;
  for (std::size_t k = 1; k < est.size(); ++k) {
    if (s[k] <= a.heading_window_m) continue;
    Eigen::Vector3d d = a.rotation * (est[k] - est[0]) - (ref[k] - ref[0]);
    const Eigen::Vector3d roll = a.constrained_axis.cross(ref[k] - ref[0]);
    if (roll.norm() > 0.0) d -= d.dot(roll.normalized()) * roll.normalized();
    rate = std::max(rate, d.norm() / s[k]);
  }
  return rate;
}

StartAttitude fit_start_attitude(const std::vector<AttitudeFix>& fixes,
                                 const Eigen::Matrix3d& first, const EvalSettings& settings,
                                 const StartAttitudeOptions& o) {
  return settings.given_attitude ? given_start_attitude(*settings.given_attitude, fixes, first, o)
                                 : estimate_start_attitude(fixes, first, o);
}

/// Two passes: the first assumes the trajectory's error over the window is
/// estimate_error_fraction of the path (the a priori figure), the second takes it as the drift
/// rate that first alignment measures, since that error is what the fit cannot tell from a
/// rotation and what sets the stated uncertainty.
StartAttitude start_attitude_of(const std::vector<MatchedFrame>& matched,
                                const std::vector<Eigen::Vector3d>& est,
                                const std::vector<Eigen::Vector3d>& ref,
                                const EvalSettings& settings) {
  const auto fixes = attitude_fixes(matched, est, ref);
  const Eigen::Matrix3d first = matched.front().estimate.rotation();
  const StartAttitude prior = fit_start_attitude(fixes, first, settings, settings.start_attitude);
  if (prior.source == "given" || !settings.start_attitude.measure_error_fraction) return prior;
  StartAttitudeOptions measured = settings.start_attitude;
  measured.estimate_error_fraction = measured_drift_rate(est, ref, prior);
  if (prior.source == "estimated") {
    const Eigen::Vector2d rate = measured_attitude_rate(fixes, prior, measured);
    measured.attitude_error_deg_per_m = rate.x();
    measured.heading_error_deg_per_m = rate.y();
  }
  StartAttitude a = fit_start_attitude(fixes, first, settings, measured);
  char text[320];
  std::snprintf(text, sizeof(text),
                "; the trajectory's own error over the windows taken as measured by a first pass: "
                "its drift rate, %.3f %% of the path, its tilt and heading errors, %.4f and "
                "%.4f deg per m (assumed %.3f %%, %.4f and %.4f)",
                100.0 * measured.estimate_error_fraction, measured.attitude_error_deg_per_m,
                measured.heading_error_deg_per_m,
                100.0 * settings.start_attitude.estimate_error_fraction,
                settings.start_attitude.attitude_error_deg_per_m,
                settings.start_attitude.heading_error_deg_per_m);
  a.detail += text;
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
    case AlignMode::kStartAttitude:
      start = start_attitude_of(matched, est, ref, settings);
      return align_start(*start, est.front(), ref.front());
    case AlignMode::kFirstMetres:
      return align_first_metres(est, ref, settings.first_metres);
    case AlignMode::kSe3:
      return align_umeyama(est, ref, false);
    case AlignMode::kSim3:
      return align_umeyama(est, ref, true);
    case AlignMode::kNone: {
      Alignment identity;
      identity.mode = AlignMode::kNone;
      identity.detail = "none: the trajectory compared in its own frame, as given";
      return identity;
    }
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
    if (r.reference_kind == "oxts-ins" && last.accuracy_m >= 0.0) {
      // The integrated path starts on its first fix, so only its end carries an error.
      const double h = last.accuracy_m;
      const Eigen::Matrix3d end = h * h * Eigen::Matrix3d::Identity();
      DriftUncertainty u =
          drift_uncertainty_fixed(Eigen::Matrix3d::Zero(), end, drift, r.drift.distance_m);
      u.note = r.reference_accuracy_note;
      return u;
    }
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
  } else if (!r.reference_accuracy_note.empty() && a >= 0.0 && b >= 0.0) {
    r.reference_uncertainty_m = b;  // a path pinned at its start: the end's error alone
    r.drift_within_uncertainty = r.drift.final_drift_m < b;
    note << "reference accuracy " << a << " m at start, " << b << " m at end ("
         << r.reference_accuracy_note << ")";
    if (r.drift_within_uncertainty) {
      note << ": the final drift of " << r.drift.final_drift_m
           << " m is below the reference's own uncertainty, so it cannot be told from "
              "reference error";
    }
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
  r.reference_accuracy_note = reference.accuracy_note;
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
