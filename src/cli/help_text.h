#pragma once
// The examples each subcommand's --help ends with (the top level keeps the overview).
#include <CLI/CLI.hpp>

namespace lidar_slam::cli {

/// Sets every subcommand's footer to its own examples and the exit codes.
void set_subcommand_examples(CLI::App& app);

}  // namespace lidar_slam::cli
