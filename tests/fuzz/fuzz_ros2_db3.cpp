// libFuzzer target: a ROS 2 .db3 bag (sqlite3) of VelodyneScan or PointCloud2 messages: the
// topic listing, the message stepping, the CDR reader and the packets or points inside; then
// the same bag as a GPS log of NavSatFix messages.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("bag.db3", data, size);
  lidar_slam::fuzz::read_every_frame(path);
  lidar_slam::fuzz::read_gps_fixes(path);
  return 0;
}
