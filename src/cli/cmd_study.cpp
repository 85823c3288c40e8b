#include <iostream>
#include <memory>

#include "commands.h"
#include "lidar_slam/app/study_aggregate.h"
#include "lidar_slam/app/study_runner.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam::cli {

Action add_study_command(CLI::App& app) {
  struct Args {
    std::string manifest;
    StudyOptions options;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "study", "run every cell of a study manifest (sequences x grid x methods) and aggregate");
  sub->add_option("--manifest", a->manifest, "study YAML (data_samples/study.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", a->options.out_dir, "results folder (resumed when it exists)")
      ->required();
  sub->add_option("--jobs", a->options.jobs, "worker processes (0 = the cores)");
  return [a] {
    const StudyOutcome out = run_study(load_study_manifest(a->manifest), a->options);
    if (out.interrupted) {
      std::cerr << "lidar_slam: " << out.summary;
      return exit_code::kInterrupted;
    }
    std::cout << out.summary;
    return out.failed.empty() ? exit_code::kOk : exit_code::kInternal;
  };
}

Action add_study_plan_command(CLI::App& app) {
  auto a = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* sub = app.add_subcommand(
      "study-plan", "write a study's cell configs and OUT/plan.json (what the Snakefile reads)");
  sub->add_option("--manifest", a->first, "study YAML")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", a->second, "results folder")->required();
  return [a] {
    const StudyPlan plan = plan_study(load_study_manifest(a->first), a->second);
    write_study_plan(plan, a->second);
    std::cout << "study-plan: " << plan.simulations.size() << " simulations, " << plan.cells.size()
              << " cells -> " << a->second << "/plan.json\n";
    return exit_code::kOk;
  };
}

Action add_study_aggregate_command(CLI::App& app) {
  struct Args {
    std::string manifest, cells, out;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "study-aggregate", "tables, summary, plots and report.md of a study's finished cells");
  sub->add_option("--manifest", a->manifest, "study YAML")->required()->check(CLI::ExistingFile);
  sub->add_option("--cells", a->cells, "the study's results folder (holding cells/)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", a->out, "aggregate folder")->required();
  return [a] {
    std::cout << aggregate_study(load_study_manifest(a->manifest), a->cells, a->out);
    return exit_code::kOk;
  };
}

}  // namespace lidar_slam::cli
