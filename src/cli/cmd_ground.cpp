#include "commands.h"

#include <iostream>

namespace lidar_slam::cli {

Action add_ground_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("ground", "ground (not built yet)");
  (void)sub;
  return [] {
    std::cerr << "lidar_slam ground: not implemented yet\n";
    return 1;
  };
}

}  // namespace lidar_slam::cli
