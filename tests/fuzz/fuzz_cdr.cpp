// libFuzzer target: the CDR reader on one message's bytes, read as a VelodyneScan (header,
// then a sequence of stamped 1206-byte packets), without a bag around it.
#include <cstddef>
#include <cstdint>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/cdr_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    lidar_slam::CdrReader r(data, size, "message.cdr", "message 1");
    r.i32();
    r.u32();
    const std::string frame = r.string();
    const std::uint32_t n = r.sequence_count(8 + 1206);
    for (std::uint32_t i = 0; i < n; ++i) {
      r.align4();
      r.i32();
      r.u32();
      const std::uint8_t* bytes = r.bytes(1206);
      if (bytes[0] == 0xFF && frame.size() > size) __builtin_trap();  // touch the bytes
    }
    r.f64();
    r.u16();
    r.u64();
  } catch (const lidar_slam::Error&) {
  }
  return 0;
}
