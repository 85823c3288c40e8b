// The simulated RTK-GPS log against the true antenna path, through the io readers.
#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <filesystem>

#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/gps_writer.h"
#include "lidar_slam/sim/gps_simulator.h"
#include "lidar_slam/sim/simulation.h"
#include "sim_test_util.h"

namespace lidar_slam::sim {
namespace {

struct Errors {
  std::size_t fixed = 0, floating = 0;
};

/// Checks every fix of a read-back log against the true antenna path.
Errors check_log(const GpsLog& log, const Simulation& sim) {
  const GpsSpec& gps = sim.scenario().gps;
  const GeographicLib::LocalCartesian enu(gps.origin.lat, gps.origin.lon, gps.origin.alt);
  const double epoch0 = start_epoch(sim.scenario());
  Errors count;
  for (const GpsFix& fix : log.fixes) {
    const double t = fix.stamp - epoch0 - gps.clock_offset;
    // Stamps land on the 10 Hz grid (to the 1 ms of NMEA times).
    EXPECT_NEAR(t * gps.rate, std::round(t * gps.rate), 0.011) << fix.line;
    Eigen::Vector3d measured;
    enu.Forward(fix.lat_deg, fix.lon_deg, fix.alt_m, measured.x(), measured.y(), measured.z());
    const Eigen::Vector3d error = measured - sim.antenna_at(std::round(t * gps.rate) / gps.rate);
    EXPECT_EQ(fix.fix, fix_at(gps, std::round(t * gps.rate) / gps.rate));
    if (fix.fix == FixQuality::kRtkFixed) {
      ++count.fixed;
      EXPECT_LT(std::abs(error.x()), 5.0 * gps.sigma_horizontal) << fix.line;
      EXPECT_LT(std::abs(error.y()), 5.0 * gps.sigma_horizontal) << fix.line;
      EXPECT_LT(std::abs(error.z()), 5.0 * gps.sigma_vertical) << fix.line;
    } else {
      EXPECT_EQ(fix.fix, FixQuality::kRtkFloat);
      ++count.floating;
      EXPECT_LT(error.head<2>().norm(), 5.0 * gps.float_sigma_horizontal) << fix.line;
      EXPECT_LT(std::abs(error.z()), 5.0 * gps.float_sigma_vertical) << fix.line;
    }
  }
  return count;
}

TEST(Gps, LogRoundTripsThroughNmeaAndCsvWithinTheNoise) {
  Scenario scenario = test::load_sample("demo");
  scenario.gps.clock_offset = 0.25;
  const Simulation sim(scenario);
  // The same writers simulate_sequence uses, without rendering the frames.
  const std::string dir = test::fresh_dir("gps");
  std::filesystem::create_directories(dir);
  const std::vector<GpsFix> written = sim.gps(140, 1);
  write_nmea(dir + "/gps.nmea", written);
  write_gps_csv(dir + "/gps.csv", written);
  // demo: float 6-8 s, lost 11-12 s, 140 frames = 13.9 s at 10 Hz.
  const std::size_t epochs = 140, lost = 10, floating = 20;
  for (const char* file : {"gps.nmea", "gps.csv"}) {
    GpsReadOptions read;
    read.min_fix = FixQuality::kSingle;
    const GpsLog log = read_gps_log(dir + "/" + file, read);
    SCOPED_TRACE(file);
    ASSERT_EQ(log.fixes.size(), epochs - lost);
    const Errors count = check_log(log, sim);
    EXPECT_EQ(count.floating, floating);
    EXPECT_EQ(count.fixed, epochs - lost - floating);
    // The clock offset shows in the stamps.
    EXPECT_NEAR(log.fixes.front().stamp, 1714564800.25, 1e-3);
  }
}

TEST(Gps, NoiseMatchesTheConfiguredSigma) {
  GpsSpec spec;
  spec.sigma_horizontal = 0.02;
  spec.sigma_vertical = 0.04;
  Rng rng(3);
  const auto fixes = simulate_gps(
      spec, [](double t) { return Eigen::Vector3d(t, 2.0 * t, 1.0); }, 600.0, 0.0, rng);
  ASSERT_EQ(fixes.size(), 6001U);
  double ex = 0.0, ez = 0.0;
  for (const GpsFix& f : fixes) {
    ex += std::pow(f.enu.x() - f.stamp, 2);
    ez += std::pow(f.enu.z() - 1.0, 2);
  }
  EXPECT_NEAR(std::sqrt(ex / fixes.size()), 0.02, 0.002);
  EXPECT_NEAR(std::sqrt(ez / fixes.size()), 0.04, 0.004);
  // Geodetic and ENU agree through the origin.
  const GeographicLib::LocalCartesian enu(spec.origin.lat, spec.origin.lon, spec.origin.alt);
  double x, y, z;
  enu.Forward(fixes[100].lat_deg, fixes[100].lon_deg, fixes[100].alt_m, x, y, z);
  EXPECT_NEAR(x, fixes[100].enu.x(), 1e-6);
  EXPECT_NEAR(y, fixes[100].enu.y(), 1e-6);
  EXPECT_NEAR(z, fixes[100].enu.z(), 1e-6);
}

TEST(Gps, FloatBiasWandersSlowly) {
  GpsSpec spec;
  spec.float_stretches = {{0.0, 1e6}};
  spec.sigma_horizontal = 0.0;
  spec.sigma_vertical = 0.0;
  Rng rng(9);
  const auto fixes = simulate_gps(
      spec, [](double) { return Eigen::Vector3d::Zero(); }, 2000.0, 0.0, rng);
  double sq = 0.0, step = 0.0;
  for (std::size_t i = 1; i < fixes.size(); ++i) {
    sq += fixes[i].enu.x() * fixes[i].enu.x();
    step += std::abs(fixes[i].enu.x() - fixes[i - 1].enu.x());
  }
  EXPECT_NEAR(std::sqrt(sq / fixes.size()), spec.float_sigma_horizontal, 0.1);
  // Epoch-to-epoch changes are far below the bias itself: white noise of the same size
  // would change by 1.13 sigma on average, this Gauss-Markov bias by about 0.11 sigma.
  EXPECT_LT(step / fixes.size(), 0.2 * spec.float_sigma_horizontal);
  EXPECT_EQ(fixes[5].fix, FixQuality::kRtkFloat);
}

}  // namespace
}  // namespace lidar_slam::sim
