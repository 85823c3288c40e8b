// The Velodyne reader on real recordings (../shared/data/recordings, see its SOURCE.md): the
// HDL-32E capture's sweeps and GPS track, and the VLP-16/VLP-32C packets of two ROS 2 bags
// against the point clouds tier4's nebula driver decoded from the same packets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "expect_input_error.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/recording_info.h"
#include "lidar_slam/io/time_parse.h"
#include "lidar_slam/io/velodyne_sweeps.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::input_error_of;

const fs::path kRecordings =
    fs::path(LIDAR_SLAM_SOURCE_DIR) / ".." / "shared" / "data" / "recordings";
const std::string kHdl32 = (kRecordings / "velodyne_pcap" / "hdl32_example.pcap").string();
const fs::path kNebula = kRecordings / "velodyne_ros2_nebula";

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(VelodyneRecordings, Hdl32eCaptureGivesFullTurnsAtItsSpinRate) {
  const FrameSource source = FrameSource::open(kHdl32);
  ASSERT_EQ(source.size(), 6U);  // a partial turn, four full ones, a partial one
  EXPECT_TRUE(contains(source.time_source(), "HDL-32E"));
  // The head turns 0.1945 degrees per 46.08-us block (the packets' azimuths): 11.72 Hz, so
  // a turn is 85.3 ms and 1808.4 packets/s x 384 firings / 11.72 Hz = 59.2k firings.
  for (std::size_t i = 1; i + 1 < source.size(); ++i) {
    const Scan scan = source.read(i);
    const double period = source.stamps()[i + 1] - source.stamps()[i];
    EXPECT_NEAR(period, 0.0853, 0.0005) << i;
    const std::size_t firings = scan.points.size() + scan.dropped_origin;
    EXPECT_NEAR(static_cast<double>(firings), 59230.0, 600.0) << i;
    EXPECT_GT(scan.points.size(), 40000U);
    const auto [lo, hi] =
        std::minmax_element(scan.points.begin(), scan.points.end(),
                            [](const Point& a, const Point& b) { return a.time < b.time; });
    EXPECT_GE(lo->time, 0.F);
    EXPECT_LT(hi->time, period);
    std::int16_t top = 0;
    for (const Point& p : scan.points) top = std::max(top, p.ring);
    EXPECT_EQ(top, 31);
  }
  // Reading back out of order gives the same sweep (the reader rewinds).
  const Scan again = source.read(1);
  EXPECT_EQ(again.points.size(), source.read(1).points.size());
}

TEST(VelodyneRecordings, Hdl32eGprmcTrackIsOnTheSweepsClock) {
  const GpsLog log = read_gps_log(kHdl32);
  EXPECT_EQ(log.format, "velodyne-pcap");
  ASSERT_GE(log.fixes.size(), 1U);
  const GpsFix& fix = log.fixes.front();
  // $GPRMC,220243,A,3708.5809,N,12139.7813,W,...,111212: 37 + 8.5809/60, -(121 + 39.7813/60).
  EXPECT_NEAR(fix.lat_deg, 37.0 + 8.5809 / 60.0, 1e-9);
  EXPECT_NEAR(fix.lon_deg, -(121.0 + 39.7813 / 60.0), 1e-9);
  const double utc = days_from_civil(2012, 12, 11) * 86400.0 + 22 * 3600 + 2 * 60 + 43;
  EXPECT_EQ(fix.stamp, utc);
  EXPECT_EQ(fix.fix, FixQuality::kDgps);  // mode indicator D
  // The sensor's clock follows the GPS's PPS: its first sweep is within 2 s of the fix.
  const FrameSource source = FrameSource::open(kHdl32);
  EXPECT_NEAR(source.stamps().front(), utc, 2.0);
}

