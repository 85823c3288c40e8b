// Velodyne packet decoding. The laser tables and firing timings are those of the user
// manuals (VLP-16 rev. E section 9.5 and appendix B, VLP-32C appendix A, HDL-32E appendix A):
// the time of a return = sequence index x sequence period + laser index x laser period, and
// its azimuth is interpolated between the block's azimuth and the next block's by that time,
// as the manuals prescribe for the ~0.2 degrees the head turns during a block.
#include "lidar_slam/io/velodyne_decoder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lidar_slam {
namespace {

constexpr std::size_t kBlocks = 12;
constexpr std::size_t kBlockBytes = 100;
constexpr std::size_t kReturnsPerBlock = 32;
constexpr std::uint16_t kBlockFlag = 0xEEFF;  // bytes FF EE read little-endian
constexpr double kPi = 3.14159265358979323846;

struct ModelTable {
  int lasers;
  int sequences_per_block;  // VLP-16 fires its 16 lasers twice per block
  double sequence_us;       // period of one firing sequence
  double laser_us;          // time between successive lasers of a sequence
  int lasers_per_firing;    // lasers fired together (VLP-32C fires pairs)
  double distance_unit_m;   // distance count -> metres
  std::array<double, 32> elevation_deg;
  std::array<double, 32> azimuth_offset_deg;  // per-laser horizontal offset (VLP-32C only)
};

// VLP-16 manual table 9-1: lasers interleave -15, 1, -13, 3 ... 15 degrees.
constexpr ModelTable kVlp16{
    16, 2, 55.296, 2.304, 1, 0.002, {-15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15},
    {}};
// Puck Hi-Res: the same timing over -10..10 degrees in 1.33-degree steps.
constexpr ModelTable kPuckHiRes{16,
                                2,
                                55.296,
                                2.304,
                                1,
                                0.002,
                                {-10.00, 0.67, -8.67, 2.00, -7.33, 3.33, -6.00, 4.67, -4.67, 6.00,
                                 -3.33, 7.33, -2.00, 8.67, -0.67, 10.00},
                                {}};
// HDL-32E manual appendix A: -30.67..10.67 degrees, interleaved.
constexpr ModelTable kHdl32e{
    32,
    1,
    46.080,
    1.152,
    1,
    0.002,
    {-30.67, -9.33,  -29.33, -8.00,  -28.00, -6.67,  -26.67, -5.33,  -25.33, -4.00,  -24.00,
     -2.67,  -22.67, -1.33,  -21.33, 0.00,   -20.00, 1.33,   -18.67, 2.67,   -17.33, 4.00,
     -16.00, 5.33,   -14.67, 6.67,   -13.33, 8.00,   -12.00, 9.33,   -10.67, 10.67},
    {}};
// VLP-32C manual table A-1: elevations and the horizontal offsets of the four columns.
constexpr ModelTable kVlp32c{
    32,
    1,
    55.296,
    2.304,
    2,
    0.004,
    {-25.000, -1.000, -1.667, -15.639, -11.310, 0.000,  -0.667, -8.843, -7.254, 0.333,  -0.333,
     -6.148,  -5.333, 1.333,  0.667,   -4.000,  -4.667, 1.667,  1.000,  -3.667, -3.333, 3.333,
     2.333,   -2.667, -3.000, 7.000,   4.667,   -2.333, -2.000, 15.000, 10.333, -1.333},
    {1.4, -4.2, 1.4, -1.4, 1.4, -1.4, 4.2, -1.4, 1.4, -4.2, 1.4, -1.4, 4.2, -1.4, 4.2, -1.4,
     1.4, -4.2, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4, 1.4, -1.4, 1.4, -4.2, 4.2, -1.4, 1.4, -1.4}};

const ModelTable& table_of(VelodyneModel model) {
  switch (model) {
    case VelodyneModel::kHdl32e:
      return kHdl32e;
    case VelodyneModel::kVlp16:
      return kVlp16;
    case VelodyneModel::kPuckHiRes:
      return kPuckHiRes;
    case VelodyneModel::kVlp32c:
      return kVlp32c;
  }
  return kVlp16;
}

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

const std::uint8_t* block_at(const std::uint8_t* data, std::size_t b) {
  return data + b * kBlockBytes;
}

// Ring of each laser: its rank by elevation (0 = lowest beam).
std::array<std::int16_t, 32> rings_of(const ModelTable& t) {
  std::array<std::int16_t, 32> ring{};
  for (int i = 0; i < t.lasers; ++i) {
    int below = 0;
    for (int j = 0; j < t.lasers; ++j) below += t.elevation_deg[j] < t.elevation_deg[i] ? 1 : 0;
    ring[i] = static_cast<std::int16_t>(below);
  }
  return ring;
}

// Blocks that share an azimuth: 2 in dual-return mode (last, then strongest), else 1.
std::size_t blocks_per_azimuth(const VelodynePacketHeader& h) {
  return h.mode == VelodyneReturnMode::kDual ? 2 : 1;
}

// Degrees the head turns over block group g: up to the next group's azimuth, or, for the
// last group, the turn of the group before (the manuals' rule for the packet's end).
double azimuth_gap_deg(const std::uint8_t* data, std::size_t group, std::size_t stride) {
  const std::size_t groups = kBlocks / stride;
  const std::size_t from = group + 1 < groups ? group : group - 1;
  const int a = u16(block_at(data, from * stride) + 2);
  const int b = u16(block_at(data, (from + 1) * stride) + 2);
  return ((b - a + 36000) % 36000) / 100.0;
}

struct Geometry {
  double azimuth_deg;  // base azimuth of the sequence
  double gap_deg;      // turn over one block group
  double time_us;      // sequence start after the packet's timestamp
};

Geometry sequence_geometry(const std::uint8_t* data, const ModelTable& t, std::size_t group,
                           int firing, std::size_t stride) {
  const double block_us = t.sequence_us * t.sequences_per_block;
  const double gap = azimuth_gap_deg(data, group, stride);
  const double azimuth = u16(block_at(data, group * stride) + 2) / 100.0;
  const double in_block = firing * t.sequence_us;
  return {azimuth + gap * in_block / block_us, gap, group * block_us + in_block};
}

Point make_point(double distance, double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * kPi / 180.0;
  const double az = azimuth_deg * kPi / 180.0;
  const double xy = distance * std::cos(el);
  Point p;
  // Velodyne azimuths turn clockwise from forward; the project's frame has y to the left.
  p.x = static_cast<float>(xy * std::cos(az));
  p.y = static_cast<float>(-xy * std::sin(az));
  p.z = static_cast<float>(distance * std::sin(el));
  return p;
}

struct SequenceContext {
  const ModelTable& table;
  const std::array<std::int16_t, 32>& rings;
  Geometry geometry;
};

// `twin`: in dual mode the block of the last return, when `block` holds the strongest; the
// sensor repeats an echo that is both, and the repeat is dropped so no point counts twice.
void decode_sequence_returns(const std::uint8_t* block, const std::uint8_t* twin, int firing,
                             const SequenceContext& c, VelodynePacketPoints& out) {
  const ModelTable& t = c.table;
  const double block_us = t.sequence_us * t.sequences_per_block;
  for (int l = 0; l < t.lasers; ++l) {
    const std::uint8_t* r = block + 4 + 3 * (firing * t.lasers + l);
    const std::uint16_t count = u16(r);
    if (twin != nullptr && u16(twin + (r - block)) == count) continue;
    if (count == 0) {
      ++out.sequences.back().no_return;
      continue;
    }
    const double laser_us = (l / t.lasers_per_firing) * t.laser_us;
    const double azimuth =
        c.geometry.azimuth_deg + c.geometry.gap_deg * laser_us / block_us + t.azimuth_offset_deg[l];
    Point p = make_point(count * t.distance_unit_m, t.elevation_deg[l], azimuth);
    p.intensity = r[2];
    p.ring = c.rings[l];
    p.time = static_cast<float>((c.geometry.time_us + laser_us) * 1e-6);
    out.points.push_back(p);
  }
}

}  // namespace

