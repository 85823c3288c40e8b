// lidar_slam: parse, call, print. Everything else lives in the libraries.
#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include "command_line.h"
#include "commands.h"
#include "help_text.h"
#include "lidar_slam/common/error.h"
#include "unknown_words.h"

namespace {

/// Runs the parsed subcommand's action and turns what it throws into a message and an exit
/// code (input errors 2, internal ones 1).
int run_parsed(const std::map<const CLI::App*, lidar_slam::cli::Action>& actions) {
  using namespace lidar_slam;
  try {
    for (const auto& [sub, action] : actions) {
      if (sub->parsed()) return action();
    }
    return exit_code::kBadInput;
  } catch (const Error& e) {
    std::cerr << "lidar_slam: error: " << e.what() << "\n";
    return e.kind() == ErrorKind::kInternal ? exit_code::kInternal : exit_code::kBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // The OS refused a path (permissions, a vanished folder): the user's input, not a bug.
    // Readers turn these into Errors themselves; this catches a call that was missed.
    std::cerr << "lidar_slam: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return exit_code::kBadInput;
  } catch (const std::bad_alloc&) {
    std::cerr << "lidar_slam: error: out of memory\n";
    return exit_code::kInternal;
  } catch (const std::exception& e) {
    std::cerr << "lidar_slam: internal error: " << e.what() << "\n";
    return exit_code::kInternal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lidar_slam;
  CLI::App app{"lidar_slam: run, score and compare LiDAR SLAM with different ground extractors"};
  app.set_version_flag("--version", std::string("lidar_slam ") + LIDAR_SLAM_VERSION);
  app.require_subcommand(1);
  // Every option's default shows in --help, for the subcommands too (they inherit this).
  app.option_defaults()->always_capture_default();
  cli::set_top_level_examples(app);

  std::map<const CLI::App*, cli::Action> actions;
  auto add = [&](cli::Action (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    cli::Action action = adder(app);
    actions[app.get_subcommands({}).at(before)] = std::move(action);
  };
  add(cli::add_run_command);
  add(cli::add_eval_command);
  add(cli::add_compare_command);
  add(cli::add_ground_command);
  add(cli::add_simulate_command);
  add(cli::add_info_command);
  add(cli::add_study_command);
  add(cli::add_study_plan_command);
  add(cli::add_study_aggregate_command);
  add(cli::add_completion_command);
  cli::set_subcommand_examples(app);

  cli::record_command(argc, argv);
  try {
    cli::reject_unknown_words(app, argc, argv);
  } catch (const Error& e) {
    std::cerr << "lidar_slam: error: " << e.what() << "\nRun with --help for more information.\n";
    return exit_code::kBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_code::kBadInput;
  }

  return run_parsed(actions);
}
