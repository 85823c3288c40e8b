#include "commands.h"

#include <iostream>

namespace lidar_slam::cli {

Action add_compare_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("compare", "compare (not built yet)");
  (void)sub;
  return [] {
    std::cerr << "lidar_slam compare: not implemented yet\n";
    return 1;
  };
}

}  // namespace lidar_slam::cli
