#pragma once
// Per-test scratch folders under the build tree (never the source tree), emptied on entry so
// a test always starts from nothing; named after the running test so CTest can run the
// tests of one binary in parallel.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace lidar_slam::testing {

inline std::filesystem::path scratch_dir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(LIDAR_SLAM_DATA_DIR).parent_path() /
                                    "test_scratch" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

template <class T>
std::string bytes_of(const T& value) {
  return std::string(reinterpret_cast<const char*>(&value), sizeof(T));
}

}  // namespace lidar_slam::testing
