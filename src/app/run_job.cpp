#include "lidar_slam/app/run_job.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lidar_slam/app/frame_pipeline.h"
#include "lidar_slam/app/progress.h"
#include "lidar_slam/app/stop_signal.h"
#include "lidar_slam/app/task_arena.h"
#include "lidar_slam/backend/pipeline.h"
#include "lidar_slam/backend/track_health.h"
#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/stopwatch.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/frontend/sensor_model.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "lidar_slam/io/trajectory_io.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct StageStats {
  double sum = 0.0;
  double max = 0.0;
  std::size_t count = 0;
  void add(double ms) {
    sum += ms;
    max = std::max(max, ms);
    ++count;
  }
  nlohmann::json json() const {
    return {{"mean", count == 0 ? 0.0 : sum / static_cast<double>(count)}, {"max", max}};
  }
};

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

double path_length(const Trajectory& t) {
  double length = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    length += (t[i].pose.translation() - t[i - 1].pose.translation()).norm();
  }
  return length;
}

struct FeatureTotals {
  double sharp = 0, less_sharp = 0, flat = 0, less_flat = 0, outliers = 0;
  void add(const Features& f) {
    sharp += static_cast<double>(f.sharp.size());
    less_sharp += static_cast<double>(f.less_sharp.size());
    flat += static_cast<double>(f.flat.size());
    less_flat += static_cast<double>(f.less_flat.size());
    outliers += static_cast<double>(f.outliers.size());
  }
  nlohmann::json mean(std::size_t frames) const {
    const double n = frames == 0 ? 1.0 : static_cast<double>(frames);
    return {{"sharp", sharp / n},
            {"less_sharp", less_sharp / n},
            {"flat", flat / n},
            {"less_flat", less_flat / n},
            {"outliers", outliers / n}};
  }
};

struct RunState {
  ResolvedSensor sensor;
  Trajectory trajectory;
  std::map<std::string, StageStats> stages;
  FeatureTotals features;
  std::size_t degenerate = 0;
  std::size_t skipped = 0;
  std::size_t mapped = 0;
  /// Per frame, the share of its non-ground feature points dropped as moving.
  std::vector<double> moving_share;
  TrackHealth health;
};

/// The back end's estimate of one frame and the stage times of its front end, in the state.
void add_frame(const FrameWork& w, double stamp, const FrameEstimate& e, RunState& state) {
  const FrontEndResult& fe = *w.result;
  state.stages["read"].add(w.read_ms);
  state.stages["projection"].add(fe.timings.projection_ms);
  state.stages["ground"].add(fe.timings.ground_ms);
  state.stages["segmentation"].add(fe.timings.segmentation_ms);
  state.stages["features"].add(fe.timings.features_ms);
  state.stages["odometry"].add(e.odometry_ms);
  state.stages["mapping"].add(e.mapping_ms);
  state.features.add(fe.features);
  state.degenerate += e.degenerate ? 1 : 0;
  state.skipped += e.skipped ? 1 : 0;
  state.mapped += e.mapped ? 1 : 0;
  state.moving_share.push_back(e.moving_share);
  state.health.add(w.index, stamp, e);
  state.trajectory.push_back({stamp, e.pose});
}

/// The run's health: status, the degraded frames by cause, where the track was lost.
nlohmann::json health_json(const TrackHealth& h) {
  nlohmann::json causes = nlohmann::json::object();
  for (std::size_t k = 0; k < static_cast<std::size_t>(FrameCause::kCount); ++k) {
    const auto cause = static_cast<FrameCause>(k);
    causes[cause_name(cause)] = h.count(cause);
  }
  nlohmann::json out = {{"status", h.status()},
                        {"degraded_frames", h.degraded_frames()},
                        {"degraded_share_limit", kDegradedShare},
                        {"odometry_failed_frames", h.odometry_failed_frames()},
                        {"odometry_failed_share_limit", kOdometryFailedShare},
                        {"degenerate_share_limit", kDegenerateShare},
                        {"map_degenerate_share_limit", kMapDegenerateShare},
                        {"mostly_moving_share", kMostlyMovingShare},
                        {"causes", causes}};
  out["lost"] = h.lost() ? nlohmann::json{{"frame", h.lost_frame()}, {"reason", h.lost_reason()}}
                         : nlohmann::json(nullptr);
  return out;
}

/// One line when the run is not ok; empty otherwise.
std::string health_warning(const TrackHealth& h) {
  if (h.status() == "ok") return {};
  std::string line = "warning: " + h.status() + " run: of " + std::to_string(h.frames()) +
                     " frames " + std::to_string(h.degraded_frames()) + " degraded, " +
                     std::to_string(h.odometry_failed_frames()) + " with failed odometry (" +
                     h.causes_text() + ")";
  if (h.lost())
    line += "; track lost at frame " + std::to_string(h.lost_frame()) + ": " + h.lost_reason();
  return line;
}