// SOURCE.md: velodyne_vlp16.pcap says HDL-32E in its factory byte; its packet rate is the
// VLP-16's, and info says so. The HDL-32E capture's rate fits its model.
TEST(VelodyneRecordings, InfoFlagsAPacketRateThatDoesNotFitTheModel) {
  const RecordingInfo odd =
      inspect_recording((kRecordings / "velodyne_pcap" / "velodyne_vlp16.pcap").string());
  EXPECT_EQ(odd.sensor, "HDL-32E, strongest return");
  EXPECT_TRUE(contains(odd.rate_note, "754 data packets/s, where a HDL-32E sends 1808"))
      << odd.rate_note;
  const RecordingInfo hdl = inspect_recording(kHdl32);
  EXPECT_TRUE(hdl.rate_note.empty()) << hdl.rate_note;
  EXPECT_EQ(hdl.frames, 6U);
  EXPECT_EQ(hdl.gps_fixes, 2U);
  EXPECT_EQ(hdl.gps_fixes_during_sweeps, 0U);  // 22:02:43 and :44, sweeps from :44.47
  ASSERT_EQ(hdl.commands.size(), 1U);          // run only: no GPS to compare against
  EXPECT_TRUE(contains(hdl.commands[0], "--config configs/hdl32e.yaml"));
}

// Nebula's VLP-16 cloud (binary PCD: x y z F4, intensity return_type U1, channel U2, azimuth
// elevation distance F4, time_stamp U4).
struct NebulaPoint {
  float x, y, z;
  int channel;
  std::uint32_t time_ns;  // nebula's time_stamp: since the packet's first firing
};

std::vector<NebulaPoint> read_nebula_pcd(const fs::path& path, std::size_t record) {
  const std::string bytes = read_bytes(path);
  const std::string marker = "DATA binary\n";
  const std::size_t at = bytes.find(marker);
  EXPECT_NE(at, std::string::npos);
  std::vector<NebulaPoint> out;
  for (std::size_t o = at + marker.size(); o + record <= bytes.size(); o += record) {
    NebulaPoint p{};
    std::memcpy(&p.x, bytes.data() + o, 4);
    std::memcpy(&p.y, bytes.data() + o + 4, 4);
    std::memcpy(&p.z, bytes.data() + o + 8, 4);
    std::uint16_t channel = 0;
    if (record >= 16) std::memcpy(&channel, bytes.data() + o + 14, 2);
    p.channel = record >= 16 ? channel : -1;
    p.time_ns = 0;
    if (record >= 32) std::memcpy(&p.time_ns, bytes.data() + o + 28, 4);
    out.push_back(p);
  }
  return out;
}

std::vector<Point> all_points(const FrameSource& source) {
  std::vector<Point> all;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Scan s = source.read(i);
    all.insert(all.end(), s.points.begin(), s.points.end());
  }
  return all;
}

double norm(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

// For each reference point, the decoded return it is: the same range (to 1 mm, under the
// 2-mm count) and elevation (z / range to 1e-3), on the same ring when the reference names
// its channel, the nearest such within 0.25 m. -1 when there is none.
std::vector<double> same_return_distances(const std::vector<Point>& mine,
                                          const std::vector<NebulaPoint>& ref) {
  constexpr double kCell = 0.25;
  auto key = [](double x, double y, double z) {
    return std::make_tuple(static_cast<long>(std::floor(x / kCell)),
                           static_cast<long>(std::floor(y / kCell)),
                           static_cast<long>(std::floor(z / kCell)));
  };
  std::map<std::tuple<long, long, long>, std::vector<const Point*>> grid;
  for (const Point& p : mine) grid[key(p.x, p.y, p.z)].push_back(&p);
  std::vector<double> out;
  for (const NebulaPoint& r : ref) {
    const double rr = norm(r.x, r.y, r.z);
    double best = -1.0;
    const auto [cx, cy, cz] = key(r.x, r.y, r.z);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({cx + dx, cy + dy, cz + dz});
          if (it == grid.end()) continue;
          for (const Point* p : it->second) {
            if (r.channel >= 0 && p->ring != r.channel) continue;
            const double pr = norm(p->x, p->y, p->z);
            if (std::abs(pr - rr) > 0.001 || std::abs(p->z / pr - r.z / rr) > 1e-3) continue;
            const double d = norm(p->x - r.x, p->y - r.y, p->z - r.z);
            if (best < 0 || d < best) best = d;
          }
        }
    out.push_back(best);
  }
  return out;
}

