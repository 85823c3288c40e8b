#include "command_line.h"

#include <vector>

#include "lidar_slam/common/shell_quote.h"

namespace lidar_slam::cli {
namespace {
std::string& storage() {
  static std::string command;
  return command;
}
}  // namespace

void record_command(int argc, const char* const* argv) {
  std::vector<std::string> words{"lidar_slam"};
  for (int i = 1; i < argc; ++i) words.emplace_back(argv[i]);
  storage() = shell_command(words);
}

const std::string& recorded_command() { return storage(); }

}  // namespace lidar_slam::cli