/// The share of each frame's non-ground feature points dropped as moving with the vehicle:
/// the mean, the largest and the frames past kMostlyMovingShare.
std::string moving_note(const std::vector<double>& shares, bool filtering, std::size_t first) {
  if (!filtering) return "moving-point filter off (moving.enabled), no point dropped as moving";
  double sum = 0.0;
  std::size_t worst = 0;
  std::size_t mostly = 0;
  for (std::size_t i = 0; i < shares.size(); ++i) {
    sum += shares[i];
    if (shares[i] > shares[worst]) worst = i;
    mostly += shares[i] > kMostlyMovingShare ? 1 : 0;
  }
  if (shares.empty()) return "no frame";
  char text[200];
  std::snprintf(text, sizeof text,
                "%.1f %% of the non-ground feature points dropped as moving per frame on average, "
                "most %.1f %% (frame %zu); %zu of %zu frames over %.0f %%",
                100.0 * sum / static_cast<double>(shares.size()), 100.0 * shares[worst],
                first + worst, mostly, shares.size(), 100.0 * kMostlyMovingShare);
  return text;
}

/// What the run took the sensor to be, where each value came from, and what the data showed.
nlohmann::json sensor_json(const ResolvedSensor& r) {
  const std::vector<double> table = elevation_table(r.sensor);
  nlohmann::json found = {{"scans", r.found.scans},     {"returns", r.found.returns},
                          {"rows", r.found.rows},       {"rows_from", r.found.rows_from},
                          {"columns", r.found.columns}, {"azimuth_steps", r.found.azimuth_steps}};
  if (r.found.azimuth_steps > 0) found["azimuth_step_deg"] = r.found.azimuth_step_deg;
  return {{"rows", r.sensor.rows},
          {"rows_source", r.rows_source},
          {"columns", r.sensor.columns},
          {"columns_source", r.columns_source},
          {"elevations_deg", table},
          {"elevation_source", r.elevation_source},
          {"found", found},
          {"warnings", r.warnings}};
}

nlohmann::json run_json(const RunRequest& request, const FrameSource& source, const RunState& state,
                        const SlamPipeline& pipeline, const RunSummary& summary, std::size_t first,
                        std::size_t end) {
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, stats] : state.stages) stages[name] = stats.json();
  nlohmann::json out = {
      {"complete", summary.complete},
      {"frames", summary.frames},
      {"frames_requested", end - first},
      {"first_frame", first},
      {"stride", source.stride()},
      {"input", request.input},
      {"time_source", source.time_source()},
      {"ground_method", summary.ground_method},
      {"command_line", request.command_line},
      {"seconds", summary.seconds},
      {"hz", summary.hz},
      {"stage_ms", stages},
      {"features_mean", state.features.mean(summary.frames)},
      {"degenerate_frames", summary.degenerate_frames},
      {"skipped_frames", summary.skipped_frames},
      {"mapped_frames", state.mapped},
      {"keyframes", pipeline.map().keyframe_count()},
      {"path_length_m", summary.path_length_m},
      {"peak_rss_mb", peak_rss_mb()},
      {"sensor", sensor_json(state.sensor)},
      {"moving_share_per_frame", state.moving_share},
      {"moving_note", summary.moving_note},
  };
  out.update(health_json(state.health));
  return out;
}

/// run.json first says "complete": false; only the last write of a finished run replaces it.
/// A run that dies or fails to write its results thus leaves a folder marked incomplete, and
/// an unwritable folder is found before the frames are processed, not after.
void mark_incomplete(const fs::path& dir, const RunRequest& request, const FrameSource& source,
                     const ResolvedSensor& sensor, const SlamPipeline& pipeline,
                     const RunSummary& summary, std::size_t first, std::size_t end) {
  RunSummary started = summary;
  started.complete = false;
  RunState nothing_yet;
  nothing_yet.sensor = sensor;
  write_text_atomically(
      (dir / "run.json").string(),
      run_json(request, source, nothing_yet, pipeline, started, first, end).dump(2) + "\n");
}

