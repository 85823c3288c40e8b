// libFuzzer target: RTKLIB .pos solutions through read_gps_log's extension dispatch: the
// column header, the three time layouts, lat/lon (decimal, d m s) and ECEF positions.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("solution.pos", data, size);
  lidar_slam::fuzz::read_gps_fixes(path);
  return 0;
}
