#include "lidar_slam/app/compare_job.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lidar_slam/app/stop_signal.h"
#include "lidar_slam/app/task_arena.h"
#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/fixed_text.h"
#include "lidar_slam/eval/reference_export.h"
#include "lidar_slam/eval/result_json.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

std::string frames_text(const CompareRequest& r) {
  if (r.first_frame == 0 && r.end_frame == std::numeric_limits<std::size_t>::max()) return "all";
  return std::to_string(r.first_frame) + ":" +
         (r.end_frame == std::numeric_limits<std::size_t>::max() ? std::string()
                                                                 : std::to_string(r.end_frame));
}

void check_methods(const std::vector<std::string>& methods) {
  if (methods.empty()) throw_usage_error("--methods needs at least one method");
  std::set<std::string> seen;
  for (const auto& m : methods) {
    if (m != "lego" && m != "refined" && m != "gpf") {
      throw_usage_error("method '" + m + "' is not one of lego, refined, gpf");
    }
    if (!seen.insert(m).second) throw_usage_error("method '" + m + "' is listed twice");
  }
}

/// compare.json says whether the folder is a finished comparison: written with "complete":
/// false before the first run and replaced only once everything else is written. An
/// interrupted compare keeps it false and names the methods that finished and the one cut
/// short (its run.json says how far it got).
void write_compare_json(const fs::path& dir, const CompareRequest& request,
                        const CompareOutcome& out, bool complete) {
  nlohmann::json finished = nlohmann::json::array();
  for (const MethodRun& m : out.runs) finished.push_back(m.method);
  const nlohmann::json j = {
      {"complete", complete},
      {"sequence", out.sequence},
      {"methods", request.methods},
      {"finished", finished},
      {"interrupted",
       out.interrupted_method.empty() ? nlohmann::json() : nlohmann::json(out.interrupted_method)},
      {"command_line", request.command_line}};
  write_text_atomically((dir / "compare.json").string(), j.dump(2) + "\n");
}

RunRequest method_run(const CompareRequest& request, const fs::path& dir,
                      const std::string& method) {
  RunRequest run;
  run.input = request.input;
  run.out_dir = (dir / method).string();
  run.ground_method = method;
  run.times_file = request.times_file;
  run.topic = request.topic;
  run.stamp = request.stamp;
  run.first_frame = request.first_frame;
  run.end_frame = request.end_frame;
  run.stride = request.stride;
  run.force = request.force;
  run.quiet = request.quiet || request.jobs > 1;  // one progress bar per terminal line
  run.jobs = 0;  // compare's arena: --jobs caps the methods and their frame pipelines together
  run.command_line = request.command_line;
  return run;
}

/// The methods' runs as tasks of the caller's task arena, whose threads each run's frame
/// pipeline uses too (app/task_arena.h): with more threads than methods left, a run's
/// frames take the spare ones. The pipeline keeps its scratch state per run or thread_local
/// and touches no other shared state; results by method, so the evaluation and every file
/// after it are the bytes of a sequential compare. A run a stop signal prevented from
/// starting stays empty; the first error, in method order, is rethrown.
std::vector<std::optional<RunSummary>> run_methods_in_parallel(const Config& config,
                                                               const CompareRequest& request,
                                                               const fs::path& dir,
                                                               const StopOnSignal& stop) {
  const std::size_t n = request.methods.size();
  std::vector<std::optional<RunSummary>> out(n);
  std::vector<std::exception_ptr> errors(n);
  // One task a method (simple_partitioner, grain 1), so an idle thread can take any of them.
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i < range.end() && !stop.requested(); ++i) {
          try {
            out[i] = run_slam(config, method_run(request, dir, request.methods[i]));
          } catch (...) {
            errors[i] = std::current_exception();
          }
        }
      },
      tbb::simple_partitioner());
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return out;
}

std::string interrupted_summary(const std::string& partial_dir, const CompareOutcome& out) {
  std::string done;
  for (const MethodRun& m : out.runs) done += (done.empty() ? "" : ", ") + m.method;
  return "compare INTERRUPTED during " + out.interrupted_method +
         " (finished: " + (done.empty() ? "none" : done) + "); no table written, " + partial_dir +
         "/compare.json says \"complete\": false\n";
}

}  // namespace

