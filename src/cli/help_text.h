#pragma once
// The examples each --help ends with: the top level's overview and each subcommand's own.
#include <CLI/CLI.hpp>

namespace lidar_slam::cli {

/// Sets every subcommand's footer to its own examples and the exit codes.
void set_subcommand_examples(CLI::App& app);

/// Sets the top level's footer: one example per main subcommand and the exit codes.
void set_top_level_examples(CLI::App& app);

}  // namespace lidar_slam::cli
