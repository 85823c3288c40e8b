#include "commands.h"

#include <iostream>

namespace lidar_slam::cli {

Action add_simulate_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("simulate", "simulate (not built yet)");
  (void)sub;
  return [] {
    std::cerr << "lidar_slam simulate: not implemented yet\n";
    return 1;
  };
}

}  // namespace lidar_slam::cli