std::optional<VelodyneModel> velodyne_model_from_byte(std::uint8_t factory) {
  switch (factory) {
    case 0x21:
      return VelodyneModel::kHdl32e;
    case 0x22:
      return VelodyneModel::kVlp16;
    case 0x24:
      return VelodyneModel::kPuckHiRes;
    case 0x28:
      return VelodyneModel::kVlp32c;
    default:
      return std::nullopt;
  }
}

std::optional<VelodyneReturnMode> velodyne_return_mode_from_byte(std::uint8_t mode) {
  switch (mode) {
    case 0x37:
      return VelodyneReturnMode::kStrongest;
    case 0x38:
      return VelodyneReturnMode::kLast;
    case 0x39:
      return VelodyneReturnMode::kDual;
    default:
      return std::nullopt;
  }
}

const char* velodyne_model_name(VelodyneModel model) {
  switch (model) {
    case VelodyneModel::kHdl32e:
      return "HDL-32E";
    case VelodyneModel::kVlp16:
      return "VLP-16";
    case VelodyneModel::kPuckHiRes:
      return "Puck Hi-Res";
    case VelodyneModel::kVlp32c:
      return "VLP-32C";
  }
  return "?";
}

const char* velodyne_return_mode_name(VelodyneReturnMode mode) {
  switch (mode) {
    case VelodyneReturnMode::kStrongest:
      return "strongest";
    case VelodyneReturnMode::kLast:
      return "last";
    case VelodyneReturnMode::kDual:
      return "dual";
  }
  return "?";
}

