// `lidar_slam run` and `lidar_slam compare` twice on the same input and config give the same
// bytes in every output file, single-threaded (compare --jobs has its own test,
// CompareJobs.*), so the claim is "the same run twice". Only measured speed
// (run.json's timing fields, the Hz column of the tables) and the command line, which names the
// output folder, may differ; binary and trajectory files are compared byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.h"
#include "hostile_scene.h"
#include "lidar_slam/common/error.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::bytes;
using testing::CliProcess;
using testing::files_under;
using testing::without_timing;

const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml";

fs::path scratch(const std::string& name) { return testing::scratch_dir("determinism", name); }

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, separator);) cells.push_back(cell);
  return cells;
}

// A text table (CSV or markdown) without its measured-speed column, and without the line that
// repeats the command (it names the output folder).
std::string without_speed(const std::string& text, char separator) {
  std::stringstream in(text);
  std::string out;
  int speed_column = -1;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("lidar_slam ", 0) == 0 || line.find("`lidar_slam ") != std::string::npos) {
      continue;
    }
    std::vector<std::string> cells = split(line, separator);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string c = cells[i];
      c.erase(0, c.find_first_not_of(' '));
      c.erase(c.find_last_not_of(' ') + 1);
      if (c == "hz" || c == "Hz") speed_column = static_cast<int>(i);
    }
    if (speed_column >= 0 && static_cast<int>(cells.size()) > speed_column) {
      cells.erase(cells.begin() + speed_column);
    }
    for (const std::string& c : cells) out += c + separator;
    out += '\n';
  }
  return out;
}

// Compares two results folders file by file; returns how many files were compared.
std::size_t expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto fa = files_under(a), fb = files_under(b);
  EXPECT_EQ(fa.size(), fb.size());
  std::size_t compared = 0;
  for (const auto& [name, path] : fa) {
    const auto other = fb.find(name);
    if (other == fb.end()) {
      ADD_FAILURE() << name << " only in the first run";
      continue;
    }
    ++compared;
    const std::string ext = fs::path(name).extension().string();
    if (ext == ".json") {
      EXPECT_EQ(without_timing(nlohmann::json::parse(bytes(path))),
                without_timing(nlohmann::json::parse(bytes(other->second))))
          << name;
    } else if (ext == ".csv" || ext == ".md") {
      const char sep = ext == ".csv" ? ',' : '|';
      EXPECT_EQ(without_speed(bytes(path), sep), without_speed(bytes(other->second), sep)) << name;
    } else {
      EXPECT_TRUE(bytes(path) == bytes(other->second)) << name << " differs between the runs";
    }
  }
  return compared;
}

int run_cli(const std::vector<std::string>& args) {
  CliProcess child(args);
  const int code = child.wait(600);
  EXPECT_EQ(code, 0) << child.stderr_text();
  return code;
}

TEST(Determinism, RunTwiceGivesIdenticalOutputs) {
  const fs::path dir = scratch("run");
  const fs::path input = hostile::street_sequence(dir / "input");
  for (const char* n : {"1", "2"}) {
    run_cli({"run", "--config", kConfig, "--input", input.string(), "--out",
             (dir / (std::string("out") + n)).string(), "--quiet", "--save-map"});
  }
  const std::size_t compared = expect_same_outputs(dir / "out1", dir / "out2");
  // trajectory.tum, trajectory.kitti, times.txt, config.yaml, run.json, map.pcd
  EXPECT_GE(compared, 6U);
  EXPECT_FALSE(bytes(dir / "out1" / "trajectory.tum").empty());
}

TEST(Determinism, CompareTwiceGivesIdenticalOutputs) {
  const fs::path dir = scratch("compare");
  const fs::path input = hostile::street_sequence(dir / "input");
  for (const char* n : {"1", "2"}) {
    run_cli({"compare", "--config", kConfig, "--input", input.string(), "--gt-poses",
             (input / "poses.tum").string(), "--out", (dir / (std::string("out") + n)).string(),
             "--quiet"});
  }
  const std::size_t compared = expect_same_outputs(dir / "out1", dir / "out2");
  EXPECT_GE(compared, 3U * 5U);  // at least the five run files of each of the three methods
}

}  // namespace
}  // namespace lidar_slam
