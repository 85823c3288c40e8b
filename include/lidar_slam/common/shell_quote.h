#pragma once
// Shell quoting for the commands lidar_slam records (run.json, report.md), so that a recorded
// command pasted into a POSIX shell runs with the same words.
#include <string>
#include <vector>

namespace lidar_slam {

/// `word` as one shell word: bare when it holds only characters no shell treats specially,
/// else in single quotes (a ' inside becomes '\'').
std::string shell_quote(const std::string& word);

/// The words quoted and joined by spaces.
std::string shell_command(const std::vector<std::string>& words);

}  // namespace lidar_slam
