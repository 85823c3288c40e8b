#include "lidar_slam/app/compare_backends.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/config/backend_preset.h"
#include "lidar_slam/report/drift_report.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

void check_backends(const std::vector<std::string>& backends, const CompareRequest& request) {
  if (backends.empty()) throw_usage_error("--backends needs at least one back end");
  const std::vector<std::string>& known = backend_preset_names();
  std::set<std::string> seen;
  for (const std::string& b : backends) {
    if (std::find(known.begin(), known.end(), b) == known.end()) {
      throw_usage_error("back end '" + b + "' is not one of lidar_slam, lego_loam");
    }
    if (!seen.insert(b).second) throw_usage_error("back end '" + b + "' is listed twice");
  }
  if (backends.size() > 1 && !request.baseline.empty()) {
    throw_usage_error("--baseline holds one back end's figures: give a single back end with it");
  }
}

const DriftRow* find_row(const CompareOutcome& outcome, const std::string& method) {
  for (const DriftRow& row : outcome.rows) {
    if (row.method == method) return &row;
  }
  return nullptr;
}

std::string report_markdown(const BackendCompareOutcome& out, const CompareRequest& request,
                            const std::string& sequence) {
  std::ostringstream md;
  md << "# compare: " << sequence << ", ground method x back end\n\n"
     << drift_table_markdown(out.rows, false) << "\n"
     << ratio_table_markdown(out.ratios)
     << "Each back end ran as one compare with the config under that back-end preset "
        "(docs/ALGORITHMS.md); its folder holds its table, plots, report and config.yaml. "
        "Rates (Hz) live only in [table.md](table.md), [table.csv](table.csv) and "
        "[table.json](table.json).\n\n";
  for (const auto& [backend, outcome] : out.backends) {
    md << "## " << backend << "\n\n[report](" << backend << "/report.md), [config](" << backend
       << "/config.yaml)\n\n![trajectories](" << backend << "/trajectories.svg)\n\n"
       << "![error over distance](" << backend << "/error_over_distance.svg)\n\n"
       << summarize_gate(outcome.gate);
  }
  md << "## How this was made\n\n`" << request.command_line << "`\n";
  return md.str();
}

/// OUT/table.{md,csv,json} and OUT/report.md; returns the summary's table and file lines.
std::string write_combined(const BackendCompareOutcome& out, const CompareRequest& request,
                           const fs::path& dir) {
  const std::string table = drift_table_markdown(out.rows, true);
  write_text_atomically((dir / "table.md").string(),
                        table + "\n" + ratio_table_markdown(out.ratios));
  write_text_atomically((dir / "table.csv").string(), drift_table_csv(out.rows, true));
  write_text_atomically((dir / "table.json").string(), drift_table_json(out.rows, true));
  const std::string sequence = out.backends.front().second.sequence;
  // report.md is the folder's entry point: written last, so it exists only when all else does.
  write_text_atomically((dir / "report.md").string(), report_markdown(out, request, sequence));
  return table + "\n" + ratio_table_markdown(out.ratios) + "wrote " + request.out_dir +
         "/{table.md, table.csv, table.json, report.md} and " + request.out_dir +
         "/<backend>/ per back end\n";
}

}  // namespace

std::vector<BackendRatio> refined_over_lego(
    const std::vector<std::pair<std::string, CompareOutcome>>& backends) {
  std::vector<BackendRatio> ratios;
  for (const auto& [backend, outcome] : backends) {
    const DriftRow* lego = find_row(outcome, "lego");
    const DriftRow* refined = find_row(outcome, "refined");
    if (lego && refined && lego->drift_pct > 0.0) {
      ratios.push_back({backend, refined->drift_pct / lego->drift_pct});
    }
  }
  return ratios;
}

std::string ratio_table_markdown(const std::vector<BackendRatio>& ratios) {
  if (ratios.empty()) return "";
  std::string md = "| BACK END | REFINED / LEGO (drift %) |\n|---|---:|\n";
  for (const BackendRatio& r : ratios) {
    char value[32];
    std::snprintf(value, sizeof(value), "%.3f", r.refined_over_lego);
    md += "| " + r.backend + " | " + value + " |\n";
  }
  return md + "\n";
}

BackendCompareOutcome run_compare_backends(const Config& config, const CompareRequest& request,
                                           const std::vector<std::string>& backends) {
  check_backends(backends, request);
  BackendCompareOutcome out;
  if (backends.size() == 1) {
    CompareOutcome one = run_compare(with_backend(config, backends[0]), request);
    out.interrupted = one.interrupted_method;
    out.passed = one.gate.passed();
    out.summary = one.summary;
    out.rows = one.rows;
    out.backends.emplace_back(backends[0], std::move(one));
    out.ratios = refined_over_lego(out.backends);
    return out;
  }
  // The whole folder, every back end's included, is written beside --out and swapped in when
  // finished, as a single compare's is.
  StagedFolder staged(request.out_dir, request.force, "table.json", UnfinishedFolder::kDiscard);
  const fs::path dir(staged.dir());
  std::ostringstream summary;
  for (const std::string& backend : backends) {
    CompareRequest sub = request;
    sub.out_dir = (dir / backend).string();
    sub.force = false;  // a fresh folder inside the staged one
    CompareOutcome outcome = run_compare(with_backend(config, backend), sub);
    if (!outcome.interrupted_method.empty()) {
      out.interrupted = backend + "/" + outcome.interrupted_method;
      out.summary = "compare INTERRUPTED during " + out.interrupted +
                    "; no table written, the finished runs are in " + staged.keep_partial() + "/\n";
      out.backends.emplace_back(backend, std::move(outcome));
      return out;
    }
    for (DriftRow row : outcome.rows) {
      row.method = backend + "/" + row.method;
      out.rows.push_back(row);
    }
    out.passed = out.passed && outcome.gate.passed();
    const std::string gate = summarize_gate(outcome.gate);
    if (!gate.empty()) summary << backend << ":\n" << gate;
    out.backends.emplace_back(backend, std::move(outcome));
  }
  out.ratios = refined_over_lego(out.backends);
  summary << write_combined(out, request, dir);
  staged.commit();
  out.summary = summary.str();
  return out;
}

}  // namespace lidar_slam
