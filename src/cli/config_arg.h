#pragma once
// Which config a command reads: --config FILE, --config - (standard input), or, when --config
// is not given, the sequence folder's own config.yaml (simulate writes one beside the frames).
#include <CLI/CLI.hpp>
#include <string>

#include "lidar_slam/config/config.h"

namespace lidar_slam::cli {

/// The file `--config` names for a sequence at `input` (given = "" when not on the command
/// line): `given` itself, or INPUT/config.yaml when it exists; a usage error when neither.
std::string config_path(const std::string& given, const std::string& input);

/// Loads that config; "-" reads standard input (named <stdin> in messages).
Config load_config_arg(const std::string& path);

/// The CLI11 check for --config: an existing file or "-".
CLI::Validator config_file_check();

}  // namespace lidar_slam::cli
