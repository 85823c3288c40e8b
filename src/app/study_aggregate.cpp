#include "lidar_slam/app/study_aggregate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lidar_slam/app/eval_job.h"
#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/fixed_text.h"
#include "lidar_slam/eval/drift_table.h"
#include "lidar_slam/io/trajectory_io.h"
#include "lidar_slam/report/drift_report.h"
#include "lidar_slam/report/svg_plot.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

/// "lego" without a grid, "lego [mapping.keyframe_distance=0.3]" with one.
std::string row_label(const StudyCell& c) {
  return c.point == "base" ? c.method : c.method + " [" + c.point + "]";
}

/// One scored cell.
struct Scored {
  std::string label;
  EvalResult result;
};

void check_run_complete(const StudyCell& c) {
  const fs::path run_json = fs::path(c.dir) / "run" / "run.json";
  std::ifstream in(run_json);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("complete", false) != true) {
    throw_input_error(run_json.string(), -1,
                      "cell " + c.id + " has no complete run: run the study (or its cell) first");
  }
}

/// The same calls as `lidar_slam eval --config CELL/config.yaml --trajectory ...`.
Scored score_cell(const StudyCell& c) {
  check_run_complete(c);
  const Config config = load_config(c.config_path);
  EvalSettings settings = eval_settings(config);
  ReferenceRequest request;
  request.gps = c.reference.gps;
  request.gt_poses = c.reference.gt_poses;
  request.gt_times = c.reference.gt_times;
  const Reference reference = load_reference(config, request, settings);
  const std::string trajectory_file = (fs::path(c.dir) / "run" / "trajectory.tum").string();
  const Trajectory trajectory = read_trajectory(trajectory_file);
  if (trajectory.empty()) throw_input_error(trajectory_file, -1, "the trajectory has no pose");
  return {row_label(c), evaluate(trajectory, reference, settings)};
}

struct SequenceResults {
  std::string name;
  std::vector<Scored> scored;
  std::vector<DriftRow> rows;
};

void write_sequence(const SequenceResults& s, const fs::path& out) {
  const fs::path dir = out / s.name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw_input_error(dir.string(), -1, "cannot create the folder: " + ec.message());
  std::vector<NamedResult> named;
  for (const Scored& r : s.scored) named.push_back({r.label, &r.result, {}});
  const std::string title = "study: " + s.name;
  // Without the wall-clock column: the cells' rates depend on the machine's load.
  write_text_atomically((dir / "table.md").string(), drift_table_markdown(s.rows, false));
  write_text_atomically((dir / "table.csv").string(), drift_table_csv(s.rows, false));
  write_text_atomically((dir / "table.json").string(), drift_table_json(s.rows, false));
  write_text_atomically((dir / "trajectories.svg").string(), trajectories_svg(named, title));
  write_text_atomically((dir / "error_over_distance.svg").string(),
                        error_over_distance_svg(named, title));
}

/// Drift % of one label over the sequences, with its wins.
struct LabelSummary {
  std::string label;
  std::vector<double> drifts;  ///< finite drift % per sequence where it was scored
  std::size_t unscored = 0;    ///< sequences where the drift is not a number
  std::size_t wins = 0;        ///< sequences where it had the lowest drift (ties all win)
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<LabelSummary> summarise(const std::vector<SequenceResults>& seqs) {
  std::vector<LabelSummary> out;
  for (const DriftRow& r : seqs.front().rows) out.push_back({r.method, {}, 0, 0});
  for (const SequenceResults& s : seqs) {
    double best = INFINITY;
    for (const DriftRow& r : s.rows) {
      if (std::isfinite(r.drift_pct)) best = std::min(best, r.drift_pct);
    }
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const double d = s.rows[i].drift_pct;
      if (!std::isfinite(d)) {
        ++out[i].unscored;
        continue;
      }
      out[i].drifts.push_back(d);
      if (d == best) ++out[i].wins;
    }
  }
  return out;
}

std::string summary_markdown(const std::vector<LabelSummary>& sums, std::size_t sequences) {
  std::ostringstream md;
  md << "| METHOD | sequences | mean drift (%) | median drift (%) | worst drift (%) | wins |\n"
     << "|---|---:|---:|---:|---:|---:|\n";
  for (const LabelSummary& s : sums) {
    double sum = 0.0;
    for (double d : s.drifts) sum += d;
    const double mean = s.drifts.empty() ? NAN : sum / static_cast<double>(s.drifts.size());
    const double worst =
        s.drifts.empty() ? NAN : *std::max_element(s.drifts.begin(), s.drifts.end());
    md << "| " << s.label << " | " << s.drifts.size() << "/" << sequences << " | " << fixed(mean, 3)
       << " | " << fixed(median(s.drifts), 3) << " | " << fixed(worst, 3) << " | " << s.wins << "/"
       << sequences << " |\n";
  }
  return md.str();
}

