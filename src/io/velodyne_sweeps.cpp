// Sweeps out of a stream of Velodyne data packets. The index pass keeps one entry per sweep
// (where it starts and when), so memory does not grow with the packets; a read decodes only
// the packets of its sweep.
#include "lidar_slam/io/velodyne_sweeps.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "lidar_slam/common/error.h"
#include "lidar_slam/io/pcap_reader.h"

namespace lidar_slam {

namespace {

constexpr double kHour = 3600.0;
constexpr std::uint32_t kHourUs = 3600000000U;
constexpr std::size_t kNoPacket = std::numeric_limits<std::size_t>::max();
// Every this many packets feed the host-vs-sensor clock median (bounded memory).
constexpr std::size_t kClockSampleEvery = 64;

// The sensor stamps each packet in microseconds past the hour (of UTC when a GPS feeds it
// its PPS). The hour itself is the recording host's, taken once from the first packet and
// carried over each wrap, so the times stay continuous whatever the two clocks' offset.
class PacketClock {
 public:
  double time(std::uint32_t usec, double host) {
    if (!started_) {
      hour_ = std::round((host - usec * 1e-6) / kHour) * kHour;
      started_ = true;
    } else if (static_cast<double>(usec) + 0.5 * kHourUs < previous_) {
      hour_ += kHour;
    }
    previous_ = usec;
    return hour_ + usec * 1e-6;
  }

