// libFuzzer target: a Velodyne capture through libpcap, the link/IP/UDP unwrapping, the
// packet checks, the sweep index, every sweep's decoding and the position packets' NMEA.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "fuzz_recording_checks.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lidar_slam::fuzz::write_input("capture.pcap", data, size);
  try {
    const lidar_slam::FrameSource source = lidar_slam::FrameSource::open(path);
    for (std::size_t i = 0; i < source.size(); ++i) {
      const lidar_slam::Scan scan = source.read(i);
      for (const lidar_slam::Point& p : scan.points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.time) || p.ring < 0) __builtin_trap();
      }
    }
  } catch (const lidar_slam::Error&) {
  }
  lidar_slam::fuzz::read_gps_fixes(path);
  return 0;
}
