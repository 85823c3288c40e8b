#include "lidar_slam/report/drift_report.h"

#include <cstdio>
#include <sstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/fixed_text.h"
#include "lidar_slam/report/svg_plot.h"

namespace lidar_slam {
namespace {

void metrics_section(std::ostringstream& out, const EvalResult& r) {
  out << "| metric | value |\n|---|---:|\n"
      << "| reference distance | " << fixed(r.drift.distance_m, 3) << " m |\n"
      << "| final drift (3-D, 1-sigma) | "
      << with_uncertainty(r.drift.final_drift_m, r.drift_uncertainty.sigma_m, 3) << " m |\n"
      << "| drift | " << with_uncertainty(r.drift.drift_pct, r.drift_uncertainty.sigma_pct, 3)
      << " % |\n"
      << "| horizontal drift | "
      << with_uncertainty(r.drift.horizontal_drift_m, r.drift_uncertainty.horizontal_sigma_m, 3)
      << " m |\n"
      << "| vertical drift | "
      << with_uncertainty(r.drift.vertical_drift_m, r.drift_uncertainty.vertical_sigma_m, 3)
      << " m |\n"
      << "| ATE RMSE / mean / median / max | " << fixed(r.ate.rmse_m, 3) << " / "
      << fixed(r.ate.mean_m, 3) << " / " << fixed(r.ate.median_m, 3) << " / "
      << fixed(r.ate.max_m, 3) << " m |\n"
      << "| RPE per " << fixed(r.rpe.delta_m, 1) << " m (RMSE, " << r.rpe.pairs << " pairs) | "
      << fixed(r.rpe.rmse_m, 3) << " m";
  if (r.rpe.has_rotation) out << ", " << fixed(r.rpe.rotation_rmse_deg, 3) << " deg";
  out << " |\n| KITTI segments (" << r.kitti.segments << ") | " << fixed(r.kitti.translation_pct, 3)
      << " %";
  if (r.kitti.has_rotation) out << ", " << fixed(r.kitti.rotation_deg_per_m, 5) << " deg/m";
  out << " |\n\n";
  if (!r.kitti.note.empty()) out << "KITTI segment metric: " << r.kitti.note << ".\n\n";
  out << "Reference accuracy: " << r.accuracy_note << ".\n\n";
  out << "Drift uncertainty: " << r.drift_uncertainty.note << ".\n\n";
}

void reference_section(std::ostringstream& out, const EvalResult& r) {
  out << "- reference: `" << r.reference_kind << "` from `" << r.reference_file << "`"
      << (r.reference_has_orientation ? " (with orientation)" : " (positions only)") << "\n";
  if (!r.reference_body_note.empty()) out << "- body placement: " << r.reference_body_note << "\n";
  out << "- alignment: `" << align_mode_name(r.alignment.mode) << "`: " << r.alignment.detail
      << " (" << r.alignment.frames_used << " frames)";
  if (r.alignment.mode == AlignMode::kSim3) out << ", scale " << fixed(r.alignment.scale, 5);
  if (r.start_attitude) {
    out << "\n- start attitude: " << start_attitude_text(*r.start_attitude);
    if (r.start_attitude->source == "reference") {
      out << ": taken from the reference's orientation, not estimated";
    } else if (!r.start_attitude->unobservable.empty()) {
      out << "; " << r.start_attitude->constraint;
    }
  }
  out << "\n- frames: " << r.frames.size() << " of " << r.trajectory_frames << " matched, "
      << r.association.unmatched << " unmatched";
  for (const auto& [reason, count] : r.association.reasons) {
    out << "; " << count << " " << reason;
  }
  out << " (clock offset " << fixed(r.association.clock_offset_s, 4) << " s, max gap "
      << fixed(r.association.max_gap_s, 2) << " s)\n\n";
}

void gate_section(std::ostringstream& out, const GateResult& gate) {
  if (!gate.enabled) return;
  out << "## Regression gate: " << (gate.passed() ? "passed" : "REGRESSION") << "\n\n";
  for (const auto& c : gate.checks)
    out << "- " << (c.passed ? "ok: " : "FAIL: ") << c.message << "\n";
  for (const auto& n : gate.notes) out << "- note: " << n << "\n";
  out << "\n";
}

void context_section(std::ostringstream& out, const ReportContext& c) {
  out << "## Run settings\n\n";
  if (!c.command_line.empty()) out << "```\n" << c.command_line << "\n```\n\n";
  for (const auto& [key, value] : c.settings) out << "- " << key << ": " << value << "\n";
  out << "\n## Files\n\n";
  for (const auto& [name, what] : c.files) {
    out << "- [" << name << "](" << name << "): " << what << "\n";
  }
}

}  // namespace

namespace {

/// Method i's line: its palette colour, and a width and dash of its own, widest and solid
/// first, so where methods overlap (KITTI: within centimetres) each still shows round the
/// ones drawn over it.
PlotSeries method_series(const std::string& name, std::size_t i, bool mark_ends) {
  static const char* const kDashes[] = {"", "9,4", "2,3", "12,3,3,3"};
  static const double kWidths[] = {5.0, 3.0, 1.6, 1.2};
  PlotSeries s{name, {}, palette_colour(i), false, mark_ends};
  s.dash = kDashes[i % 4];
  s.width = kWidths[std::min<std::size_t>(i, 3)];
  return s;
}

PlotSeries reference_series(const EvalResult& r) {
  PlotSeries ref{"reference (" + r.reference_kind + ")", {}, "#000000", true, true};
  ref.width = 1.5;
  for (const auto& f : r.frames) {
    ref.points.emplace_back(f.reference.translation().x(), f.reference.translation().y());
  }
  return ref;
}

PlotOptions top_view(const std::string& title) {
  PlotOptions o;
  o.title = title;
  o.x_label = "x / east (m)";
  o.y_label = "y / north (m)";
  o.equal_aspect = true;
  return o;
}

}  // namespace

std::string trajectories_svg(const std::vector<NamedResult>& results, const std::string& title) {
  std::vector<PlotSeries> series;
  if (!results.empty() && results.front().result) {
    series.push_back(reference_series(*results.front().result));
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    PlotSeries s = method_series(results[i].method, i, true);
    for (const auto& f : results[i].result->frames) {
      s.points.emplace_back(f.estimate.translation().x(), f.estimate.translation().y());
    }
    series.push_back(s);
  }
  return render_svg_plot(series, top_view(title));
}

std::string error_over_distance_svg(const std::vector<NamedResult>& results,
                                    const std::string& title) {
  std::vector<PlotSeries> series;
  for (std::size_t i = 0; i < results.size(); ++i) {
    PlotSeries s = method_series(results[i].method, i, false);
    for (const auto& f : results[i].result->frames) {
      s.points.emplace_back(f.distance_m,
                            (f.estimate.translation() - f.reference.translation()).norm());
    }
    series.push_back(s);
  }
  PlotOptions o;
  o.title = title;
  o.x_label = "distance along the reference (m)";
  o.y_label = "position error (m)";
  return render_svg_plot(series, o);
}

std::string error_along_path_svg(const NamedResult& result, const std::string& title) {
  const EvalResult& r = *result.result;
  PlotSeries ref = reference_series(r);
  ref.colour = "#888888";
  PlotSeries s{result.method, {}, "#444444", false, true};
  s.width = 4.0;
  for (const auto& f : r.frames) {
    s.points.emplace_back(f.estimate.translation().x(), f.estimate.translation().y());
    s.values.push_back((f.estimate.translation() - f.reference.translation()).norm());
  }
  PlotOptions o = top_view(title + ": trajectory coloured by its error");
  o.value_label = "3-D position error (m)";
  return render_svg_plot({ref, s}, o);
}

std::string axis_error_svg(const std::vector<NamedResult>& results, const std::string& title) {
  static const char* const kAxes[] = {"x / east", "y / north", "z / up"};
  std::vector<std::string> panels;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<PlotSeries> series;
    for (std::size_t i = 0; i < results.size(); ++i) {
      PlotSeries s = method_series(results[i].method + " " + kAxes[axis], i, false);
      for (const auto& f : results[i].result->frames) {
        const Eigen::Vector3d e = f.estimate.translation() - f.reference.translation();
        s.points.emplace_back(f.distance_m, e[axis]);
      }
      series.push_back(s);
    }
    PlotOptions o;
    o.title = title + ": " + kAxes[axis] + " error (estimate - reference)";
    o.x_label = "distance along the reference (m)";
    o.y_label = std::string(kAxes[axis]) + " error (m)";
    o.height = 330;
    panels.push_back(render_svg_plot(series, o));
  }
  return stack_svg_plots(panels, 900, 330);
}

