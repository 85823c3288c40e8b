// Bad input files through the CLI as a user meets them: exit 2 and a message naming the file
// and the line, never a crash, an internal error or a figure computed from garbage.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_process.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::CliProcess;

const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml";
const std::string kCorpus = std::string(LIDAR_SLAM_SOURCE_DIR) + "/tests/fuzz/corpus";

fs::path scratch(const std::string& name) { return testing::scratch_dir("input_errors_cli", name); }

struct Outcome {
  int code = -1;
  std::string err;
};

Outcome run_cli(const std::vector<std::string>& args) {
  CliProcess child(args);
  Outcome o;
  o.code = child.wait(120);
  o.err = child.stderr_text();
  return o;
}

// Issue 26: this 121-byte PCD made `lidar_slam run` die of a segfault inside PCL (exit 139).
TEST(InputErrorsCli, RunOnTheIssue26PcdIsExit2AtFileAndLine) {
  const fs::path dir = scratch("issue26");
  fs::create_directories(dir / "scans");
  const fs::path scan = dir / "scans" / "000000.pcd";
  fs::copy_file(kCorpus + "/fuzz_pcd/issue26_points0_segfault.pcd", scan);
  const Outcome o = run_cli({"run", "--quiet", "--config", kConfig, "--input",
                             (dir / "scans").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find(scan.string() + ":7: "), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace lidar_slam
