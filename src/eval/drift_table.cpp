#include "lidar_slam/eval/drift_table.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lidar_slam/common/fixed_text.h"

namespace lidar_slam {
namespace {

std::string hz_text(double hz) { return hz >= 0.0 ? fixed(hz, 1) : "-"; }

/// The cells of one row, in column order, as printed (md and csv share them).
std::vector<std::string> cells(const DriftRow& r, bool with_hz) {
  std::vector<std::string> c{r.method,
                             fixed(r.distance_m, 3),
                             with_uncertainty(r.drift_m, r.drift_sigma_m, 3),
                             with_uncertainty(r.drift_pct, r.drift_sigma_pct, 3),
                             with_uncertainty(r.horizontal_m, r.horizontal_sigma_m, 3),
                             with_uncertainty(r.vertical_m, r.vertical_sigma_m, 3),
                             fixed(r.ate_rmse_m, 3)};
  if (with_hz) c.push_back(hz_text(r.hz));
  c.push_back(std::to_string(r.matched) + "/" + std::to_string(r.frames));
  return c;
}

std::vector<std::string> headers(bool with_hz) {
  std::vector<std::string> h{"METHOD",         "DISTANCE (m)", "DRIFT (m)",   "PERCENTAGE",
                             "horizontal (m)", "vertical (m)", "ATE RMSE (m)"};
  if (with_hz) h.push_back("Hz");
  h.push_back("frames");
  return h;
}

std::string angle_text(const char* name, const AttitudeAngle& a, bool estimated) {
  std::string text =
      std::string(name) + " " + with_uncertainty(a.deg, estimated ? a.sigma_deg : -1.0, 3);
  if (!a.observable) text += " (unobservable)";
  return text;
}

}  // namespace

std::string with_uncertainty(double value, double sigma, int digits) {
  // An exact reference (sigma 0) prints the figure alone.
  return sigma > 0.0 ? fixed(value, digits) + " \u00b1 " + fixed(sigma, digits)
                     : fixed(value, digits);
}

std::string start_attitude_text(const StartAttitude& a) {
  const bool estimated = a.source != "given" && a.source != "reference";
  return angle_text("roll", a.roll, estimated) + ", " + angle_text("pitch", a.pitch, estimated) +
         ", " + angle_text("yaw", a.yaw, estimated) + " deg (" + a.source + ")";
}

DriftRow make_drift_row(const std::string& method, const EvalResult& result, double hz) {
  DriftRow row;
  row.method = method;
  row.distance_m = result.drift.distance_m;
  row.drift_m = result.drift.final_drift_m;
  row.drift_pct = result.drift.drift_pct;
  row.drift_sigma_m = result.drift_uncertainty.sigma_m;
  row.drift_sigma_pct = result.drift_uncertainty.sigma_pct;
  row.horizontal_m = result.drift.horizontal_drift_m;
  row.horizontal_sigma_m = result.drift_uncertainty.horizontal_sigma_m;
  row.vertical_m = result.drift.vertical_drift_m;
  row.vertical_sigma_m = result.drift_uncertainty.vertical_sigma_m;
  row.ate_rmse_m = result.ate.rmse_m;
  row.hz = hz;
  row.frames = result.trajectory_frames;
  row.matched = result.frames.size();
  return row;
}

std::string drift_table_markdown(const std::vector<DriftRow>& rows, bool with_hz) {
  std::ostringstream out;
  const auto h = headers(with_hz);
  out << "|";
  for (const auto& cell : h) out << " " << cell << " |";
  out << "\n|";
  for (std::size_t i = 0; i < h.size(); ++i) out << (i == 0 ? "---|" : "---:|");
  out << "\n";
  for (const DriftRow& r : rows) {
    out << "|";
    for (const auto& cell : cells(r, with_hz)) out << " " << cell << " |";
    out << "\n";
  }
  return out.str();
}

std::string drift_table_csv(const std::vector<DriftRow>& rows, bool with_hz) {
  std::ostringstream out;
  out << "method,distance_m,drift_m,drift_m_uncertainty,drift_pct,drift_pct_uncertainty,"
         "horizontal_m,horizontal_m_uncertainty,vertical_m,vertical_m_uncertainty,ate_rmse_m,"
      << (with_hz ? "hz," : "") << "frames_matched,frames\n";
  const auto sigma = [](double s) { return s >= 0.0 ? fixed(s, 3) : std::string(); };
  for (const DriftRow& r : rows) {
    out << r.method << "," << fixed(r.distance_m, 3) << "," << fixed(r.drift_m, 3) << ","
        << sigma(r.drift_sigma_m) << "," << fixed(r.drift_pct, 3) << "," << sigma(r.drift_sigma_pct)
        << "," << fixed(r.horizontal_m, 3) << "," << sigma(r.horizontal_sigma_m) << ","
        << fixed(r.vertical_m, 3) << "," << sigma(r.vertical_sigma_m) << ","
        << fixed(r.ate_rmse_m, 3) << ",";
    if (with_hz) out << hz_text(r.hz) << ",";
    out << r.matched << "," << r.frames << "\n";
  }
  return out.str();
}

std::string drift_table_json(const std::vector<DriftRow>& rows, bool with_hz) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const DriftRow& r : rows) {
    nlohmann::ordered_json row;
    row["method"] = r.method;
    row["distance_m"] = r.distance_m;
    row["drift_m"] = r.drift_m;
    row["drift_m_uncertainty"] =
        r.drift_sigma_m >= 0.0 ? nlohmann::ordered_json(r.drift_sigma_m) : nullptr;
    row["drift_pct"] = r.drift_pct;
    row["drift_pct_uncertainty"] =
        r.drift_sigma_pct >= 0.0 ? nlohmann::ordered_json(r.drift_sigma_pct) : nullptr;
    row["horizontal_m"] = r.horizontal_m;
    row["horizontal_m_uncertainty"] =
        r.horizontal_sigma_m >= 0.0 ? nlohmann::ordered_json(r.horizontal_sigma_m) : nullptr;
    row["vertical_m"] = r.vertical_m;
    row["vertical_m_uncertainty"] =
        r.vertical_sigma_m >= 0.0 ? nlohmann::ordered_json(r.vertical_sigma_m) : nullptr;
    row["ate_rmse_m"] = r.ate_rmse_m;
    if (with_hz) row["hz"] = r.hz >= 0.0 ? nlohmann::ordered_json(r.hz) : nullptr;
    row["frames_matched"] = r.matched;
    row["frames"] = r.frames;
    j.push_back(row);
  }
  return j.dump(2) + "\n";
}

}  // namespace lidar_slam
