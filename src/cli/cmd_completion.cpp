#include <iostream>

#include "bash_completion.h"
#include "commands.h"

namespace lidar_slam::cli {

Action add_completion_command(CLI::App& app) {
  app.add_subcommand("completion",
                     "print the bash completion script (installed as "
                     "share/bash-completion/completions/lidar_slam)");
  // Run after parsing, when every subcommand has been added.
  return [&app] {
    std::cout << bash_completion_script(app);
    return 0;
  };
}

}  // namespace lidar_slam::cli
