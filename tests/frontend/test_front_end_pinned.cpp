// The front end's outputs pinned to a digest, so a speed-up cannot silently change them: every
// ground label, segment label and feature (cell, curvature, position to 0.1 mm), per method,
// on a ray-cast VLP-16 room and on two real KITTI HDL-64E scans.
//
// When a change to the algorithms is meant to change the outputs, re-run this test and paste
// the printed digests here, saying in the commit which outputs changed and why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "frontend/synthetic_scene.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/io/point_cloud_io.h"

namespace lidar_slam {
namespace {

/// FNV-1a over 64-bit words.
class Digest {
 public:
  void add(std::int64_t value) {
    for (int byte = 0; byte < 8; ++byte) {
      hash_ ^= static_cast<std::uint64_t>(value >> (8 * byte)) & 0xFFU;
      hash_ *= 0x100000001b3ULL;
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

/// Millimetre tenths: coarse enough to ignore the last bit of a float, fine enough that any
/// other point is a different number.
std::int64_t tenth_mm(float metres) { return std::llround(static_cast<double>(metres) * 1e4); }

void add_cloud(const FeatureCloud& cloud, Digest& d) {
  d.add(static_cast<std::int64_t>(cloud.size()));
  for (const FeaturePoint& f : cloud) {
    d.add(f.row);
    d.add(f.col);
    d.add(f.ground);
    d.add(tenth_mm(f.curvature));
    for (int axis = 0; axis < 3; ++axis) d.add(tenth_mm(f.p[axis]));
    d.add(tenth_mm(f.time));
  }
}

std::uint64_t digest(const FrontEndResult& r) {
  Digest d;
  for (GroundLabel label : r.ground.cells) d.add(static_cast<int>(label));
  for (int label : r.segment) d.add(label);
  const Features& f = r.features;
  for (const FeatureCloud* cloud : {&f.sharp, &f.less_sharp, &f.flat, &f.less_flat, &f.outliers}) {
    add_cloud(*cloud, d);
  }
  return d.value();
}

std::string counts(const Features& f) {
  return std::to_string(f.sharp.size()) + "/" + std::to_string(f.less_sharp.size()) + "/" +
         std::to_string(f.flat.size()) + "/" + std::to_string(f.less_flat.size()) + "/" +
         std::to_string(f.outliers.size());
}

struct Expected {
  const char* method;
  const char* counts;  ///< sharp/less_sharp/flat/less_flat/outliers
  std::uint64_t digest;
};

/// `previous` is processed first into the result that is then reused for `scan`: the reusing
/// overload must give the same outputs whatever its storage held.
void check(const Config& config, const Scan& scan, const Scan& previous,
           const std::vector<Expected>& expected, const std::string& what) {
  for (const Expected& e : expected) {
    const FrontEnd front_end(config, e.method);
    const FrontEndResult r = front_end.process(scan);
    const std::uint64_t got = digest(r);
    std::printf("%s %s: {\"%s\", \"%s\", 0x%016llxULL}\n", what.c_str(), e.method, e.method,
                counts(r.features).c_str(), static_cast<unsigned long long>(got));
    EXPECT_EQ(counts(r.features), e.counts) << what << " " << e.method;
    EXPECT_EQ(got, e.digest) << what << " " << e.method;

    FrontEndResult reused;
    front_end.process(previous, reused);
    front_end.process(scan, reused);
    EXPECT_EQ(digest(reused), got) << what << " " << e.method << ", reused result";
  }
}

TEST(FrontEndPinned, Vlp16Room) {
  Config config;
  config.sensor = test::vlp16();
  config.sensor.mount.z = 0.7;
  config.ground.gpf.sensor_height = 0.7;
  const Scan scan = test::simulate(config.sensor, test::room_scene()).scan;
  const Scan empty_floor = test::simulate(config.sensor, test::Scene{}).scan;
  check(config, scan, empty_floor,
        {{"lego", "75/89/140/3701/13", 0x1329025a30d71746ULL},
         {"refined", "74/90/126/3724/13", 0x39441bebd2ab32d9ULL},
         {"gpf", "66/78/148/3694/13", 0x4837a6631c9f44f5ULL}},
        "vlp16 room");
}

TEST(FrontEndPinned, KittiScans) {
  const std::filesystem::path dir = std::filesystem::path(LIDAR_SLAM_DATA_DIR) /
                                    "kitti_2011_09_26_drive_0005/velodyne_points/data";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "real data not unpacked in " << dir;
  const Config config =
      load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml");
  const Scan first = read_pcd((dir / "0000000000.pcd").string());
  const Scan later = read_pcd((dir / "0000000100.pcd").string());
  check(config, first, later,
        {{"lego", "446/1591/811/20604/1833", 0x7bfccb0a00bbd226ULL},
         {"refined", "466/1757/788/19977/1781", 0xa3516cd1fd488700ULL},
         {"gpf", "451/1702/819/20251/1786", 0x6969fcad94263ccbULL}},
        "kitti 0");
  check(config, later, first,
        {{"lego", "517/1799/719/18869/1954", 0x86725b779048f3c8ULL},
         {"refined", "538/2053/666/17882/1896", 0x4275c75020a20ce7ULL},
         {"gpf", "492/1905/749/18253/1922", 0x3350cda0c1c59147ULL}},
        "kitti 100");
}

}  // namespace
}  // namespace lidar_slam