 private:
  bool started_ = false;
  double hour_ = 0.0;
  double previous_ = 0.0;
};

// Turn past the cut, in [0, 360): it drops when the head passes the cut azimuth.
double phase_past_cut(double azimuth_deg) {
  const double p = std::fmod(azimuth_deg - VelodyneSweeps::kCutAzimuthDeg + 720.0, 360.0);
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

class PcapPackets : public VelodynePacketStream {
 public:
  explicit PcapPackets(const std::string& path)
      : path_(path), reader_(std::make_unique<PcapReader>(path)) {}

  bool next(VelodyneDatagram& d) override {
    UdpDatagram u;
    while (reader_->next(u)) {
      if (u.size == kVelodyneDataBytes) {
        d.payload = u.payload;
        d.size = u.size;
        d.host_time = u.capture_time;
        d.offset = u.offset;
        d.where = "packet " + std::to_string(u.packet);
        return true;
      }
      ++(u.size == kVelodynePositionBytes ? position_ : other_);
    }
    return false;
  }

  void rewind() override {
    reader_ = std::make_unique<PcapReader>(path_);
    position_ = other_ = 0;
  }

  const std::string& path() const override { return path_; }

  std::string skipped_summary() const override {
    return std::to_string(position_) + " position packets (512 bytes), " + std::to_string(other_) +
           " other UDP datagrams, " + std::to_string(reader_->skipped()) +
           " packets that are not IPv4/UDP";
  }

 private:
  std::string path_;
  std::unique_ptr<PcapReader> reader_;
  std::size_t position_ = 0;
  std::size_t other_ = 0;
};

}  // namespace

std::unique_ptr<VelodynePacketStream> open_pcap_packets(const std::string& path) {
  return std::make_unique<PcapPackets>(path);
}

struct VelodyneSweeps::Cursor {
  std::size_t packet = kNoPacket;  // index of the held packet among the data packets
  std::array<std::uint8_t, kVelodyneDataBytes> bytes{};
  VelodynePacketHeader header;
  VelodynePacketPoints points;
};

VelodyneSweeps::VelodyneSweeps(std::unique_ptr<VelodynePacketStream> stream)
    : stream_(std::move(stream)), cursor_(std::make_unique<Cursor>()) {
  index();
}

VelodyneSweeps::~VelodyneSweeps() = default;

namespace {

VelodynePacketHeader checked_header(const VelodyneDatagram& d, const std::string& path) {
  std::string why;
  const auto header = read_velodyne_header(d.payload, d.size, why);
  if (!header) throw_input_error_at_offset(path, d.offset, d.where + ": " + why);
  return *header;
}

}  // namespace

void VelodyneSweeps::index() {
  const std::string& path = stream_->path();
  PacketClock clock;
  std::vector<double> host_minus_sensor;
  VelodyneDatagram d;
  double previous_phase = -1.0;
  std::size_t k = 0;
  for (; stream_->next(d); ++k) {
    const VelodynePacketHeader h = checked_header(d, path);
    if (k == 0) {
      summary_.model = h.model;
      summary_.mode = h.mode;
    } else if (h.model != summary_.model || h.mode != summary_.mode) {
      throw_input_error_at_offset(
          path, d.offset,
          d.where + ": sensor changed mid-recording (" + velodyne_model_name(h.model) + ", " +
              velodyne_return_mode_name(h.mode) + " after " + velodyne_model_name(summary_.model) +
              ", " + velodyne_return_mode_name(summary_.mode) + ")");
    }
    const double t = clock.time(h.usec_past_hour, d.host_time);
    if (k % kClockSampleEvery == 0) host_minus_sensor.push_back(d.host_time - t);
    if (k == 0) summary_.first_time = t;
    if (t < summary_.last_time) {
      throw_input_error_at_offset(path, d.offset, d.where + ": packet time goes backwards");
    }
    summary_.last_time = t;
    const std::vector<VelodyneSequence> sequences = velodyne_sequences(d.payload, h);
    for (std::size_t s = 0; s < sequences.size(); ++s) {
      const double phase = phase_past_cut(sequences[s].azimuth_deg);
      const bool first = k == 0 && s == 0;
      if (first || phase < previous_phase) {
        const double stamp = t + sequences[s].time_s;
        if (!stamps_.empty() && !(stamp > stamps_.back())) {
          throw_input_error_at_offset(path, d.offset, d.where + ": sweep time does not increase");
        }
        starts_.push_back({k, s});
        stamps_.push_back(stamp);
        clocks_.push_back({t, h.usec_past_hour});
      }
      previous_phase = phase;
    }
  }
  summary_.data_packets = k;
  summary_.skipped = stream_->skipped_summary();
  if (k == 0) {
    throw_input_error(path, -1,
                      "no Velodyne data packet (1206-byte UDP payload) in it: " + summary_.skipped);
  }
  stream_->rewind();  // reads start from the first packet
  summary_.host_minus_sensor_s = median(host_minus_sensor);
  char text[160];
  std::snprintf(text, sizeof text, "; recording host minus sensor clock: median %.3f s",
                summary_.host_minus_sensor_s);
  time_source_ = std::string(velodyne_model_name(summary_.model)) + " (" +
                 velodyne_return_mode_name(summary_.mode) + " return)" +
                 " packet clock (microseconds past the hour, in the hour of the recording "
                 "host's clock)" +
                 text + "; sweeps cut at azimuth 180 (behind the sensor)";
}

std::string VelodyneSweeps::frame_name(std::size_t i) const {
  return stream_->path() + " (sweep " + std::to_string(i) + ")";
}

bool VelodyneSweeps::advance() const {
  VelodyneDatagram d;
  if (!stream_->next(d)) return false;
  cursor_->header = checked_header(d, stream_->path());
  std::memcpy(cursor_->bytes.data(), d.payload, kVelodyneDataBytes);
  cursor_->packet = cursor_->packet == kNoPacket ? 0 : cursor_->packet + 1;
  decode_velodyne_packet(cursor_->bytes.data(), cursor_->header, cursor_->points);
  return true;
}

void VelodyneSweeps::seek(std::size_t packet) const {
  if (cursor_->packet != kNoPacket && cursor_->packet > packet) {
    stream_->rewind();
    cursor_->packet = kNoPacket;
  }
  while (cursor_->packet == kNoPacket || cursor_->packet < packet) {
    if (!advance()) {
      throw_input_error(stream_->path(), -1,
                        "the recording changed while it was read (packet " +
                            std::to_string(packet) + " is gone)");
    }
  }
}

void VelodyneSweeps::append(std::size_t sweep, std::size_t from_seq, std::size_t to_seq,
                            double stamp, Scan& scan) const {
  const SweepClock& c = clocks_[sweep];
  const std::uint32_t turned = (cursor_->header.usec_past_hour + kHourUs - c.usec) % kHourUs;
  const double packet_time = c.packet_time + turned * 1e-6;
  const VelodynePacketPoints& pp = cursor_->points;
  to_seq = std::min(to_seq, pp.sequences.size());
  for (std::size_t s = from_seq; s < to_seq; ++s) {
    const std::size_t end =
        s + 1 < pp.sequences.size() ? pp.sequences[s + 1].first_point : pp.points.size();
    for (std::size_t j = pp.sequences[s].first_point; j < end; ++j) {
      Point p = pp.points[j];
      p.time = static_cast<float>(packet_time + p.time - stamp);
      scan.points.push_back(p);
    }
    scan.dropped_origin += pp.sequences[s].no_return;
  }
}

void VelodyneSweeps::read(std::size_t i, Scan& scan) const {
  if (i >= starts_.size()) {
    throw Error(ErrorKind::kInternal, "sweep " + std::to_string(i) + " of " +
                                          std::to_string(starts_.size()) + " requested");
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  const Position start = starts_[i];
  const Position end = i + 1 < starts_.size() ? starts_[i + 1] : Position{kNoPacket, 0};
  scan.points.clear();
  scan.dropped_nonfinite = scan.dropped_origin = 0;
  scan.has_ring = scan.has_time = true;
  scan.path = frame_name(i);
  scan.index = i;
  scan.stamp = stamps_[i];
  seek(start.packet);
  for (;;) {
    const std::size_t k = cursor_->packet;
    const std::size_t from = k == start.packet ? start.sequence : 0;
    const std::size_t to = k == end.packet ? end.sequence : kNoPacket;
    append(i, from, to, stamps_[i], scan);
    if (k == end.packet || !advance()) break;
  }
}

}  // namespace lidar_slam
