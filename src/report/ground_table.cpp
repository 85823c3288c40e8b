#include "lidar_slam/report/ground_table.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lidar_slam/common/fixed_text.h"

namespace lidar_slam {
namespace {

/// JSON has no NaN: undefined values are null.
nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

struct Mean {
  double sum = 0;
  std::size_t n = 0;
  void add(double v) {
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  double value() const { return n ? sum / static_cast<double>(n) : NAN; }
};

/// "N (P %)" of the moving points called ground; just "0" when there were none.
std::string moving_share(const LabelScore& s) {
  if (s.moving == 0) return std::to_string(s.moving_called_ground);
  return std::to_string(s.moving_called_ground) + " (" +
         fixed(100.0 * static_cast<double>(s.moving_called_ground) / static_cast<double>(s.moving),
               2) +
         " %)";
}

}  // namespace

std::vector<MethodGroundSummary> summarize_ground(const std::vector<FrameGroundScore>& frames) {
  std::vector<std::string> order;
  for (const FrameGroundScore& f : frames) {
    if (std::find(order.begin(), order.end(), f.method) == order.end()) order.push_back(f.method);
  }
  std::vector<MethodGroundSummary> out;
  for (const std::string& method : order) {
    MethodGroundSummary s;
    s.method = method;
    Mean precision, recall, f1, points, noise, elevated, height;
    for (const FrameGroundScore& f : frames) {
      if (f.method != method) continue;
      ++s.frames;
      s.labelled = f.labelled;
      if (f.labelled) {
        precision.add(f.label.precision);
        recall.add(f.label.recall);
        f1.add(f.label.f1);
        s.pooled.true_positive += f.label.true_positive;
        s.pooled.false_positive += f.label.false_positive;
        s.pooled.false_negative += f.label.false_negative;
        s.pooled.true_negative += f.label.true_negative;
        s.pooled.moving += f.label.moving;
        s.pooled.moving_called_ground += f.label.moving_called_ground;
      }
      points.add(static_cast<double>(f.geometry.ground_points));
      noise.add(f.geometry.plane_noise_rms);
      elevated.add(f.geometry.elevated_share);
      height.add(f.geometry.plane_height);
    }
    finish_scores(s.pooled);
    s.precision = precision.value();
    s.recall = recall.value();
    s.f1 = f1.value();
    s.ground_points = points.value();
    s.plane_noise_rms = noise.value();
    s.elevated_share = elevated.value();
    s.plane_height = height.value();
    out.push_back(s);
  }
  return out;
}

std::string ground_table_markdown(const std::vector<MethodGroundSummary>& summaries) {
  std::ostringstream out;
  const bool labelled = !summaries.empty() && summaries.front().labelled;
  out << "| method | frames |";
  if (labelled) {
    out << " precision | recall | F1 | pooled precision | pooled recall | moving points | moving"
           " called ground |";
  }
  out << " ground points | plane noise RMS (m) | elevated > 0.3 m | plane height (m) |\n";
  out << "|---|---:|";
  if (labelled) out << "---:|---:|---:|---:|---:|---:|---:|";
  out << "---:|---:|---:|---:|\n";
  for (const MethodGroundSummary& s : summaries) {
    out << "| " << s.method << " | " << s.frames << " |";
    if (labelled) {
      out << " " << fixed(s.precision, 4) << " | " << fixed(s.recall, 4) << " | " << fixed(s.f1, 4)
          << " | " << fixed(s.pooled.precision, 4) << " | " << fixed(s.pooled.recall, 4) << " | "
          << s.pooled.moving << " | " << moving_share(s.pooled) << " |";
    }
    out << " " << fixed(s.ground_points, 0) << " | " << fixed(s.plane_noise_rms, 4) << " | "
        << fixed(100.0 * s.elevated_share, 2) << " % | " << fixed(s.plane_height, 3) << " |\n";
  }
  return out.str();
}

std::string ground_table_csv(const std::vector<MethodGroundSummary>& summaries) {
  std::ostringstream out;
  out << "method,frames,precision,recall,f1,pooled_precision,pooled_recall,pooled_f1,"
         "moving_points,moving_called_ground,ground_points,plane_noise_rms_m,elevated_share,"
         "plane_height_m\n";
  for (const MethodGroundSummary& s : summaries) {
    const bool l = s.labelled;
    out << s.method << ',' << s.frames << ',' << (l ? fixed(s.precision, 6) : "") << ','
        << (l ? fixed(s.recall, 6) : "") << ',' << (l ? fixed(s.f1, 6) : "") << ','
        << (l ? fixed(s.pooled.precision, 6) : "") << ',' << (l ? fixed(s.pooled.recall, 6) : "")
        << ',' << (l ? fixed(s.pooled.f1, 6) : "") << ','
        << (l ? std::to_string(s.pooled.moving) : "") << ','
        << (l ? std::to_string(s.pooled.moving_called_ground) : "") << ','
        << fixed(s.ground_points, 1) << ',' << fixed(s.plane_noise_rms, 6) << ','
        << fixed(s.elevated_share, 6) << ',' << fixed(s.plane_height, 6) << '\n';
  }
  return out.str();
}

std::string ground_frames_csv(const std::vector<FrameGroundScore>& frames) {
  std::ostringstream out;
  out << "frame,method,true_positive,false_positive,false_negative,true_negative,precision,"
         "recall,f1,moving_points,moving_called_ground,ground_points,plane_noise_rms_m,"
         "elevated_share,plane_height_m\n";
  for (const FrameGroundScore& f : frames) {
    const bool l = f.labelled;
    out << f.frame << ',' << f.method << ',';
    if (l) {
      out << f.label.true_positive << ',' << f.label.false_positive << ',' << f.label.false_negative
          << ',' << f.label.true_negative << ',' << fixed(f.label.precision, 6) << ','
          << fixed(f.label.recall, 6) << ',' << fixed(f.label.f1, 6) << ',' << f.label.moving << ','
          << f.label.moving_called_ground << ',';
    } else {
      out << ",,,,,,,,,";
    }
    out << f.geometry.ground_points << ',' << fixed(f.geometry.plane_noise_rms, 6) << ','
        << fixed(f.geometry.elevated_share, 6) << ',' << fixed(f.geometry.plane_height, 6) << '\n';
  }
  return out.str();
}

std::string ground_table_json(const std::vector<MethodGroundSummary>& summaries,
                              const std::vector<FrameGroundScore>& frames) {
  nlohmann::json root;
  root["methods"] = nlohmann::json::array();
  for (const MethodGroundSummary& s : summaries) {
    nlohmann::json m;
    m["method"] = s.method;
    m["frames"] = s.frames;
    m["labelled"] = s.labelled;
    if (s.labelled) {
      m["precision"] = number(s.precision);
      m["recall"] = number(s.recall);
      m["f1"] = number(s.f1);
      m["pooled"] = {{"true_positive", s.pooled.true_positive},
                     {"false_positive", s.pooled.false_positive},
                     {"false_negative", s.pooled.false_negative},
                     {"true_negative", s.pooled.true_negative},
                     {"moving_points", s.pooled.moving},
                     {"moving_called_ground", s.pooled.moving_called_ground},
                     {"precision", number(s.pooled.precision)},
                     {"recall", number(s.pooled.recall)},
                     {"f1", number(s.pooled.f1)}};
    }
    m["ground_points"] = number(s.ground_points);
    m["plane_noise_rms_m"] = number(s.plane_noise_rms);
    m["elevated_share"] = number(s.elevated_share);
    m["plane_height_m"] = number(s.plane_height);
    root["methods"].push_back(m);
  }
  root["frames"] = nlohmann::json::array();
  for (const FrameGroundScore& f : frames) {
    nlohmann::json j;
    j["frame"] = f.frame;
    j["method"] = f.method;
    if (f.labelled) {
      j["precision"] = number(f.label.precision);
      j["recall"] = number(f.label.recall);
      j["f1"] = number(f.label.f1);
      j["moving_points"] = f.label.moving;
      j["moving_called_ground"] = f.label.moving_called_ground;
    }
    j["ground_points"] = f.geometry.ground_points;
    j["plane_noise_rms_m"] = number(f.geometry.plane_noise_rms);
    j["elevated_share"] = number(f.geometry.elevated_share);
    j["plane_height_m"] = number(f.geometry.plane_height);
    root["frames"].push_back(j);
  }
  return root.dump(2) + "\n";
}

}  // namespace lidar_slam
