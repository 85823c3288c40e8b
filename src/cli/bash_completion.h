#pragma once
// The bash completion script, written from the CLI11 definition itself (every subcommand,
// every option, the choices of IsMember options), so it cannot fall behind the options.
#include <CLI/CLI.hpp>
#include <string>

namespace lidar_slam::cli {

/// A script defining _lidar_slam and `complete -F _lidar_slam lidar_slam`.
std::string bash_completion_script(const CLI::App& app);

}  // namespace lidar_slam::cli
