#pragma once
// The framing of an NMEA 0183 sentence: "$" body "*hh", hh the XOR of the body's bytes.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lidar_slam {

/// XOR of every byte of the body (the text between '$' and '*').
std::uint8_t nmea_checksum(std::string_view body);

/// "$" + body + "*" + two upper-case hex digits.
std::string nmea_frame(std::string_view body);

struct NmeaBody {
  std::string_view body;  ///< between '$' and '*' (or the end when there is no checksum)
  bool has_checksum = false;
  bool checksum_ok = false;  ///< true also when there is no checksum to check
};

/// Splits a sentence line; nullopt when the line does not start with '$'.
std::optional<NmeaBody> nmea_unframe(std::string_view line);

}  // namespace lidar_slam
