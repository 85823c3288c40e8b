#include "help_text.h"

#include <map>
#include <string>

namespace lidar_slam::cli {
namespace {

const char* const kExitCodes =
    "Exit codes: 0 ok, 1 internal error, 2 usage or input error, 3 drift regression, "
    "4 degraded run (--strict), 130 interrupted.\n";

const std::map<std::string, std::string>& examples() {
  static const std::map<std::string, std::string> kExamples{
      {"simulate",
       "  lidar_slam simulate --scenario data_samples/scenarios/demo.yaml --out demo\n"
       "  lidar_slam simulate --scenario data_samples/scenarios/offroad_atv.yaml --frames 200 "
       "--format pcd --out atv\n"},
      {"run",
       "  lidar_slam run --config configs/vlp16.yaml --input demo --ground refined --out "
       "runs/demo\n"
       "  lidar_slam run --config configs/hdl64e_kitti.yaml --input DRIVE --frames 0:50 "
       "--save-map --json --out runs/kitti\n"},
      {"eval",
       "  lidar_slam eval --trajectory runs/demo/trajectory.tum --gt-poses demo/poses.tum\n"
       "  lidar_slam eval --trajectory runs/kitti/trajectory.tum --gps DRIVE --align se3 "
       "--out runs/kitti/eval\n"},
      {"compare",
       "  lidar_slam compare --config configs/vlp16.yaml --input demo --gps demo/gps.nmea --out "
       "cmp\n"
       "  lidar_slam compare --config configs/vlp16.yaml --input demo --gt-poses demo/poses.tum "
       "--methods lego,gpf --max-drift-pct 2 --out cmp2\n"},
      {"ground",
       "  lidar_slam ground --config configs/vlp16.yaml --input demo --out ground_scores\n"
       "  lidar_slam ground --config configs/vlp16.yaml --input demo --frames 0:20 --frame 10 "
       "--methods lego,refined --out ground_20\n"},
      {"info", "  lidar_slam info ../shared/data/recordings/velodyne_pcap/hdl32_example.pcap\n"},
      {"study", "  lidar_slam study --manifest data_samples/study.yaml --out study_out --jobs 2\n"},
      {"study-plan",
       "  lidar_slam study-plan --manifest data_samples/study.yaml --out study_plan\n"},
      {"completion",
       "  lidar_slam completion > ~/.local/share/bash-completion/completions/lidar_slam\n"},
      {"study-aggregate",
       "  lidar_slam study-aggregate --manifest data_samples/study.yaml --cells study_out "
       "--out study_table\n"},
  };
  return kExamples;
}

}  // namespace

void set_subcommand_examples(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    const auto it = examples().find(sub->get_name());
    sub->footer((it == examples().end() ? "" : "Examples:\n" + it->second) + kExitCodes);
  }
}

void set_top_level_examples(CLI::App& app) {
  app.footer(std::string("Examples:\n"
                         "  lidar_slam simulate --scenario data_samples/scenarios/demo.yaml --out "
                         "demo\n"
                         "  lidar_slam run --config configs/vlp16.yaml --input demo --ground "
                         "refined --out runs/demo\n"
                         "  lidar_slam eval --trajectory runs/demo/trajectory.tum --gt-poses "
                         "demo/poses.tum\n"
                         "  lidar_slam compare --config configs/vlp16.yaml --input demo --gps "
                         "demo/gps.nmea --out cmp\n") +
             kExitCodes);
}

}  // namespace lidar_slam::cli
