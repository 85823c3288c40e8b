// libFuzzer target: a KITTI OXTS folder (read_gps_log detects it). The input up to the first
// NUL byte is the record data/0000000000.txt; the rest, when present, is timestamps.txt, so
// both the record parser and the date-time parser are exercised.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = lidar_slam::fuzz;
  static const std::string folder = [] {
    std::filesystem::create_directories(fuzz::scratch_dir() + "/oxts/data");
    return fuzz::scratch_dir() + "/oxts";
  }();
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t record_size = nul == nullptr ? size : static_cast<std::size_t>(nul - data);
  fuzz::write_input("oxts/data/0000000000.txt", data, record_size);
  if (nul == nullptr) {
    fuzz::write_input("oxts/timestamps.txt", "2011-09-26 13:02:25.964389445\n");
  } else {
    fuzz::write_input("oxts/timestamps.txt", nul + 1, size - record_size - 1);
  }
  lidar_slam::fuzz::read_gps_fixes(folder);
  return 0;
}