std::string sequence_name(const std::string& input) {
  fs::path p = fs::path(input).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

CompareOutcome run_compare(const Config& config, const CompareRequest& request) {
  if (request.input.empty()) throw_usage_error("--input SEQ is required");
  if (request.out_dir.empty()) throw_usage_error("--out DIR is required");
  check_methods(request.methods);
  EvalSettings settings = eval_settings(config);
  ReferenceRequest ref_request = request.reference;
  ref_request.calib_search.push_back(request.input);
  const Reference reference = load_reference(config, ref_request, settings);
  // Fail on a bad baseline before the expensive runs, not after.
  std::optional<Baseline> baseline;
  if (!request.baseline.empty()) baseline = load_baseline(request.baseline);
  CompareOutcome out;
  out.sequence = request.sequence.empty() ? sequence_name(request.input) : request.sequence;
  if (baseline) check_drift({}, std::nullopt, &*baseline, out.sequence);  // throws if unknown
  // Held over all runs: a Ctrl-C during one run also stops the runs after it.
  StopOnSignal stop;
  // The whole folder, runs included, is written beside --out and swapped in when finished.
  StagedFolder staged(request.out_dir, request.force, "compare.json", UnfinishedFolder::kKeepIfNew);
  const fs::path dir(staged.dir());
  write_compare_json(dir, request, out, false);
  std::ostringstream summary;
  const std::size_t threads = std::max<std::size_t>(request.jobs, 1);
  std::vector<std::optional<RunSummary>> summaries =
      request.jobs > 1
          ? in_task_arena(threads,
                          [&] { return run_methods_in_parallel(config, request, dir, stop); })
          : std::vector<std::optional<RunSummary>>(request.methods.size());
  for (std::size_t i = 0; i < request.methods.size(); ++i) {
    const std::string& method = request.methods[i];
    if (request.jobs <= 1 && !stop.requested()) {
      summaries[i] =
          in_task_arena(1, [&] { return run_slam(config, method_run(request, dir, method)); });
    }
    if (!summaries[i] || !summaries[i]->complete || stop.requested()) {
      out.interrupted_method = method;
      break;
    }
    const RunSummary& s = *summaries[i];
    MethodRun m;
    m.method = method;
    m.hz = s.hz;
    m.frames = s.frames;
    m.status = s.status;
    m.moving_note = s.moving_note;
    m.result = evaluate(s.trajectory, reference, settings);
    out.runs.push_back(std::move(m));
  }
  if (!out.interrupted_method.empty()) {
    write_compare_json(dir, request, out, false);
    out.summary = interrupted_summary(staged.keep_partial(), out);
    return out;
  }

  std::vector<MethodDrift> drifts;
  std::vector<NamedResult> named;
  for (const MethodRun& m : out.runs) {
    // A degraded or lost run keeps its row, marked, so its figure is not read as a good one.
    const std::string label = m.status == "ok" ? m.method : m.method + " (" + m.status + ")";
    out.rows.push_back(make_drift_row(label, m.result, m.hz));
    drifts.push_back({m.method, m.result.drift.drift_pct});
    named.push_back({m.method, &m.result, m.moving_note});
  }
  out.gate = check_drift(drifts, request.max_drift_pct, baseline ? &*baseline : nullptr,
                         baseline ? out.sequence : std::string());

  const std::string title = "compare: " + out.sequence;
  for (const NamedResult& nr : named) {
    const GateResult own =
        check_drift({{nr.method, nr.result->drift.drift_pct}}, request.max_drift_pct,
                    baseline ? &*baseline : nullptr, baseline ? out.sequence : std::string());
    write_result_files((dir / nr.method).string(), nr, own, title + " / " + nr.method);
  }
  write_text_atomically((dir / "table.md").string(), drift_table_markdown(out.rows, true));
  write_text_atomically((dir / "table.csv").string(), drift_table_csv(out.rows, true));
  write_text_atomically((dir / "table.json").string(), drift_table_json(out.rows, true));
  write_text_atomically((dir / "trajectories.svg").string(), trajectories_svg(named, title));
  write_text_atomically((dir / "error_over_distance.svg").string(),
                        error_over_distance_svg(named, title));
  write_text_atomically((dir / "axis_error.svg").string(), axis_error_svg(named, title));

  ReportContext ctx;
  ctx.title = title;
  ctx.command_line = request.command_line;
  std::string methods;
  for (const auto& m : request.methods) methods += (methods.empty() ? "" : ", ") + m;
  ctx.settings = {{"input", request.input},
                  {"frames", frames_text(request)},
                  {"config", request.config_file.empty() ? "defaults" : request.config_file},
                  {"methods (ground.method per run, everything else shared)", methods},
                  {"reference", reference.kind + " from " + reference.file},
                  {"eval.align", config.eval.align},
                  {"eval.first_metres", fixed(config.eval.first_metres, 1) + " m"},
                  {"eval.max_gap_s", fixed(config.eval.max_gap_s, 3) + " s"},
                  {"eval.clock_offset_s", fixed(config.eval.clock_offset_s, 4) + " s"}};
  ctx.files = {{"table.md", "the drift table with rates (Hz, wall clock)"},
               {"table.csv", "the same, CSV"},
               {"table.json", "the same, JSON"},
               {"trajectories.svg", "top view: reference and every method, start and end marked"},
               {"error_over_distance.svg", "position error of every method over distance"},
               {"axis_error.svg", "x, y and z error of every method over distance"}};
  for (const auto& m : request.methods) {
    ctx.files.emplace_back(m + "/result.json", "metrics of " + m + " (per-frame errors in " + m +
                                                   "/errors.csv, the run's files beside them)");
  }
  write_text_atomically((dir / "config.yaml").string(), dump_config(config));
  write_compare_json(dir, request, out, true);
  // report.md is the folder's entry point: written last, so it exists only when all else does.
  write_text_atomically((dir / "report.md").string(),
                        compare_report_markdown(named, out.rows, out.gate, ctx));
  staged.commit();
  if (!request.export_reference.empty()) {
    // Every method ran on the same frames; the first one's matches stand for all.
    write_text_atomically(
        request.export_reference,
        reference_export_tum(summaries.front()->trajectory, out.runs.front().result));
  }

  summary << drift_table_markdown(out.rows, true) << "\n";
  for (const MethodRun& m : out.runs) summary << summarize(m.method, m.result);
  summary << summarize_gate(out.gate) << "wrote " << request.out_dir
          << "/{table.md, table.csv, table.json, trajectories.svg, error_over_distance.svg, "
             "report.md, config.yaml}\n";
  if (!request.export_reference.empty()) {
    summary << "wrote the reference as associated with " << out.runs.front().method << " ("
            << out.runs.front().result.frames.size() << " poses, TUM) to "
            << request.export_reference << "\n";
  }
  out.summary = summary.str();
  return out;
}

}  // namespace lidar_slam
