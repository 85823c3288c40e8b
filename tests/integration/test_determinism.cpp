// `lidar_slam run` and `lidar_slam compare` twice on the same input and config give the same
// bytes in every output file, with one or two OpenMP/Eigen threads allowed. Only measured
// speed (run.json's timing fields, the Hz column of the tables) and the command line, which
// names the output folder, may differ; binary and trajectory files are compared byte for byte.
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

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::ChildOptions;
using testing::CliProcess;

const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml";

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::path(LIDAR_SLAM_DATA_DIR).parent_path() / "test_scratch" / "determinism" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Measured, not computed from the input: wall-clock times, rates, memory, and the command
// line (it names the output folder, which differs between the two runs).
bool is_timing_key(const std::string& key) {
  static const std::set<std::string> kKeys{"seconds",          "hz",           "stage_ms",
                                           "peak_rss_mb",      "command_line", "wall_seconds",
                                           "frames_per_second"};
  return kKeys.count(key) > 0;
}

nlohmann::json without_timing(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!is_timing_key(it.key())) out[it.key()] = without_timing(it.value());
    }
    return out;
  }
  if (j.is_array()) {
    for (auto& item : j) item = without_timing(item);
  }
  return j;
}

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

// Every file under dir, by path relative to it.
std::map<std::string, fs::path> files_under(const fs::path& dir) {
  std::map<std::string, fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = e.path();
  }
  return files;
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

// 20 frames of the synthetic street, with its ground truth as a TUM file for compare.
fs::path street_sequence(const fs::path& dir) {
  hostile::Sequence seq = hostile::drive(hostile::street(), 20, 0.5);
  hostile::write_sequence(seq, dir);
  std::ofstream gt(dir / "poses.tum");
  for (std::size_t i = 0; i < seq.times.size(); ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g %.17g 0 0 0 0 0 1\n", seq.times[i], 0.5 * i);
    gt << line;
  }
  return dir;
}

int run_cli(const std::vector<std::string>& args, const std::string& threads) {
  ChildOptions options;
  options.env = {"OMP_NUM_THREADS=" + threads};
  CliProcess child(args, options);
  const int code = child.wait(600);
  EXPECT_EQ(code, 0) << child.stderr_text();
  return code;
}

TEST(Determinism, RunTwiceGivesIdenticalOutputs) {
  const fs::path dir = scratch("run");
  const fs::path input = street_sequence(dir / "input");
  for (const char* n : {"1", "2"}) {
    run_cli({"run", "--config", kConfig, "--input", input.string(), "--out",
             (dir / (std::string("out") + n)).string(), "--quiet", "--save-map"},
            n);
  }
  const std::size_t compared = expect_same_outputs(dir / "out1", dir / "out2");
  // trajectory.tum, trajectory.kitti, times.txt, config.yaml, run.json, map.pcd
  EXPECT_GE(compared, 6U);
  EXPECT_FALSE(bytes(dir / "out1" / "trajectory.tum").empty());
}

TEST(Determinism, CompareTwiceGivesIdenticalOutputs) {
  const fs::path dir = scratch("compare");
  const fs::path input = street_sequence(dir / "input");
  for (const char* n : {"1", "2"}) {
    run_cli({"compare", "--config", kConfig, "--input", input.string(), "--gt-poses",
             (input / "poses.tum").string(), "--out", (dir / (std::string("out") + n)).string(),
             "--quiet"},
            n);
  }
  const std::size_t compared = expect_same_outputs(dir / "out1", dir / "out2");
  EXPECT_GE(compared, 3U * 5U);  // at least the five run files of each of the three methods
}

}  // namespace
}  // namespace lidar_slam
