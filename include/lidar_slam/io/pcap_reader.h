#pragma once
// UDP datagrams out of a libpcap capture (pcap or pcapng, as tcpdump, Wireshark and VeloView
// write them): Ethernet (with VLAN tags), Linux cooked, raw IP and BSD loopback links, IPv4.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace lidar_slam {

struct UdpDatagram {
  const std::uint8_t* payload = nullptr;  ///< valid until the next call to next()
  std::size_t size = 0;                   ///< payload bytes captured
  std::uint16_t source_port = 0;
  std::uint16_t destination_port = 0;
  double capture_time = 0.0;  ///< seconds since the Unix epoch, the capturing host's clock
  std::uint64_t packet = 0;   ///< 1-based packet number in the file
  std::int64_t offset = -1;   ///< byte offset of the packet's record in the file
};

class PcapReader {
 public:
  /// Opens the capture; an input Error naming the file when libpcap cannot read it.
  explicit PcapReader(const std::string& path);
  ~PcapReader();
  PcapReader(const PcapReader&) = delete;
  PcapReader& operator=(const PcapReader&) = delete;

  /// The next UDP datagram; packets that are not IPv4/UDP (or are IP fragments) are skipped
  /// and counted. False at the end of the file; an input Error at the offset of a truncated
  /// or unreadable record.
  bool next(UdpDatagram& datagram);

  const std::string& path() const { return path_; }
  std::uint64_t packets() const { return packets_; }
  std::uint64_t skipped() const { return skipped_; }

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::string path_;
  int link_type_ = 0;
  std::uint64_t packets_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace lidar_slam
