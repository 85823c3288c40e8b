#include "config_arg.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "lidar_slam/common/error.h"

namespace lidar_slam::cli {

std::string config_path(const std::string& given, const std::string& input) {
  if (!given.empty()) return given;
  const std::filesystem::path own = std::filesystem::path(input) / "config.yaml";
  std::error_code ec;
  if (!input.empty() && std::filesystem::is_regular_file(own, ec)) return own.string();
  throw_usage_error("--config is required (the input " + input +
                    " holds no config.yaml to use instead)");
}

Config load_config_arg(const std::string& path) {
  if (path != "-") return load_config(path);
  std::ostringstream text;
  text << std::cin.rdbuf();
  return parse_config(text.str(), "<stdin>");
}

CLI::Validator config_file_check() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        return value == "-" ? std::string() : CLI::ExistingFile(value);
      },
      "FILE or -", "config file");
}

}  // namespace lidar_slam::cli
