#include "lidar_slam/io/nmea_sentence.h"

#include "csv_text.h"

namespace lidar_slam {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

std::uint8_t nmea_checksum(std::string_view body) {
  std::uint8_t sum = 0;
  for (const char c : body) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

std::string nmea_frame(std::string_view body) {
  return "$" + std::string(body) + csv_text::format("*%02X", nmea_checksum(body));
}

std::optional<NmeaBody> nmea_unframe(std::string_view line) {
  const std::string_view text = csv_text::trim(line);
  if (text.empty() || text.front() != '$') return std::nullopt;
  NmeaBody out;
  const std::size_t star = text.rfind('*');
  if (star == std::string_view::npos) {
    out.body = text.substr(1);
    out.checksum_ok = true;  // NMEA makes the checksum optional; nothing to verify
    return out;
  }
  out.body = text.substr(1, star - 1);
  out.has_checksum = true;
  const std::string_view hex = text.substr(star + 1);
  const int high = hex.size() == 2 ? hex_value(hex[0]) : -1;
  const int low = hex.size() == 2 ? hex_value(hex[1]) : -1;
  out.checksum_ok = high >= 0 && low >= 0 && (high * 16 + low) == nmea_checksum(out.body);
  return out;
}

}  // namespace lidar_slam
