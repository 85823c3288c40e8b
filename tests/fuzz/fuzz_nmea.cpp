// libFuzzer target: NMEA 0183 logs through the format detection of read_gps_log (a file
// whose first line starts with '$'), down to the GGA/RMC/GST field parsers.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("log.nmea", data, size);
  lidar_slam::fuzz::read_gps_fixes(path);
  return 0;
}
