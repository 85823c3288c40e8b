#pragma once
// Unknown subcommands and options, found before CLI11 parses: CLI11 reports a missing
// required option first ("--config is required") and hides the mistyped word, and answers an
// unknown subcommand with "A subcommand is required".
#include <CLI/CLI.hpp>

namespace lidar_slam::cli {

/// Throws a usage error naming the first word of argv that is neither a subcommand of `app`
/// nor an option of the subcommand it follows, with the nearest valid word.
void reject_unknown_words(const CLI::App& app, int argc, const char* const* argv);

}  // namespace lidar_slam::cli
