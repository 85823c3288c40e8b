#pragma once
// Each subcommand lives in its own cli/cmd_<name>.cpp: it declares its options on the CLI11
// subcommand and returns the action to run after parsing. Actions return an exit code and
// let lidar_slam::Error propagate; main() maps errors to messages and exit codes.
#include <CLI/CLI.hpp>
#include <functional>

namespace lidar_slam::cli {

using Action = std::function<int()>;

Action add_run_command(CLI::App& app);
Action add_eval_command(CLI::App& app);
Action add_compare_command(CLI::App& app);
Action add_ground_command(CLI::App& app);
Action add_simulate_command(CLI::App& app);
Action add_info_command(CLI::App& app);
Action add_study_command(CLI::App& app);
Action add_study_plan_command(CLI::App& app);
Action add_study_aggregate_command(CLI::App& app);
Action add_completion_command(CLI::App& app);

}  // namespace lidar_slam::cli
