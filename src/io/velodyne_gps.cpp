#include "lidar_slam/io/velodyne_gps.h"

#include <cstring>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/pcap_reader.h"
#include "lidar_slam/io/velodyne_decoder.h"
#include "nmea_lines.h"

namespace lidar_slam {
namespace {

// HDL-32E manual table 7-1 and VLP-16 manual 9.3.2: the sentence starts at byte 206 and is
// padded with zeros up to byte 333.
constexpr std::size_t kNmeaOffset = 206;
constexpr std::size_t kNmeaEnd = 334;

std::string sentence_in(const UdpDatagram& d) {
  const char* text = reinterpret_cast<const char*>(d.payload) + kNmeaOffset;
  std::size_t n = 0;
  while (n < kNmeaEnd - kNmeaOffset && text[n] != '\0' && text[n] != '\r' && text[n] != '\n') ++n;
  return std::string(text, n);
}

}  // namespace

GpsLog read_velodyne_pcap_gps(const std::string& path, const GpsReadOptions& options) {
  PcapReader reader(path);
  std::vector<csv_text::TextLine> lines;
  std::size_t position_packets = 0, repeats = 0, empty = 0;
  UdpDatagram d;
  while (reader.next(d)) {
    if (d.size != kVelodynePositionBytes) continue;
    ++position_packets;
    std::string sentence = sentence_in(d);
    if (sentence.empty()) {
      ++empty;
    } else if (!lines.empty() && lines.back().text == sentence) {
      ++repeats;
    } else {
      lines.push_back({static_cast<std::size_t>(d.packet), std::move(sentence)});
    }
  }
  if (position_packets == 0) {
    throw_input_error(path, -1,
                      "no Velodyne position packet (512-byte UDP payload) among its " +
                          std::to_string(reader.packets()) + " packets: no GPS track to read");
  }
  if (lines.empty()) {
    throw_input_error(path, -1,
                      "its " + std::to_string(position_packets) +
                          " position packets carry no NMEA sentence (no GPS was connected)");
  }
  GpsLog log = read_nmea_lines(path, lines, options);
  log.format = "velodyne-pcap";
  log.notes.push_back(std::to_string(position_packets) + " position packets: " +
                      std::to_string(lines.size()) + " sentences, " + std::to_string(repeats) +
                      " repeats of the previous one, " + std::to_string(empty) + " empty");
  return log;
}

}  // namespace lidar_slam