int velodyne_lasers(VelodyneModel model) { return table_of(model).lasers; }

std::optional<VelodynePacketHeader> read_velodyne_header(const std::uint8_t* data, std::size_t size,
                                                         std::string& why) {
  if (size != kVelodyneDataBytes) {
    why = std::to_string(size) + " bytes, not the 1206 of a data packet";
    return std::nullopt;
  }
  for (std::size_t b = 0; b < kBlocks; ++b) {
    if (u16(block_at(data, b)) != kBlockFlag) {
      why = "block " + std::to_string(b) + " does not start with FF EE";
      return std::nullopt;
    }
  }
  const auto mode = velodyne_return_mode_from_byte(data[1204]);
  const auto model = velodyne_model_from_byte(data[1205]);
  if (!model || !mode) {
    char hex[64];
    std::snprintf(hex, sizeof hex, "return-mode byte 0x%02X, factory byte 0x%02X", data[1204],
                  data[1205]);
    why = std::string("unsupported sensor (") + hex +
          "; known: 0x21 HDL-32E, 0x22 VLP-16, 0x24 Puck Hi-Res, 0x28 VLP-32C)";
    return std::nullopt;
  }
  return VelodynePacketHeader{*model, *mode, u32(data + 1200)};
}

std::vector<VelodyneSequence> velodyne_sequences(const std::uint8_t* data,
                                                 const VelodynePacketHeader& header) {
  const ModelTable& t = table_of(header.model);
  const std::size_t stride = blocks_per_azimuth(header);
  std::vector<VelodyneSequence> out;
  for (std::size_t g = 0; g < kBlocks / stride; ++g) {
    for (int f = 0; f < t.sequences_per_block; ++f) {
      const Geometry geo = sequence_geometry(data, t, g, f, stride);
      out.push_back({std::fmod(geo.azimuth_deg, 360.0), geo.time_us * 1e-6, 0, 0});
    }
  }
  return out;
}

void decode_velodyne_packet(const std::uint8_t* data, const VelodynePacketHeader& header,
                            VelodynePacketPoints& out) {
  const ModelTable& t = table_of(header.model);
  static const std::array<std::array<std::int16_t, 32>, 4> kRings{
      rings_of(kHdl32e), rings_of(kVlp16), rings_of(kPuckHiRes), rings_of(kVlp32c)};
  const auto& rings = kRings[static_cast<std::size_t>(header.model)];
  const std::size_t stride = blocks_per_azimuth(header);
  out.points.clear();
  out.sequences.clear();
  for (std::size_t g = 0; g < kBlocks / stride; ++g) {
    for (int f = 0; f < t.sequences_per_block; ++f) {
      const SequenceContext c{t, rings, sequence_geometry(data, t, g, f, stride)};
      out.sequences.push_back({std::fmod(c.geometry.azimuth_deg, 360.0), c.geometry.time_us * 1e-6,
                               out.points.size(), 0});
      const std::uint8_t* first = block_at(data, g * stride);
      decode_sequence_returns(first, nullptr, f, c, out);
      if (stride == 2) decode_sequence_returns(block_at(data, g * stride + 1), first, f, c, out);
    }
  }
}

}  // namespace lidar_slam
