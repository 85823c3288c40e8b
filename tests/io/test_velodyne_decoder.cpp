// Known answers for the Velodyne packet decoder, on packets built here to the manuals'
// layout, so each figure below follows from the manual's tables, not from the decoder.
#include "lidar_slam/io/velodyne_decoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lidar_slam {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A packet of 12 blocks whose azimuths step by `step` centidegrees from `start`.
std::vector<std::uint8_t> packet(std::uint8_t mode, std::uint8_t factory, int start, int step) {
  std::vector<std::uint8_t> p(kVelodyneDataBytes, 0);
  for (int b = 0; b < 12; ++b) {
    p[b * 100] = 0xFF;
    p[b * 100 + 1] = 0xEE;
    const int az = (start + step * b) % 36000;
    p[b * 100 + 2] = static_cast<std::uint8_t>(az & 0xFF);
    p[b * 100 + 3] = static_cast<std::uint8_t>(az >> 8);
  }
  const std::uint32_t usec = 1234567;
  for (int i = 0; i < 4; ++i) p[1200 + i] = static_cast<std::uint8_t>(usec >> (8 * i));
  p[1204] = mode;
  p[1205] = factory;
  return p;
}

void set_return(std::vector<std::uint8_t>& p, int block, int slot, int count, int intensity) {
  std::uint8_t* r = &p[block * 100 + 4 + 3 * slot];
  r[0] = static_cast<std::uint8_t>(count & 0xFF);
  r[1] = static_cast<std::uint8_t>(count >> 8);
  r[2] = static_cast<std::uint8_t>(intensity);
}

VelodynePacketPoints decode(const std::vector<std::uint8_t>& p) {
  std::string why;
  const auto h = read_velodyne_header(p.data(), p.size(), why);
  EXPECT_TRUE(h.has_value()) << why;
  VelodynePacketPoints out;
  decode_velodyne_packet(p.data(), *h, out);
  return out;
}

TEST(VelodyneDecoder, Vlp16ReturnLandsWhereTheManualPutsIt) {
  // Block 3, second firing (slot 16 + 5 = laser 5 at +5 degrees), 5000 counts = 10 m.
  std::vector<std::uint8_t> p = packet(0x37, 0x22, 9000, 40);
  set_return(p, 3, 16 + 5, 5000, 77);
  const VelodynePacketPoints out = decode(p);
  ASSERT_EQ(out.points.size(), 1U);
  const Point& pt = out.points[0];
  // Time: sequence 2*3+1 = 7 of 55.296 us, laser 5 of 2.304 us.
  const double t_us = 7 * 55.296 + 5 * 2.304;
  EXPECT_NEAR(pt.time, t_us * 1e-6, 1e-9);
  // Azimuth: block 3 at 90.00 + 3*0.40 degrees, then the 0.40-degree gap scaled by the time
  // since the block's first firing over the block's 110.592 us.
  const double az = (90.0 + 1.2 + 0.4 * (55.296 + 5 * 2.304) / 110.592) * kPi / 180.0;
  const double el = 5.0 * kPi / 180.0;
  EXPECT_NEAR(pt.x, 10.0 * std::cos(el) * std::cos(az), 1e-5);
  EXPECT_NEAR(pt.y, -10.0 * std::cos(el) * std::sin(az), 1e-5);
  EXPECT_NEAR(pt.z, 10.0 * std::sin(el), 1e-5);
  EXPECT_EQ(pt.ring, 10);  // +5 degrees is the 11th beam from the bottom (-15..15 by 2)
  EXPECT_EQ(pt.intensity, 77.F);
  ASSERT_EQ(out.sequences.size(), 24U);
  EXPECT_EQ(out.sequences[7].no_return, 15U);
}

TEST(VelodyneDecoder, Hdl32eAndVlp32cTablesAndTimings) {
  std::vector<std::uint8_t> hdl = packet(0x37, 0x21, 0, 17);
  set_return(hdl, 2, 0, 1000, 1);  // laser 0: -30.67 degrees, 2 mm counts
  const VelodynePacketPoints h = decode(hdl);
  ASSERT_EQ(h.points.size(), 1U);
  EXPECT_NEAR(h.points[0].z, 2.0 * std::sin(-30.67 * kPi / 180.0), 1e-5);
  EXPECT_NEAR(h.points[0].time, 2 * 46.08e-6, 1e-9);
  EXPECT_EQ(h.points[0].ring, 0);
  EXPECT_EQ(h.sequences.size(), 12U);

  std::vector<std::uint8_t> vlp32 = packet(0x37, 0x28, 0, 20);
  set_return(vlp32, 0, 3, 1000, 1);  // laser 3: -15.639 degrees, 4 mm counts, fired in pair 1
  const VelodynePacketPoints v = decode(vlp32);
  ASSERT_EQ(v.points.size(), 1U);
  EXPECT_NEAR(std::hypot(v.points[0].x, v.points[0].y, v.points[0].z), 4.0, 1e-5);
  EXPECT_NEAR(v.points[0].z, 4.0 * std::sin(-15.639 * kPi / 180.0), 1e-5);
  EXPECT_NEAR(v.points[0].time, 2.304e-6, 1e-10);
  // Azimuth: 0 + 0.20 * 2.304 / 55.296 degrees, plus laser 3's offset of -1.4 degrees.
  const double az = (0.2 * 2.304 / 55.296 - 1.4) * kPi / 180.0;
  EXPECT_NEAR(std::atan2(-v.points[0].y, v.points[0].x), az, 1e-6);
}

TEST(VelodyneDecoder, DualReturnKeepsBothEchoesButNotARepeat) {
  std::vector<std::uint8_t> p = packet(0x39, 0x22, 0, 0);
  for (int b = 0; b < 12; ++b) {  // dual: block pairs share an azimuth
    const int az = (b / 2) * 40;
    p[b * 100 + 2] = static_cast<std::uint8_t>(az & 0xFF);
    p[b * 100 + 3] = static_cast<std::uint8_t>(az >> 8);
  }
  set_return(p, 0, 0, 3000, 1);  // last echo
  set_return(p, 1, 0, 2000, 9);  // strongest echo, a different one: kept
  set_return(p, 0, 1, 2500, 1);
  set_return(p, 1, 1, 2500, 1);  // the same echo repeated: dropped
  const VelodynePacketPoints out = decode(p);
  ASSERT_EQ(out.points.size(), 3U);
  EXPECT_EQ(out.sequences.size(), 12U);               // 6 azimuths x 2 firings
  EXPECT_EQ(out.points[0].time, out.points[2].time);  // both echoes of one firing
}

TEST(VelodyneDecoder, RejectsWhatIsNotAKnownDataPacket) {
  std::string why;
  std::vector<std::uint8_t> p = packet(0x37, 0x22, 0, 20);
  EXPECT_FALSE(read_velodyne_header(p.data(), 1205, why));
  EXPECT_NE(why.find("1206"), std::string::npos);
  p[500] = 0;  // block 5's flag
  EXPECT_FALSE(read_velodyne_header(p.data(), p.size(), why));
  EXPECT_NE(why.find("block 5"), std::string::npos);
  p = packet(0x37, 0xA1, 0, 20);  // VLS-128: not decoded here
  EXPECT_FALSE(read_velodyne_header(p.data(), p.size(), why));
  EXPECT_NE(why.find("0xA1"), std::string::npos) << why;
}

}  // namespace
}  // namespace lidar_slam
