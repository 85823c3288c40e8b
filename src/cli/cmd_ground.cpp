#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "commands.h"
#include "config_arg.h"
#include "json_output.h"
#include "lidar_slam/app/ground_job.h"
#include "lidar_slam/app/progress.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/frame_range.h"
#include "lidar_slam/config/config.h"
#include "recording_args.h"

namespace lidar_slam::cli {
namespace {

struct GroundArgs {
  std::string config;
  std::string methods = "lego,refined,gpf";
  std::string frames;
  std::size_t frame = 0;
  CLI::Option* frame_option = nullptr;
  bool quiet = false;
  bool json = false;  ///< print table.json on stdout instead of the table
  GroundRequest request;
};

}  // namespace

Action add_ground_command(CLI::App& app) {
  auto a = std::make_shared<GroundArgs>();
  CLI::App* sub = app.add_subcommand(
      "ground", "compare ground extractors on a sequence: scores, tables, PLY and PNG views");
  sub->add_option("--config", a->config,
                  "config YAML (sensor and ground sections; - reads standard input; default: "
                  "INPUT/config.yaml)")
      ->check(config_file_check());
  sub->add_option("--input", a->request.input,
                  "sequence folder (KITTI drive, .bin/.pcd folder, "
                  "simulator output)")
      ->required();
  add_recording_options(sub, a->request.topic, a->request.stamp);
  sub->add_option("--labels", a->request.labels_dir,
                  "folder of per-frame .label files (default: the sequence's labels/)")
      ->check(CLI::ExistingDirectory);
  sub->add_option("--methods", a->methods, "comma-separated: lego,refined,gpf");
  a->frame_option =
      sub->add_option("--frame", a->frame, "frame drawn as PLY and PNG (default: first scored)");
  sub->add_option("--frames", a->frames, "frames to score: A:B (A to B-1), A:, :B or N (= 0:N)");
  sub->add_option("--out", a->request.out_dir, "results folder")->required();
  sub->add_flag("--force", a->request.force, "replace an earlier ground job's results folder");
  sub->add_flag("--quiet", a->quiet, "no progress bar");
  sub->add_flag("--json", a->json, "print table.json on stdout instead of the table");
  return [a] {
    GroundRequest& request = a->request;
    request.methods = parse_ground_methods(a->methods);
    if (!a->frames.empty()) {
      const FrameRange range = parse_frame_range(a->frames);
      request.first_frame = range.first;
      request.end_frame = range.end;
    }
    if (a->frame_option->count() > 0) request.view_frame = a->frame;
    const Config config = load_config_arg(config_path(a->config, request.input));
    std::unique_ptr<ProgressBar> bar;
    std::size_t total = 0;
    // The clock starts before the first frame: the bar is made at the first report, which
    // comes after that frame, and its rate would count the frame in no time.
    const auto start = ProgressBar::Clock::now();
    request.progress = [&](std::size_t done, std::size_t of) {
      if (!bar) {
        bar = std::make_unique<ProgressBar>(a->quiet ? nullptr : &std::cerr, of, "ground", start);
      }
      total = of;
      bar->update(done);
    };
    const GroundSummary summary = run_ground_job(config, request);
    if (bar) bar->finish(total);
    if (a->json) {
      print_json_file((std::filesystem::path(request.out_dir) / "table.json").string());
      return exit_code::kOk;
    }
    std::cout << (summary.labelled ? "Ground class against labels" : "Ground geometry (no labels)")
              << ", " << summary.frames.size() / std::max<std::size_t>(1, summary.methods.size())
              << " frames:\n\n"
              << ground_table_markdown(summary.methods) << "\nwritten to " << request.out_dir
              << ":";
    for (const std::string& f : summary.files) std::cout << " " << f;
    std::cout << "\n";
    return exit_code::kOk;
  };
}

}  // namespace lidar_slam::cli
