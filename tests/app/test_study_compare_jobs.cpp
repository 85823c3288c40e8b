// `compare --jobs N` runs the methods at once and writes the bytes of a sequential compare.
// With two threads for three methods the last one left runs its frames on both (the frame
// pipeline, app/frame_pipeline.h), so this also checks that pipeline inside compare.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/process_scratch.h"
#include "integration/cli_process.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = LIDAR_SLAM_SOURCE_DIR;
const fs::path kDrive = fs::path(LIDAR_SLAM_DATA_DIR) / "kitti_2011_09_26_drive_0005";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int compare(const fs::path& out, int jobs) {
  const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " compare --config " +
                          (kSource / "configs" / "hdl64e_kitti.yaml").string() + " --input " +
                          kDrive.string() + " --gps " + (kDrive / "oxts").string() +
                          " --reference ins --frames 0:10 --quiet --jobs " + std::to_string(jobs) +
                          " --out " + out.string() + " > " + out.string() + ".log 2>&1";
  return lidar_slam::testing::shell_exit_code(cmd.c_str());
}

/// report.md without its command line, which names --out and --jobs.
std::string without_command_line(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("lidar_slam compare ", 0) != 0) out += line + "\n";
  }
  return out;
}

TEST(CompareJobs, ThreeMethodsAtOnceWriteTheBytesOfOneAtATime) {
  ASSERT_TRUE(fs::is_directory(kDrive)) << "real data missing: " << kDrive;
  const testing::ProcessScratch scratch("lidar_slam_test_compare_jobs_");
  const fs::path one = scratch.root() / "jobs1", two = scratch.root() / "jobs2";
  fs::create_directories(scratch.root());
  ASSERT_EQ(compare(one, 1), 0) << read_file(one.string() + ".log");
  ASSERT_EQ(compare(two, 2), 0) << read_file(two.string() + ".log");
  // The tables carry the wall-clock rate; report.md's table, the plots and results do not.
  for (const char* f : {"report.md", "trajectories.svg", "error_over_distance.svg",
                        "lego/trajectory.tum", "refined/trajectory.tum", "gpf/trajectory.tum",
                        "lego/result.json", "refined/result.json", "gpf/result.json"}) {
    const std::string a = without_command_line(read_file(one / f));
    ASSERT_GT(a.size(), 1U) << f;
    EXPECT_TRUE(a == without_command_line(read_file(two / f)))
        << f << " differs between --jobs 1 and --jobs 2";
  }
}

}  // namespace
}  // namespace lidar_slam