namespace {

/// The runs' notes, one line each, under the error-over-distance plot.
void run_notes_section(std::ostream& out, const std::vector<NamedResult>& results) {
  bool any = false;
  for (const NamedResult& nr : results) {
    if (nr.run_note.empty()) continue;
    out << "- " << nr.method << ": " << nr.run_note << "\n";
    any = true;
  }
  if (any) out << "\n";
}

}  // namespace

std::string eval_report_markdown(const NamedResult& result, const GateResult& gate,
                                 const ReportContext& context) {
  std::ostringstream out;
  const EvalResult& r = *result.result;
  out << "# " << context.title << "\n\n";
  out << drift_table_markdown({make_drift_row(result.method, r, -1.0)}, false) << "\n";
  reference_section(out, r);
  metrics_section(out, r);
  gate_section(out, gate);
  out << "![trajectories](trajectories.svg)\n\n![error along the path](error_along_path.svg)\n\n"
         "![error over distance](error_over_distance.svg)\n\n![error per axis](axis_error.svg)\n\n";
  context_section(out, context);
  return out.str();
}

std::string compare_report_markdown(const std::vector<NamedResult>& results,
                                    const std::vector<DriftRow>& rows, const GateResult& gate,
                                    const ReportContext& context) {
  std::ostringstream out;
  out << "# " << context.title << "\n\n"
      << drift_table_markdown(rows, false)
      << "\nRates (Hz) are wall-clock figures and live only in [table.md](table.md), "
         "[table.csv](table.csv) and [table.json](table.json); every other file is "
         "byte-identical between runs.\n\n"
      << "![trajectories](trajectories.svg)\n\n![error over distance](error_over_distance.svg)\n\n";
  run_notes_section(out, results);
  out << "![error per axis](axis_error.svg)\n\n";
  gate_section(out, gate);
  for (const auto& nr : results) {
    out << "## " << nr.method << "\n\n![error along the path of " << nr.method << "](" << nr.method
        << "/error_along_path.svg)\n\n";
    reference_section(out, *nr.result);
    metrics_section(out, *nr.result);
  }
  context_section(out, context);
  return out.str();
}

}  // namespace lidar_slam
