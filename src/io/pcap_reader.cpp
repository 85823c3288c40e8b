#include "lidar_slam/io/pcap_reader.h"

#include <pcap/pcap.h>

#include <cstdio>
#include <optional>

#include "lidar_slam/common/error.h"

namespace lidar_slam {

struct PcapReader::Handle {
  pcap_t* pcap = nullptr;
  ~Handle() {
    if (pcap != nullptr) pcap_close(pcap);
  }
};

namespace {

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

constexpr std::uint16_t kEtherIpv4 = 0x0800;
constexpr std::uint16_t kEtherVlan = 0x8100;
constexpr std::uint16_t kEtherQinQ = 0x88A8;

// Where the IPv4 header starts for the link type, or nullopt when the frame is not IPv4.
std::optional<std::size_t> ipv4_start(int link, const std::uint8_t* p, std::size_t n) {
  switch (link) {
    case DLT_EN10MB: {
      std::size_t at = 12;
      while (at + 2 <= n && (be16(p + at) == kEtherVlan || be16(p + at) == kEtherQinQ)) at += 4;
      if (at + 2 > n || be16(p + at) != kEtherIpv4) return std::nullopt;
      return at + 2;
    }
    case DLT_LINUX_SLL:
      if (n < 16 || be16(p + 14) != kEtherIpv4) return std::nullopt;
      return 16;
    case DLT_LINUX_SLL2:
      if (n < 20 || be16(p) != kEtherIpv4) return std::nullopt;
      return 20;
    case DLT_NULL:
    case DLT_LOOP:
      return n >= 4 ? std::optional<std::size_t>(4) : std::nullopt;
    default:  // DLT_RAW and friends: the frame is the IP packet
      return 0;
  }
}

bool link_supported(int link) {
  return link == DLT_EN10MB || link == DLT_LINUX_SLL || link == DLT_LINUX_SLL2 ||
         link == DLT_NULL || link == DLT_LOOP || link == DLT_RAW || link == DLT_IPV4;
}

// The UDP payload inside an IPv4 packet; false for other protocols and for fragments (a
// Velodyne packet fits one Ethernet frame, so a fragment is never one).
bool udp_payload(const std::uint8_t* ip, std::size_t n, UdpDatagram& d) {
  if (n < 20 || (ip[0] >> 4) != 4 || ip[9] != 17) return false;
  const std::size_t ihl = static_cast<std::size_t>(ip[0] & 0x0F) * 4;
  const std::uint16_t fragment = be16(ip + 6);
  if ((fragment & 0x3FFF) != 0 || ihl < 20 || n < ihl + 8) return false;
  const std::uint8_t* udp = ip + ihl;
  const std::size_t length = be16(udp + 4);
  if (length < 8) return false;
  d.source_port = be16(udp);
  d.destination_port = be16(udp + 2);
  d.payload = udp + 8;
  d.size = std::min(length - 8, n - ihl - 8);
  return true;
}

}  // namespace

PcapReader::PcapReader(const std::string& path) : handle_(std::make_unique<Handle>()), path_(path) {
  char error[PCAP_ERRBUF_SIZE] = {0};
  handle_->pcap =
      pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, error);
  if (handle_->pcap == nullptr) {
    throw_input_error(path, -1, std::string("not a readable pcap capture: ") + error);
  }
  link_type_ = pcap_datalink(handle_->pcap);
  if (!link_supported(link_type_)) {
    const char* name = pcap_datalink_val_to_name(link_type_);
    throw_input_error(path, -1,
                      std::string("link type ") + (name ? name : std::to_string(link_type_)) +
                          " is not supported (Ethernet, Linux cooked, raw IP, loopback)");
  }
}

PcapReader::~PcapReader() = default;

bool PcapReader::next(UdpDatagram& d) {
  for (;;) {
    const long at = std::ftell(pcap_file(handle_->pcap));
    pcap_pkthdr* header = nullptr;
    const std::uint8_t* frame = nullptr;
    const int status = pcap_next_ex(handle_->pcap, &header, &frame);
    if (status == PCAP_ERROR_BREAK) return false;
    if (status != 1) {
      throw_input_error_at_offset(
          path_, at,
          "packet " + std::to_string(packets_ + 1) + " unreadable: " + pcap_geterr(handle_->pcap));
    }
    ++packets_;
    const auto ip = ipv4_start(link_type_, frame, header->caplen);
    if (ip && udp_payload(frame + *ip, header->caplen - *ip, d)) {
      d.capture_time = static_cast<double>(header->ts.tv_sec) + header->ts.tv_usec * 1e-9;
      d.packet = packets_;
      d.offset = at;
      return true;
    }
    ++skipped_;
  }
}

}  // namespace lidar_slam
