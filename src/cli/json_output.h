#pragma once
// --json: the command's result object on stdout instead of its summary lines, so that a
// script reads the figures with a JSON parser rather than scraping text.
#include <string>

namespace lidar_slam::cli {

/// Prints the JSON file a command wrote (run.json, table.json) to stdout, as written.
void print_json_file(const std::string& path);

}  // namespace lidar_slam::cli
