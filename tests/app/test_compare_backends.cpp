// `lidar_slam compare --backends` on a short simulated sequence: the table has a row per
// (back end, method) and a refined/lego ratio per back end, and every cell is what a separate
// `run` + `eval` under that back-end preset gives, byte for byte.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "app/process_scratch.h"
#include "integration/cli_process.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

int cli(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string(LIDAR_SLAM_BINARY) + " " + args + " > " + log.string() + " 2>&1";
  return lidar_slam::testing::shell_exit_code(cmd.c_str());
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// The markdown table line of `label` in `text` ("| label | ... |\n"), empty when absent.
std::string table_row(const std::string& text, const std::string& label) {
  const auto at = text.find("\n| " + label + " | ");
  if (at == std::string::npos) return "";
  return text.substr(at + 1, text.find('\n', at + 1) - at);
}

/// The sequence's resolved config with its backend line changed: the keys its preset filled
/// are commented out there, so `backend` alone picks the other preset's values.
fs::path config_for(const fs::path& dir, const fs::path& sequence_config,
                    const std::string& backend) {
  std::string text = slurp(sequence_config);
  const std::string line = "backend: \"lidar_slam\"";
  const auto at = text.find(line);
  if (at == std::string::npos) return {};
  text.replace(at, line.size(), "backend: \"" + backend + "\"");
  const fs::path path = dir / (backend + ".yaml");
  write(path, text);
  return path;
}

TEST(CompareBackends, EachCellIsASeparateRunAndEvalUnderThatPreset) {
  const testing::ProcessScratch scratch("lidar_slam_test_compare_backends_");
  const fs::path dir = scratch.root();
  fs::create_directories(dir);
  const fs::path seq = dir / "demo";
  ASSERT_EQ(cli("simulate --scenario " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                    "/data_samples/scenarios/demo.yaml --frames 20 --out " + seq.string(),
                dir / "sim.log"),
            0)
      << slurp(dir / "sim.log");
  const std::string reference = " --gt-poses " + (seq / "poses.tum").string();
  const fs::path out = dir / "ablation";
  ASSERT_EQ(
      cli("compare --config " + (seq / "config.yaml").string() + " --input " + seq.string() +
              reference + " --methods lego,refined --backends lego_loam,lidar_slam --quiet --out " +
              out.string(),
          dir / "compare.log"),
      0)
      << slurp(dir / "compare.log");

  // One row per (back end, method), in the order asked; one ratio per back end.
  const auto table = nlohmann::json::parse(slurp(out / "table.json"));
  const char* const kCells[][2] = {{"lego_loam", "lego"},
                                   {"lego_loam", "refined"},
                                   {"lidar_slam", "lego"},
                                   {"lidar_slam", "refined"}};
  ASSERT_EQ(table.size(), 4u) << table.dump();
  const std::string md = slurp(out / "table.md");
  EXPECT_NE(md.find("| BACK END | REFINED / LEGO (drift %) |"), std::string::npos) << md;
  EXPECT_NE(md.find("\n| lego_loam | "), std::string::npos) << md;
  EXPECT_NE(md.find("\n| lidar_slam | "), std::string::npos) << md;
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("![trajectories](lego_loam/trajectories.svg)"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "lidar_slam" / "error_over_distance.svg"));

  for (std::size_t i = 0; i < 4; ++i) {
    const std::string backend = kCells[i][0], method = kCells[i][1];
    SCOPED_TRACE(backend + "/" + method);
    EXPECT_EQ(table[i]["method"], backend + "/" + method);
    const fs::path config = config_for(dir, seq / "config.yaml", backend);
    ASSERT_FALSE(config.empty());
    const fs::path run = dir / ("run_" + backend + "_" + method);
    ASSERT_EQ(cli("run --config " + config.string() + " --input " + seq.string() + " --ground " +
                      method + " --quiet --out " + run.string(),
                  dir / "run.log"),
              0)
        << slurp(dir / "run.log");
    const fs::path eval = dir / ("eval_" + backend + "_" + method);
    ASSERT_EQ(cli("eval --config " + config.string() + " --trajectory " +
                      (run / "trajectory.tum").string() + reference + " --method " + backend + "/" +
                      method + " --out " + eval.string(),
                  dir / "eval.log"),
              0)
        << slurp(dir / "eval.log");
    const fs::path cell = out / backend / method;
    EXPECT_EQ(slurp(cell / "trajectory.tum"), slurp(run / "trajectory.tum"));
    EXPECT_EQ(slurp(cell / "config.yaml"), slurp(run / "config.yaml"));
    // The cell's row of the table, byte for byte, as eval's own table prints it.
    const std::string row = table_row(slurp(eval / "report.md"), backend + "/" + method);
    ASSERT_FALSE(row.empty()) << slurp(eval / "report.md");
    EXPECT_NE(slurp(out / "report.md").find(row), std::string::npos) << row;
    // And every metric but the KITTI segments': compare scores the poses it holds, eval the
    // file, whose quaternions are rounded to 1e-12, which moves the segments' rotation
    // dependent figures in their twelfth digit.
    auto cell_json = nlohmann::json::parse(slurp(cell / "result.json"));
    auto eval_json = nlohmann::json::parse(slurp(eval / "result.json"));
    EXPECT_EQ(cell_json["method"], method);
    for (auto* j : {&cell_json, &eval_json}) {
      j->erase("kitti_segments");
      j->erase("method");
    }
    EXPECT_EQ(cell_json.dump(2), eval_json.dump(2));
    for (const auto& [column, field] :
         {std::pair{"distance_m", "distance_m"}, std::pair{"drift_m", "final_drift_m"},
          std::pair{"drift_pct", "drift_pct"}, std::pair{"horizontal_m", "horizontal_drift_m"},
          std::pair{"vertical_m", "vertical_drift_m"}, std::pair{"ate_rmse_m", "ate_rmse_m"}}) {
      EXPECT_EQ(table[i][column], eval_json[field]) << column;
    }
  }
  // A second compare into the same folder needs --force, as every command's does.
  EXPECT_EQ(cli("compare --config " + (seq / "config.yaml").string() + " --input " + seq.string() +
                    reference + " --methods lego --backends lego_loam,lidar_slam" +
                    " --quiet --out " + out.string(),
                dir / "again.log"),
            2)
      << slurp(dir / "again.log");
  // The presets do differ: the same method gives another trajectory under each.
  EXPECT_NE(slurp(out / "lego_loam" / "refined" / "trajectory.tum"),
            slurp(out / "lidar_slam" / "refined" / "trajectory.tum"));
}

TEST(CompareBackends, BadBackendListsAreUsageErrors) {
  const testing::ProcessScratch scratch("lidar_slam_test_compare_backends_usage_");
  fs::create_directories(scratch.root());
  const std::string base = "compare --config " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                           "/configs/vlp16.yaml --input " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                           " --gt-poses none.tum --quiet --out " +
                           (scratch.root() / "out").string() + " --backends ";
  const fs::path log = scratch.root() / "log";
  EXPECT_EQ(cli(base + "lego_loam,loam", log), 2);
  EXPECT_NE(slurp(log).find("'loam'"), std::string::npos) << slurp(log);
  EXPECT_EQ(cli(base + "lego_loam,lego_loam", log), 2);
  EXPECT_EQ(cli(base + "lego_loam,lidar_slam --baseline " + std::string(LIDAR_SLAM_SOURCE_DIR) +
                    "/tests/regression/baseline.yaml",
                log),
            2);
  EXPECT_NE(slurp(log).find("--baseline"), std::string::npos) << slurp(log);
  EXPECT_FALSE(fs::exists(scratch.root() / "out"));
}

}  // namespace
}  // namespace lidar_slam
