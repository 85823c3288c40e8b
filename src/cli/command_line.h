#pragma once
// The command as the user typed it, recorded in run.json and report.md: every word of argv,
// shell-quoted, with the program named lidar_slam (the installed name).
#include <string>

namespace lidar_slam::cli {

/// Keeps argv for recorded_command(); main calls it once before parsing.
void record_command(int argc, const char* const* argv);
const std::string& recorded_command();

}  // namespace lidar_slam::cli
