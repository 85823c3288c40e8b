// The recordings end to end through the executable: info and run on the HDL-32E capture and
// the VLP-16 bag folder, exit 2 on a file that is no recording.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_process.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const std::string kSource = LIDAR_SLAM_SOURCE_DIR;
const std::string kRecordings = kSource + "/../shared/data/recordings";
const std::string kHdl32 = kRecordings + "/velodyne_pcap/hdl32_example.pcap";

using Outcome = testing::CliOutcome;

Outcome run_cli(const std::vector<std::string>& args) { return testing::run_to_end(args); }

std::size_t lines_in(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() || line[0] == '#' ? 0 : 1;
  return n;
}

TEST(RecordingsCli, RunOnTheHdl32eCaptureGivesOnePosePerSweep) {
  const fs::path out = testing::scratch_dir("recordings_cli", "hdl32");
  const Outcome o = run_cli({"run", "--quiet", "--config", kSource + "/configs/hdl32e.yaml",
                             "--input", kHdl32, "--out", (out / "run").string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(lines_in(out / "run" / "trajectory.tum"), 6U);  // info: 6 sweeps
  const Outcome info = run_cli({"info", kHdl32});
  EXPECT_EQ(info.code, 0) << info.err;
}

TEST(RecordingsCli, RunOnTheBagFolderAndInfoOnANonRecording) {
  const fs::path out = testing::scratch_dir("recordings_cli", "bag");
  const Outcome o =
      run_cli({"run", "--quiet", "--config", kSource + "/configs/vlp16.yaml", "--input",
               kRecordings + "/velodyne_ros2_nebula/vlp16/1673400471837873222", "--out",
               (out / "run").string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(lines_in(out / "run" / "trajectory.tum"), 5U);
  const Outcome bad = run_cli({"info", kSource + "/README.md"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("README.md: not a recording"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace lidar_slam
