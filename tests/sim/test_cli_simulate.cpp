// `lidar_slam simulate` as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim_test_util.h"

namespace lidar_slam::sim {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

CommandResult run_simulate(const std::string& args) {
  const std::string command = std::string(LIDAR_SLAM_BINARY) + " simulate " + args + " 2>&1";
  CommandResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

class CliSimulate : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(LIDAR_SLAM_BINARY))
        << "build the lidar_slam target first: " << LIDAR_SLAM_BINARY;
  }
};

TEST_F(CliSimulate, DemoWritesTheSequenceLayout) {
  const std::string out = test::fresh_dir("cli_demo");
  const CommandResult run =
      run_simulate("--scenario " + test::scenario_path("demo") + " --out " + out + " --frames 5");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("simulated 5 frames"), std::string::npos) << run.output;
  for (int k = 0; k < 5; ++k) {
    char name[16];
    std::snprintf(name, sizeof(name), "%06d", k);
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / "frames" / (std::string(name) + ".bin")));
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / "labels" / (std::string(name) + ".label")));
    // One uint32 label per 16-byte point.
    EXPECT_EQ(fs::file_size(fs::path(out) / "frames" / (std::string(name) + ".bin")) / 16,
              fs::file_size(fs::path(out) / "labels" / (std::string(name) + ".label")) / 4);
  }
  EXPECT_FALSE(fs::exists(fs::path(out) / "frames" / "000005.bin"));
  for (const char* f : {"times.txt", "poses.tum", "poses.kitti", "gps.nmea", "gps.csv",
                        "config.yaml", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::path(out) / f)) << f;
  }
  std::ifstream times(fs::path(out) / "times.txt");
  std::size_t lines = 0;
  for (std::string line; std::getline(times, line);) ++lines;
  EXPECT_EQ(lines, 5U);
  // Running again is refused without --force (exit 2, naming the folder), and replaces the
  // previous output with it.
  const std::string again_args =
      "--scenario " + test::scenario_path("demo") + " --out " + out + " --frames 0:3";  // = 3
  const CommandResult refused = run_simulate(again_args);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(out + " is not empty"), std::string::npos) << refused.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "frames" / "000004.bin"));
  const CommandResult again = run_simulate(again_args + " --force");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(fs::path(out) / "frames" / "000004.bin"));
}

// --frames is run's range here too; a range that does not start at 0, and the old "0" for
// "the scenario's length", are refused with the spelling to use, before anything is written.
TEST_F(CliSimulate, FramesIsTheRangeRunTakesAndOtherStartsAreRefused) {
  const std::string out = test::fresh_dir("cli_frames");
  const std::string base = "--scenario " + test::scenario_path("demo") + " --out " + out;
  const CommandResult late = run_simulate(base + " --frames 2:5");
  EXPECT_EQ(late.exit_code, 2) << late.output;
  EXPECT_NE(late.output.find("renders from the scenario's start; give 0:B or B"), std::string::npos)
      << late.output;
  const CommandResult zero = run_simulate(base + " --frames 0");
  EXPECT_EQ(zero.exit_code, 2) << zero.output;
  EXPECT_NE(zero.output.find("leave --frames out for the whole scenario"), std::string::npos)
      << zero.output;
  const CommandResult bad = run_simulate(base + " --frames x");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("A:B (frames A to B-1), A:, :B or N (= 0:N)"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliSimulate, BadScenarioIsExitCode2WithFileAndLine) {
  const std::string dir = test::fresh_dir("cli_bad");
  fs::create_directories(dir);
  const std::string scenario = dir + "/bad.yaml";
  std::ofstream(scenario) << "name: bad\npath:\n  speed: 1.0\n  sped: 2.0\n";
  const CommandResult run = run_simulate("--scenario " + scenario + " --out " + dir + "/out");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(scenario + ":4"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("unknown key 'path.sped'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST_F(CliSimulate, BadRoadUserIsExitCode2WithFileAndLine) {
  const std::string dir = test::fresh_dir("cli_bad_user");
  fs::create_directories(dir);
  const std::string scenario = dir + "/bad.yaml";
  std::ofstream(scenario) << "path:\n  waypoints: [{x: 0.0, y: 0.0}, {x: 5.0, y: 0.0}]\n"
                             "objects:\n  road_users:\n    - kind: car\n"
                             "      path: {waypoints: [{x: 1.0, y: 1.0}]}\n";
  const CommandResult run = run_simulate("--scenario " + scenario + " --out " + dir + "/out");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(scenario + ":5"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("needs at least two points"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST_F(CliSimulate, NoTrafficIsRecordedInTheResolvedScenario) {
  const std::string out = test::fresh_dir("cli_no_traffic");
  const CommandResult run =
      run_simulate("--scenario " + test::scenario_path("urban_traffic_vlp16") + " --out " + out +
                   " --frames 1 --no-traffic");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("9 road users (0 moving, 9 parked), traffic off"), std::string::npos)
      << run.output;
  const std::string resolved = test::read_bytes(out + "/scenario.yaml");
  EXPECT_NE(resolved.find("\ntraffic: false"), std::string::npos) << resolved;
  // Without traffic only the parked road users (instances 1..9) are in the labels.
  std::ifstream labels(out + "/labels/000000.label", std::ios::binary);
  std::uint32_t label = 0;
  std::size_t parked = 0;
  while (labels.read(reinterpret_cast<char*>(&label), sizeof(label))) {
    EXPECT_LE(label >> 16, 9U);
    if ((label >> 16) > 0) ++parked;
  }
  EXPECT_GT(parked, 100U);
}

TEST_F(CliSimulate, BadArgumentsAreExitCode2) {
  EXPECT_EQ(run_simulate("--scenario " + test::scenario_path("demo")).exit_code, 2);
  EXPECT_EQ(run_simulate("--scenario " + test::scenario_path("demo") + " --out /tmp/x --format ply")
                .exit_code,
            2);
  EXPECT_EQ(run_simulate("--scenario /nonexistent.yaml --out /tmp/x").exit_code, 2);
}

}  // namespace
}  // namespace lidar_slam::sim
