#pragma once
// Helpers shared by the simulator tests.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "lidar_slam/common/error.h"
#include "lidar_slam/sim/scenario.h"

namespace lidar_slam::sim::test {

inline std::string scenario_path(const std::string& name) {
  return std::string(LIDAR_SLAM_SOURCE_DIR) + "/data_samples/scenarios/" + name + ".yaml";
}

inline Scenario load_sample(const std::string& name) { return load_scenario(scenario_path(name)); }

/// A fresh folder under the test temp dir, one per test process (CTest runs tests in
/// parallel, and two tests may ask for the same name); removed first if a run left it.
inline std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("sim_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The input error thrown by parsing the scenario `text` (named bad.yaml), as (line,
/// message); a test failure when it parses.
inline std::pair<std::int64_t, std::string> parse_error(const std::string& text) {
  try {
    parse_scenario(text, "bad.yaml");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().file, "bad.yaml");
    return {e.where().line, e.message()};
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {0, ""};
}

}  // namespace lidar_slam::sim::test
