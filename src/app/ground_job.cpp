#include "lidar_slam/app/ground_job.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/stopwatch.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"
#include "lidar_slam/frontend/sensor_model.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/labels.h"
#include "lidar_slam/report/ground_metrics.h"
#include "lidar_slam/report/ground_views.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

/// The labels of one frame, checked against its points. Readers drop NaN and origin points,
/// after which per-point labels can no longer be matched: that is an input error.
std::vector<std::uint32_t> frame_labels(const std::string& labels_dir, const std::string& frame,
                                        const Scan& scan) {
  const fs::path path = fs::path(labels_dir) / (fs::path(frame).stem().string() + ".label");
  if (!fs::exists(path)) throw_input_error(path.string(), -1, "no label file for this frame");
  std::vector<std::uint32_t> labels = read_labels(path.string());
  if (labels.size() != scan.points.size()) {
    const std::size_t dropped = scan.dropped_nonfinite + scan.dropped_origin;
    throw_input_error(path.string(), -1,
                      std::to_string(labels.size()) + " labels for " +
                          std::to_string(scan.points.size()) + " points of " + frame +
                          (dropped ? " (the reader dropped " + std::to_string(dropped) +
                                         " NaN/origin points, so labels cannot be matched)"
                                   : ""));
  }
  return labels;
}

/// One method's scores on one frame; on the view frame its PLY and PNG are written into
/// out_dir too (and named in summary.files).
FrameGroundScore score_method(const GroundExtractor& extractor, const RangeImage& image,
                              const std::vector<std::uint32_t>& labels, std::size_t frame,
                              const fs::path& out_dir, GroundSummary& summary) {
  const auto start = std::chrono::steady_clock::now();
  const GroundLabels ground = extractor.extract(image);
  FrameGroundScore score;
  score.milliseconds = ms_since(start);
  score.frame = frame;
  score.method = extractor.name();
  score.labelled = summary.labelled;
  if (summary.labelled) score.label = score_against_labels(image, ground, labels);
  score.geometry = score_geometry(image, ground);
  if (frame == summary.view_frame) {
    const std::vector<CellClass> classes = classify_cells(image, ground, labels);
    const std::string ply = "ground_" + score.method + ".ply";
    const std::string png = "range_image_" + score.method + ".png";
    write_text_atomically(
        (out_dir / ply).string(),
        ground_ply(image, classes, {static_cast<std::uint32_t>(frame), score.method}));
    // Tall enough rows that a 16-beam image is still readable.
    write_text_atomically((out_dir / png).string(),
                          range_image_png(image, classes, std::max(2, 256 / image.rows)));
    summary.files.push_back(ply);
    summary.files.push_back(png);
  }
  return score;
}

/// The tables of summary.methods and summary.frames, named in summary.files.
void write_tables(const fs::path& out_dir, GroundSummary& summary) {
  write_text_atomically((out_dir / "table.csv").string(), ground_table_csv(summary.methods));
  write_text_atomically((out_dir / "table.json").string(),
                        ground_table_json(summary.methods, summary.frames));
  write_text_atomically((out_dir / "frames.csv").string(), ground_frames_csv(summary.frames));
  // table.md is what a reader opens first: written last, it exists only when all else does.
  write_text_atomically((out_dir / "table.md").string(), ground_table_markdown(summary.methods));
  for (const char* name : {"table.md", "table.csv", "table.json", "frames.csv"}) {
    summary.files.push_back(name);
  }
}

}  // namespace

std::vector<std::string> parse_ground_methods(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name != "lego" && name != "refined" && name != "gpf") {
      throw_usage_error("--methods: '" + name + "' is not one of lego, refined, gpf");
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  if (out.empty()) throw_usage_error("--methods: no method given");
  return out;
}

GroundSummary run_ground_job(const Config& configured, const GroundRequest& request) {
  Config config = configured;
  if (request.methods.empty()) throw_usage_error("no ground method to run");
  FrameSourceOptions source_options;
  source_options.scan_period = config.sensor.scan_period;
  source_options.topic = request.topic;
  source_options.stamp = request.stamp;
  const FrameSource source = FrameSource::open(request.input, source_options);
  if (source.size() == 0) throw_input_error(request.input, -1, "no frames in the sequence");
  const std::size_t first = request.first_frame;
  const std::size_t end = std::min(request.end_frame, source.size());
  if (first >= end) {
    throw_usage_error("--frames selects no frame (the sequence has " +
                      std::to_string(source.size()) + ")");
  }
  const ResolvedSensor sensor = resolve_sensor(config.sensor, source, first, end);
  report_sensor(sensor, std::cerr);
  config.sensor = sensor.sensor;
  validate_config(config, request.input);
  GroundSummary summary;
  summary.view_frame = request.view_frame.value_or(first);
  if (summary.view_frame < first || summary.view_frame >= end) {
    throw_usage_error("--frame " + std::to_string(summary.view_frame) +
                      " is outside the scored frames " + std::to_string(first) + ":" +
                      std::to_string(end));
  }
  const std::string labels_dir =
      request.labels_dir.empty() ? source.labels_dir() : request.labels_dir;
  summary.labelled = !labels_dir.empty();
  if (summary.labelled && !fs::is_directory(labels_dir)) {
    throw_input_error(labels_dir, -1, "labels folder not found");
  }

  std::vector<std::unique_ptr<GroundExtractor>> extractors;
  for (const std::string& method : request.methods) {
    extractors.push_back(make_ground_extractor(method, config.ground, config.sensor));
  }
  // Written beside --out and swapped in when whole (common/atomic_file.h).
  StagedFolder staged(request.out_dir, request.force, "table.json", UnfinishedFolder::kDiscard);
  const fs::path out_dir(staged.dir());
  write_text_atomically((out_dir / "config.yaml").string(), dump_config(config));

  for (std::size_t i = first; i < end; ++i) {
    const Scan scan = source.read(i);
    const std::vector<std::uint32_t> labels =
        summary.labelled ? frame_labels(labels_dir, source.paths()[i], scan)
                         : std::vector<std::uint32_t>{};
    const RangeImage image = project_scan(scan, config.sensor);
    for (const auto& extractor : extractors) {
      summary.frames.push_back(score_method(*extractor, image, labels, i, out_dir, summary));
    }
    if (request.progress) request.progress(i - first + 1, end - first);
  }

  summary.methods = summarize_ground(summary.frames);
  write_tables(out_dir, summary);
  staged.commit();
  return summary;
}

}  // namespace lidar_slam
