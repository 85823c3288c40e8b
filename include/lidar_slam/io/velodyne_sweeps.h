#pragma once
// Velodyne data packets, from a pcap capture or a bag of VelodyneScan messages, cut into
// sweeps at a fixed azimuth and read one sweep at a time.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "lidar_slam/io/recording_frames.h"
#include "lidar_slam/io/velodyne_decoder.h"

namespace lidar_slam {

/// One Velodyne payload and where it came from.
struct VelodyneDatagram {
  const std::uint8_t* payload = nullptr;  ///< valid until the stream's next call
  std::size_t size = 0;
  double host_time = 0.0;    ///< when the recording host received it (epoch seconds)
  std::int64_t offset = -1;  ///< byte offset of its record in the file (-1 when unknown)
  std::string where;         ///< "packet 12" or "message 3, packet 40": for messages
};

/// Payloads in file order. Only the data packets (1206 bytes) are returned.
class VelodynePacketStream {
 public:
  virtual ~VelodynePacketStream() = default;
  virtual bool next(VelodyneDatagram& datagram) = 0;
  /// Back to the first packet (reading a sweep before the current one).
  virtual void rewind() = 0;
  virtual const std::string& path() const = 0;
  /// What the stream skipped so far (other UDP traffic, position packets), for `info`.
  virtual std::string skipped_summary() const = 0;
};

/// The 1206-byte UDP payloads of a pcap capture.
std::unique_ptr<VelodynePacketStream> open_pcap_packets(const std::string& path);

/// The packets of the VelodyneScan messages on `topic` (empty: the bag's only topic of that
/// type) of a ROS 2 .db3 bag (the file or its folder).
std::unique_ptr<VelodynePacketStream> open_ros2_velodyne_packets(const std::string& path,
                                                                 const std::string& topic);

/// What the index pass found.
struct VelodyneCaptureSummary {
  VelodyneModel model = VelodyneModel::kVlp16;
  VelodyneReturnMode mode = VelodyneReturnMode::kStrongest;
  std::size_t data_packets = 0;
  double first_time = 0.0, last_time = 0.0;  ///< epoch seconds, packet clock (see time_source)
  /// Median of host time - packet time: how far the recording host's clock was from the
  /// sensor's (a GPS-synchronised sensor keeps UTC).
  double host_minus_sensor_s = 0.0;
  std::string skipped;  ///< the stream's skipped_summary()
};

class VelodyneSweeps : public RecordingFrames {
 public:
  /// Sweeps start where the base azimuth passes this (Velodyne convention, clockwise from
  /// forward): 180 = behind the sensor, as the sensor options' default sweep_start_deg.
  static constexpr double kCutAzimuthDeg = 180.0;

  /// Reads the whole stream once to index the sweeps; input Errors for packets that are not
  /// Velodyne data, a model change mid-stream, or no data packet at all.
  explicit VelodyneSweeps(std::unique_ptr<VelodynePacketStream> stream);
  ~VelodyneSweeps() override;

  std::size_t size() const override { return starts_.size(); }
  const std::vector<double>& stamps() const override { return stamps_; }
  const std::string& time_source() const override { return time_source_; }
  std::string frame_name(std::size_t i) const override;
  void read(std::size_t i, Scan& scan) const override;

  const VelodyneCaptureSummary& summary() const { return summary_; }

 private:
  struct Position {
    std::size_t packet = 0;    ///< index among the data packets
    std::size_t sequence = 0;  ///< firing sequence within that packet
  };
  /// The time of a sweep's first packet and that packet's clock count, from which the later
  /// packets' times follow.
  struct SweepClock {
    double packet_time = 0.0;
    std::uint32_t usec = 0;
  };
  struct Cursor;

  void index();
  bool advance() const;  // the cursor to the next data packet; false at the end
  void seek(std::size_t packet) const;
  void append(std::size_t packet_index, std::size_t from_seq, std::size_t to_seq, double stamp,
              Scan& scan) const;

  std::unique_ptr<VelodynePacketStream> stream_;
  std::vector<Position> starts_;
  std::vector<double> stamps_;
  std::vector<SweepClock> clocks_;
  std::string time_source_;
  VelodyneCaptureSummary summary_;
  // Reading state: the current packet, copied out of the stream.
  mutable std::mutex mutex_;
  mutable std::unique_ptr<Cursor> cursor_;
};

}  // namespace lidar_slam