double largest(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

std::size_t unmatched(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::count(v.begin(), v.end(), -1.0));
}

// Nebula's frame is the project's (x forward, y left, z up), as atan2(y, x) = -azimuth in its
// cloud shows, so no conversion is needed. The packets are dual-return. Nebula's time_stamp
// (since the packet's first firing) numbers its blocks as if each were a firing of its own,
// k = time / 55.296 us: k mod 4 in {0, 1} are the last-return blocks of pairs 0-4, where
// both decoders follow the manual (interpolate by the firing time), and must agree to the
// millimetre. Elsewhere nebula turns the strongest-return block as a later firing (the
// manual fires both echoes at once) and leaves the last pair uninterpolated (the ROS
// driver's azimuth_diff = 0), so those are the same returns turned by up to one block's 0.4
// degrees (0.065 m at nebula's farthest 9.2 m).
TEST(VelodyneRecordings, Vlp16BagPacketsMatchNebulaPointForPoint) {
  const FrameSource source = FrameSource::open(
      (kNebula / "vlp16" / "1673400471837873222" / "1673400471837873222_0.db3").string());
  EXPECT_TRUE(contains(source.time_source(), "VLP-16"));
  EXPECT_TRUE(contains(source.time_source(), "dual"));
  const std::vector<NebulaPoint> ref =
      read_nebula_pcd(kNebula / "vlp16" / "1673400472138016708.pcd", 32);
  ASSERT_EQ(ref.size(), 14831U);
  const std::vector<double> d = same_return_distances(all_points(source), ref);
  std::vector<double> same_rule, other;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const std::uint32_t k = ref[i].time_ns / 55296;
    (k < 20 && k % 4 < 2 ? same_rule : other).push_back(d[i]);
  }
  std::cout << "VLP-16 vs nebula: " << ref.size() << " points, " << unmatched(d)
            << " without the same return; last returns of pairs 0-4: " << same_rule.size()
            << " points, largest distance " << largest(same_rule) * 1000
            << " mm; the rest: " << other.size() << " points, largest " << largest(other) * 1000
            << " mm\n";
  EXPECT_EQ(unmatched(d), 0U);
  EXPECT_GT(same_rule.size(), 12000U);
  EXPECT_LT(largest(same_rule), 0.0015);
  EXPECT_LT(largest(other), 0.065);
}

// Nebula's VLP-32C cloud is x y z only: every point is one of the decoded returns (same
// range and elevation); their azimuths differ by a per-laser constant (nebula's calibration
// file against the manual's nominal offsets), reported here.
TEST(VelodyneRecordings, Vlp32cBagPacketsMatchNebula) {
  const FrameSource source = FrameSource::open(
      (kNebula / "vlp32" / "1713492677464078412" / "1713492677464078412_0.db3").string());
  EXPECT_TRUE(contains(source.time_source(), "VLP-32C"));
  const std::vector<NebulaPoint> ref =
      read_nebula_pcd(kNebula / "vlp32" / "1713492677464078412.pcd", 12);
  ASSERT_EQ(ref.size(), 26216U);
  std::vector<double> d = same_return_distances(all_points(source), ref);
  const std::size_t missing = unmatched(d);
  std::sort(d.begin(), d.end());
  std::cout << "VLP-32C vs nebula: " << ref.size() << " points, " << missing
            << " without the same return; median distance " << d[d.size() / 2] * 1000
            << " mm, largest " << d.back() * 1000.0 << " mm\n";
  EXPECT_EQ(missing, 0U);
}

}  // namespace
}  // namespace lidar_slam
