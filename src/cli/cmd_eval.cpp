#include "commands.h"

#include <iostream>

namespace lidar_slam::cli {

Action add_eval_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("eval", "eval (not built yet)");
  (void)sub;
  return [] {
    std::cerr << "lidar_slam eval: not implemented yet\n";
    return 1;
  };
}

}  // namespace lidar_slam::cli
