#include "json_output.h"

#include <fstream>
#include <iostream>

#include "lidar_slam/common/error.h"

namespace lidar_slam::cli {

void print_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorKind::kInternal, "the result file is missing", Location{path, -1, -1});
  std::cout << in.rdbuf() << std::flush;
}

}  // namespace lidar_slam::cli
