#pragma once
// A folder under the temporary directory that belongs to this test process and is removed
// when the process ends. ctest runs every test in a process of its own, so folders left
// behind pile up (simulated sequences of a few hundred MB each once filled this machine's
// disk).
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace lidar_slam::testing {

class ProcessScratch {
 public:
  /// `prefix` names the test file, e.g. "lidar_slam_test_run_cli_".
  explicit ProcessScratch(const std::string& prefix)
      : root_(std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()))) {}
  ~ProcessScratch() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  ProcessScratch(const ProcessScratch&) = delete;
  ProcessScratch& operator=(const ProcessScratch&) = delete;

  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
};

}  // namespace lidar_slam::testing
