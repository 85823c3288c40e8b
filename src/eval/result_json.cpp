#include "lidar_slam/eval/result_json.h"

#include <cstdio>
#include <sstream>

namespace lidar_slam {
namespace {

nlohmann::ordered_json accuracy_json(const ReferenceAccuracy& a) {
  nlohmann::ordered_json j;
  j["accuracy_m"] = a.accuracy_m >= 0.0 ? nlohmann::ordered_json(a.accuracy_m) : nullptr;
  j["hdop"] = a.hdop >= 0.0 ? nlohmann::ordered_json(a.hdop) : nullptr;
  j["fix"] = a.fix.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(a.fix);
  return j;
}

nlohmann::ordered_json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

nlohmann::ordered_json sigma_json(double sigma) {
  return sigma >= 0.0 ? nlohmann::ordered_json(sigma) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json angle_json(const AttitudeAngle& a) {
  return {{"deg", a.deg}, {"sigma_deg", a.sigma_deg}, {"observable", a.observable}};
}

nlohmann::ordered_json start_attitude_json(const StartAttitude& a) {
  nlohmann::ordered_json j;
  j["source"] = a.source;
  j["roll"] = angle_json(a.roll);
  j["pitch"] = angle_json(a.pitch);
  j["yaw"] = angle_json(a.yaw);
  j["window_m"] = a.window_m;
  j["window_frames"] = a.window_frames;
  j["trajectory_error_fraction"] = a.error_fraction;
  j["unobservable"] = a.unobservable.empty() ? nlohmann::ordered_json(nullptr)
                                             : nlohmann::ordered_json(a.unobservable);
  j["unobservable_bound_deg"] = a.constrained_sigma_rad * 180.0 / M_PI;
  j["constraint"] = a.constraint;
  j["detail"] = a.detail;
  return j;
}

}  // namespace

nlohmann::ordered_json result_to_json(const EvalResult& r) {
  nlohmann::ordered_json j;
  j["distance_m"] = r.drift.distance_m;
  j["final_drift_m"] = r.drift.final_drift_m;
  j["final_drift_m_uncertainty"] = sigma_json(r.drift_uncertainty.sigma_m);
  j["drift_pct"] = r.drift.drift_pct;
  j["drift_pct_uncertainty"] = sigma_json(r.drift_uncertainty.sigma_pct);
  j["drift_uncertainty_note"] = r.drift_uncertainty.note;
  j["horizontal_drift_m"] = r.drift.horizontal_drift_m;
  j["horizontal_drift_m_uncertainty"] = sigma_json(r.drift_uncertainty.horizontal_sigma_m);
  j["vertical_drift_m"] = r.drift.vertical_drift_m;
  j["vertical_drift_m_uncertainty"] = sigma_json(r.drift_uncertainty.vertical_sigma_m);
  j["ate_rmse_m"] = r.ate.rmse_m;
  j["ate_mean_m"] = r.ate.mean_m;
  j["ate_median_m"] = r.ate.median_m;
  j["ate_max_m"] = r.ate.max_m;
  j["alignment"] = {
      {"mode", align_mode_name(r.alignment.mode)},
      {"detail", r.alignment.detail},
      {"frames_used", r.alignment.frames_used},
      {"scale", r.alignment.scale},
      {"rotation", matrix_json(r.alignment.rotation)},
      {"translation",
       {r.alignment.translation.x(), r.alignment.translation.y(), r.alignment.translation.z()}}};
  j["start_attitude"] =
      r.start_attitude ? start_attitude_json(*r.start_attitude) : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json reasons = nlohmann::ordered_json::object();
  for (const auto& [reason, count] : r.association.reasons) reasons[reason] = count;
  j["reference"] = {
      {"kind", r.reference_kind},
      {"file", r.reference_file},
      {"has_orientation", r.reference_has_orientation},
      {"body", r.reference_body_note},
      {"trajectory_frames", r.trajectory_frames},
      {"frames_matched", r.frames.size()},
      {"frames_unmatched", r.association.unmatched},
      {"unmatched_reasons", reasons},
      {"clock_offset_s", r.association.clock_offset_s},
      {"max_gap_s", r.association.max_gap_s},
      {"trajectory_time_span_s", {r.association.trajectory_first, r.association.trajectory_last}},
      {"reference_time_span_s", {r.association.reference_first, r.association.reference_last}}};
  j["reference_accuracy"] = {{"start", accuracy_json(r.accuracy_start)},
                             {"end", accuracy_json(r.accuracy_end)},
                             {"combined_m", r.reference_uncertainty_m >= 0.0
                                                ? nlohmann::ordered_json(r.reference_uncertainty_m)
                                                : nlohmann::ordered_json(nullptr)},
                             {"drift_within_uncertainty", r.drift_within_uncertainty},
                             {"note", r.accuracy_note}};
  j["rpe"] = {
      {"delta_m", r.rpe.delta_m},
      {"pairs", r.rpe.pairs},
      {"rmse_m", r.rpe.rmse_m},
      {"mean_m", r.rpe.mean_m},
      {"max_m", r.rpe.max_m},
      {"rotation_rmse_deg", r.rpe.has_rotation ? nlohmann::ordered_json(r.rpe.rotation_rmse_deg)
                                               : nlohmann::ordered_json(nullptr)}};
  j["kitti_segments"] = {{"lengths_m", r.kitti.lengths_m},
                         {"scaled", r.kitti.scaled},
                         {"scale", r.kitti.scale},
                         {"segments", r.kitti.segments},
                         {"translation_pct", r.kitti.translation_pct},
                         {"rotation_deg_per_m",
                          r.kitti.has_rotation ? nlohmann::ordered_json(r.kitti.rotation_deg_per_m)
                                               : nlohmann::ordered_json(nullptr)},
                         {"note", r.kitti.note}};
  return j;
}

std::string errors_csv(const EvalResult& r) {
  std::ostringstream out;
  out << "frame,stamp_s,distance_m,error_x_m,error_y_m,error_z_m,error_m,horizontal_m,"
         "vertical_m,reference_accuracy_m\n";
  char line[512];
  for (const AlignedFrame& f : r.frames) {
    const Eigen::Vector3d e = f.estimate.translation() - f.reference.translation();
    std::snprintf(line, sizeof(line), "%zu,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,", f.frame,
                  f.stamp, f.distance_m, e.x(), e.y(), e.z(), e.norm(), e.head<2>().norm(),
                  std::abs(e.z()));
    out << line;
    if (f.reference_accuracy_m >= 0.0) {
      std::snprintf(line, sizeof(line), "%.3f", f.reference_accuracy_m);
      out << line;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace lidar_slam
