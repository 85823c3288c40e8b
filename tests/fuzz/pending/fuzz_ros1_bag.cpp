// Not built yet (CMake builds tests/fuzz/*.cpp only): move it up one folder once a run of
// scripts/fuzz.sh --runs 30000 on it finds nothing; see docs/FUZZING.md.
// libFuzzer target: a ROS 1 .bag: our record walk (ros1_bag_records.cpp), then rosbag_storage
// reading the chunks (none, bz2, lz4) and the index, whose exceptions must become input
// Errors, then the ROS 1 deserialisation of the PointCloud2 frames; then the same bag as a GPS
// log of NavSatFix messages.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("input.bag", data, size);
  lidar_slam::fuzz::read_every_frame(path);
  lidar_slam::fuzz::read_gps_fixes(path);
  return 0;
}
