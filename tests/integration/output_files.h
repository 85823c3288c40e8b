#pragma once
// Reading results folders in the integration tests: bytes, the files of a folder, and JSON
// without the fields that are measured rather than computed (they differ between runs).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace lidar_slam::testing {

/// An empty folder for one test, `suite/name` under the build tree's test_scratch (next to
/// the unpacked data): CTest runs tests as parallel processes, so each gets its own.
inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(LIDAR_SLAM_DATA_DIR).parent_path() / "test_scratch" / suite / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Every regular file under dir, by path relative to it (sorted).
inline std::map<std::string, std::filesystem::path> files_under(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::map<std::string, fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = e.path();
  }
  return files;
}

/// Measured, not computed from the input: wall-clock times, rates, memory, and the command
/// line (it names the output folder, which differs between two runs).
inline bool is_timing_key(const std::string& key) {
  static const std::set<std::string> kKeys{"seconds",          "hz",           "stage_ms",
                                           "peak_rss_mb",      "command_line", "wall_seconds",
                                           "frames_per_second"};
  return kKeys.count(key) > 0;
}

inline nlohmann::json without_timing(nlohmann::json j) {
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

/// A drift table (table.csv, or table.md with its | separators) without its measured hz
/// column; other text comes back as it was.
inline std::string without_hz_column(const std::string& table) {
  const char separator = table.rfind('|', 0) == 0 ? '|' : ',';
  std::istringstream in(table);
  std::string line;
  std::ostringstream out;
  std::ptrdiff_t hz = -1;  // index of the Hz cell, found in the header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream row(line);
    while (std::getline(row, cell, separator)) cells.push_back(cell);
    if (hz < 0) {
      const auto found = std::find_if(cells.begin(), cells.end(), [](const std::string& c) {
        return c == "Hz" || c == " Hz " || c == "hz";
      });
      if (found != cells.end()) hz = found - cells.begin();
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (static_cast<std::ptrdiff_t>(i) != hz) out << cells[i] << separator;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace lidar_slam::testing
