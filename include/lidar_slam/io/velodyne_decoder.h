#pragma once
// Velodyne data packets (the 1206-byte UDP payload) into points, to the sensors' user manuals:
// 12 blocks of flag 0xFFEE, azimuth (0.01 degree) and 32 returns (distance, reflectivity),
// then a 4-byte timestamp (microseconds past the hour) and the return-mode and factory bytes.
// The model comes from the factory byte, never from a file name.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lidar_slam/common/scan.h"

namespace lidar_slam {

constexpr std::size_t kVelodyneDataBytes = 1206;
constexpr std::size_t kVelodynePositionBytes = 512;

enum class VelodyneModel { kHdl32e, kVlp16, kPuckHiRes, kVlp32c };
enum class VelodyneReturnMode { kStrongest, kLast, kDual };

/// The factory byte (offset 1205): 0x21 HDL-32E, 0x22 VLP-16 / Puck LITE, 0x24 Puck Hi-Res,
/// 0x28 VLP-32C; nullopt for any other sensor.
std::optional<VelodyneModel> velodyne_model_from_byte(std::uint8_t factory);
/// The return-mode byte (offset 1204): 0x37 strongest, 0x38 last, 0x39 dual.
std::optional<VelodyneReturnMode> velodyne_return_mode_from_byte(std::uint8_t mode);
const char* velodyne_model_name(VelodyneModel model);
const char* velodyne_return_mode_name(VelodyneReturnMode mode);
/// Beams of the model (16 or 32).
int velodyne_lasers(VelodyneModel model);

/// What the packet's trailer says.
struct VelodynePacketHeader {
  VelodyneModel model = VelodyneModel::kVlp16;
  VelodyneReturnMode mode = VelodyneReturnMode::kStrongest;
  std::uint32_t usec_past_hour = 0;  ///< time of the first firing of block 0, sensor clock
};

/// Checks a payload: size, block flags, a known factory and return-mode byte. Returns the
/// header, or the reason it is not a Velodyne data packet in `why`.
std::optional<VelodynePacketHeader> read_velodyne_header(const std::uint8_t* data, std::size_t size,
                                                         std::string& why);

/// One firing sequence: every laser once, at one base azimuth (dual returns: both returns of
/// that sequence). Sweeps are cut between sequences, so a sequence never straddles a cut.
struct VelodyneSequence {
  double azimuth_deg = 0.0;     ///< base azimuth, Velodyne convention (clockwise from forward)
  double time_s = 0.0;          ///< first firing, seconds after the packet's timestamp
  std::size_t first_point = 0;  ///< index of its first point in the decoded vector
  std::size_t no_return = 0;    ///< its firings with distance 0 (nothing came back)
};

/// The points of one packet in firing order, plus where each sequence starts.
struct VelodynePacketPoints {
  std::vector<Point> points;  ///< time: seconds after the packet's timestamp
  std::vector<VelodyneSequence> sequences;
};

/// Decodes a packet whose header read_velodyne_header accepted. Points are in the project's
/// sensor frame (x forward, y left, z up); ring 0 is the lowest beam.
void decode_velodyne_packet(const std::uint8_t* data, const VelodynePacketHeader& header,
                            VelodynePacketPoints& out);

/// Only the base azimuths and times of the sequences (what sweep cutting needs), cheaper than
/// decoding the points.
std::vector<VelodyneSequence> velodyne_sequences(const std::uint8_t* data,
                                                 const VelodynePacketHeader& header);

}  // namespace lidar_slam