void write_outputs(const fs::path& dir, const Config& config, const RunRequest& request,
                   const FrameSource& source, const RunState& state, const SlamPipeline& pipeline,
                   const RunSummary& summary, std::size_t first, std::size_t end) {
  write_file_atomically((dir / "trajectory.tum").string(),
                        [&](const std::string& p) { write_tum(p, state.trajectory); });
  write_file_atomically((dir / "trajectory.kitti").string(),
                        [&](const std::string& p) { write_kitti_poses(p, state.trajectory); });
  write_file_atomically((dir / "times.txt").string(),
                        [&](const std::string& p) { write_times(p, state.trajectory); });
  write_text_atomically((dir / "config.yaml").string(), dump_config(config));
  if (request.save_map) {
    std::vector<Point> points;
    for (const Eigen::Vector3f& p : pipeline.map().whole_map(config.mapping.surf_leaf)) {
      Point q;
      q.x = p.x();
      q.y = p.y();
      q.z = p.z();
      points.push_back(q);
    }
    write_file_atomically((dir / "map.pcd").string(),
                          [&](const std::string& p) { write_pcd(p, points); });
  }
  write_text_atomically(
      (dir / "run.json").string(),
      run_json(request, source, state, pipeline, summary, first, end).dump(2) + "\n");
}

/// A finished (or stopped) run's figures, `seconds` of wall time over frames [first, end).
void summarize(const RunState& state, bool moving_filter, std::size_t first, std::size_t end,
               double seconds, RunSummary& summary) {
  summary.frames = state.trajectory.size();
  summary.seconds = seconds;
  summary.hz = seconds > 0 ? static_cast<double>(summary.frames) / seconds : 0.0;
  summary.path_length_m = path_length(state.trajectory);
  summary.degenerate_frames = state.degenerate;
  summary.skipped_frames = state.skipped;
  summary.complete = summary.frames == end - first;
  summary.status = state.health.status();
  summary.degradation = state.health.causes_text();
  summary.moving_note = moving_note(state.moving_share, moving_filter, first);
}

/// The request's sequence, with at least one frame and one in --frames.
FrameSource open_source(const Config& config, const RunRequest& request) {
  FrameSourceOptions options;
  options.times_file = request.times_file;
  options.scan_period = config.sensor.scan_period;
  options.stride = request.stride;
  options.topic = request.topic;
  options.stamp = request.stamp;
  FrameSource source = FrameSource::open(request.input, options);
  if (source.size() == 0) throw Error(ErrorKind::kInput, "no frames in " + request.input);
  if (request.first_frame >= std::min(request.end_frame, source.size())) {
    throw_usage_error("--frames selects no frame (the sequence has " +
                      std::to_string(source.size()) + ")");
  }
  return source;
}

}  // namespace

RunSummary run_slam(const Config& base_config, const RunRequest& request) {
  Config config = base_config;
  if (!request.ground_method.empty()) config.ground.method = request.ground_method;
  validate_config(config, "--ground");

  const FrameSource source = open_source(config, request);
  const std::size_t first = request.first_frame;
  const std::size_t end = std::min(request.end_frame, source.size());
  // Written beside --out and swapped in when finished: an earlier result stays whole until
  // then, and a stopped or failed run over it leaves it as it was.
  StagedFolder staged(request.out_dir, request.force, "run.json", UnfinishedFolder::kKeepIfNew);
  const fs::path dir(staged.dir());

  RunState state;
  state.sensor = resolve_sensor(config.sensor, source, first, end);
  report_sensor(state.sensor, std::cerr);
  if (!source.note().empty()) std::cerr << "warning: " << source.note() << "\n";
  config.sensor = state.sensor.sensor;
  validate_config(config, request.input);
  const FrontEnd front_end(config);
  SlamPipeline pipeline(config);
  RunSummary summary;
  summary.out_dir = request.out_dir;
  summary.ground_method = config.ground.method;
  mark_incomplete(dir, request, source, state.sensor, pipeline, summary, first, end);

  StopOnSignal stop;
  ProgressBar progress(request.quiet ? nullptr : &std::cerr, end - first, config.ground.method);
  const auto run_start = Clock::now();
  try {
    in_task_arena(request.jobs, [&] {
      for_each_frame(
          source, first, end, front_end, [&] { return stop.requested(); },
          [&](const FrameWork& w) {
            add_frame(w, source.stamps()[w.index], pipeline.process(w.result->features), state);
            progress.update(state.trajectory.size());
          });
    });
  } catch (const Error&) {
    // Keep what was done (marked incomplete) before reporting the bad frame.
    summary.frames = state.trajectory.size();
    if (!state.trajectory.empty()) {
      write_outputs(dir, config, request, source, state, pipeline, summary, first, end);
    }
    throw;
  }
  progress.finish(state.trajectory.size());

  summarize(state, config.moving.enabled, first, end,
            std::chrono::duration<double>(Clock::now() - run_start).count(), summary);
  const std::string warning = health_warning(state.health);
  if (!warning.empty()) std::cerr << warning << "\n";
  write_outputs(dir, config, request, source, state, pipeline, summary, first, end);
  if (summary.complete) {
    staged.commit();
  } else {
    summary.out_dir = staged.keep_partial();
  }
  summary.trajectory = std::move(state.trajectory);
  return summary;
}

}  // namespace lidar_slam
