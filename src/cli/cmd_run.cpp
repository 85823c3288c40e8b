#include "commands.h"

#include <iostream>

namespace lidar_slam::cli {

Action add_run_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("run", "run (not built yet)");
  (void)sub;
  return [] {
    std::cerr << "lidar_slam run: not implemented yet\n";
    return 1;
  };
}

}  // namespace lidar_slam::cli