std::string summary_csv(const std::vector<LabelSummary>& sums, std::size_t sequences) {
  std::ostringstream csv;
  csv << "method,sequences_scored,sequences,mean_drift_pct,median_drift_pct,worst_drift_pct,"
         "wins\n";
  for (const LabelSummary& s : sums) {
    double sum = 0.0;
    for (double d : s.drifts) sum += d;
    const bool none = s.drifts.empty();
    csv << s.label << "," << s.drifts.size() << "," << sequences << ","
        << (none ? "" : fixed(sum / static_cast<double>(s.drifts.size()), 3)) << ","
        << (none ? "" : fixed(median(s.drifts), 3)) << ","
        << (none ? "" : fixed(*std::max_element(s.drifts.begin(), s.drifts.end()), 3)) << ","
        << s.wins << "\n";
  }
  return csv.str();
}

std::string drift_plot(const std::vector<SequenceResults>& seqs) {
  std::vector<PlotSeries> series;
  for (std::size_t i = 0; i < seqs.front().rows.size(); ++i) {
    PlotSeries s;
    s.name = seqs.front().rows[i].method;
    s.colour = palette_colour(i + 1);
    for (std::size_t k = 0; k < seqs.size(); ++k) {
      const double d = seqs[k].rows[i].drift_pct;
      if (std::isfinite(d)) s.points.emplace_back(static_cast<double>(k + 1), d);
    }
    series.push_back(std::move(s));
  }
  PlotOptions o;
  o.title = "final drift per sequence";
  o.x_label = "sequence (1 = first in the manifest; see report.md)";
  o.y_label = "final drift (% of distance)";
  return render_svg_plot(series, o);
}

std::string report_markdown(const StudyManifest& m, const std::vector<SequenceResults>& seqs,
                            const std::string& summary_md) {
  std::ostringstream md;
  md << "# study: " << fs::path(m.file).filename().string() << "\n\n"
     << "Every cell is `lidar_slam run` then `lidar_slam eval` with the cell's resolved config "
        "(cells/<sequence>/<grid point>/<method>/config.yaml); the tables score each cell's "
        "trajectory.tum against the sequence's reference with that config, the same calls as "
        "`eval`. Drift is the final position error as a percentage of the reference path "
        "length after the config's alignment (docs/EVALUATION.md). Rates are left out: they "
        "depend on the machine's load, so these files are the same wherever the cells ran.\n\n"
     << "## Summary across " << seqs.size() << " sequences\n\n"
     << summary_md
     << "\nA win is the lowest final drift of a sequence (ties all win); a drift that is not a "
        "number is left out of mean, median and worst and shows in the sequences column.\n"
     << "![drift per sequence](drift_by_sequence.svg)\n\n";
  for (std::size_t k = 0; k < seqs.size(); ++k) {
    const StudySequence& s = m.sequences[k];
    md << "## " << k + 1 << ". " << s.name << "\n\n"
       << "- input: " << (s.simulate.empty() ? s.input : "simulated from " + s.simulate) << "\n"
       << "- config: " << s.config << "\n"
       << "- frames: " << (s.frames.empty() ? "all" : s.frames) << "\n"
       << "- reference: "
       << (!s.reference.gps.empty()       ? "gps " + s.reference.gps
           : s.reference.gt_poses.empty() ? std::string("gt_poses poses.tum (simulated)")
                                          : "gt_poses " + s.reference.gt_poses)
       << (s.reference.kind.empty() ? "" : " (" + s.reference.kind + ")") << "\n\n"
       << drift_table_markdown(seqs[k].rows, false) << "\n"
       << "[table.csv](" << s.name << "/table.csv), ![trajectories](" << s.name
       << "/trajectories.svg) ![error over distance](" << s.name << "/error_over_distance.svg)\n\n";
  }
  return md.str();
}

}  // namespace

std::string aggregate_study(const StudyManifest& manifest, const std::string& cells_dir,
                            const std::string& out_dir) {
  const StudyPlan plan = plan_study(manifest, cells_dir);
  std::vector<SequenceResults> seqs;
  for (const StudySequence& s : manifest.sequences) seqs.push_back({s.name, {}, {}});
  for (const StudyCell& c : plan.cells) {
    auto it = std::find_if(seqs.begin(), seqs.end(),
                           [&](const SequenceResults& r) { return r.name == c.sequence; });
    it->scored.push_back(score_cell(c));
    const Scored& scored = it->scored.back();
    it->rows.push_back(make_drift_row(scored.label, scored.result, -1.0));
  }
  const fs::path out(out_dir);
  for (const SequenceResults& s : seqs) write_sequence(s, out);
  const auto sums = summarise(seqs);
  const std::string summary_md = summary_markdown(sums, seqs.size());
  write_text_atomically((out / "summary.md").string(), summary_md);
  write_text_atomically((out / "summary.csv").string(), summary_csv(sums, seqs.size()));
  write_text_atomically((out / "drift_by_sequence.svg").string(), drift_plot(seqs));
  // report.md last: the folder's entry point exists only when everything else does.
  write_text_atomically((out / "report.md").string(), report_markdown(manifest, seqs, summary_md));
  return "study aggregate: " + std::to_string(plan.cells.size()) + " cells over " +
         std::to_string(seqs.size()) + " sequences\n" + summary_md + "wrote " + out_dir +
         "/{report.md, summary.md, summary.csv, drift_by_sequence.svg, <sequence>/table.md, "
         "table.csv, table.json, trajectories.svg, error_over_distance.svg}\n";
}

}  // namespace lidar_slam
