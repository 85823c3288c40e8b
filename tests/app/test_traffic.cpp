// Issue 24 end to end through the CLI on the simulator's urban_traffic_vlp16 (a street with
// parked and moving cars, a 10 s stop at a light while a truck passes): the estimate stays
// put while the ego stands, and run.json says per frame how much was dropped as moving.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "integration/cli_process.h"
#include "process_scratch.h"

namespace {

namespace fs = std::filesystem;

const lidar_slam::testing::ProcessScratch scratch("lidar_slam_test_traffic_");

// The first 180 frames hold the drive to the light and the whole stop (frames 78..176).
constexpr int kFrames = 180;

int shell(const std::string& cmd) {
  return lidar_slam::testing::shell_exit_code((cmd + " > /dev/null 2>&1").c_str());
}

const fs::path& sequence() {
  static const fs::path out = [] {
    const fs::path dir = scratch.root() / "urban_traffic_vlp16";
    EXPECT_EQ(shell(std::string(LIDAR_SLAM_BINARY) + " simulate --scenario " +
                    LIDAR_SLAM_SOURCE_DIR + "/data_samples/scenarios/urban_traffic_vlp16.yaml" +
                    " --frames " + std::to_string(kFrames) + " --out " + dir.string()),
              0);
    return dir;
  }();
  return out;
}

/// Runs refined on the sequence with its config, `from` replaced by `to` (when given).
fs::path run(const std::string& tag, const std::string& from = {}, const std::string& to = {}) {
  const fs::path cfg = scratch.root() / (tag + ".yaml");
  std::ifstream in(sequence() / "config.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  std::ofstream(cfg) << text;
  const fs::path out = scratch.root() / tag;
  // Without --strict a degraded run also exits 0.
  EXPECT_EQ(shell(std::string(LIDAR_SLAM_BINARY) + " run --quiet --config " + cfg.string() +
                  " --input " + sequence().string() + " --ground refined --out " + out.string()),
            0);
  return out;
}

struct Position {
  double x = 0, y = 0, z = 0;
};

std::vector<Position> positions(const fs::path& tum) {
  std::ifstream in(tum);
  std::vector<Position> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    double t = 0;
    Position p;
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf", &t, &p.x, &p.y, &p.z) == 4) out.push_back(p);
  }
  return out;
}

double distance(const Position& a, const Position& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

/// The frames [first, last] over which the simulator's pose does not change.
std::pair<std::size_t, std::size_t> the_stop(const std::vector<Position>& truth) {
  std::size_t first = 0, last = 0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    if (distance(truth[i], truth[i - 1]) > 1e-9) continue;
    if (last + 1 != i || first == 0) first = i - 1;
    last = i;
  }
  return {first, last};
}

/// The farthest the estimate strays, during the stop, from where it was when the ego stopped.
double drift_while_stopped(const fs::path& run_dir) {
  const std::vector<Position> truth = positions(sequence() / "poses.tum");
  const std::vector<Position> estimate = positions(run_dir / "trajectory.tum");
  EXPECT_EQ(estimate.size(), truth.size());
  const auto [first, last] = the_stop(truth);
  EXPECT_GE(last - first, 95U) << "the scenario's 10 s stop at the light";
  double worst = 0.0;
  for (std::size_t i = first; i <= last && i < estimate.size(); ++i) {
    worst = std::max(worst, distance(estimate[i], estimate[first]));
  }
  std::printf("stopped frames %zu..%zu: the estimate strays %.4f m\n", first, last, worst);
  return worst;
}

nlohmann::json run_json(const fs::path& run_dir) {
  std::ifstream in(run_dir / "run.json");
  return nlohmann::json::parse(in);
}

// Measured 2026-12-22: 4.5 mm with the shipped config, 5.0 mm with the moving-point filter
// (window 10).
TEST(TrafficStandstill, StandingAtTheLightWhileATruckPassesTheEstimateStaysPut) {
  const fs::path shipped = run("shipped");
  EXPECT_LT(drift_while_stopped(shipped), 0.02);
  const nlohmann::json r = run_json(shipped);
  ASSERT_EQ(r["moving_share_per_frame"].size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(r["moving_share_per_frame"][100].get<double>(), 0.0);  // the filter is off
  EXPECT_NE(r["moving_note"].get<std::string>().find("filter off"), std::string::npos);
}

TEST(TrafficStandstill, WithTheMovingPointFilterItStaysPutAndSaysWhatItDropped) {
  const fs::path filtered = run("filtered", "enabled: false  # drop points that move",
                                "enabled: true  # drop points that move");
  EXPECT_LT(drift_while_stopped(filtered), 0.02);
  const nlohmann::json r = run_json(filtered);
  const auto& shares = r["moving_share_per_frame"];
  ASSERT_EQ(shares.size(), static_cast<std::size_t>(kFrames));
  double most = 0.0;
  for (const auto& s : shares) {
    EXPECT_GE(s.get<double>(), 0.0);
    EXPECT_LE(s.get<double>(), 1.0);
    most = std::max(most, s.get<double>());
  }
  EXPECT_GT(most, 0.0) << "cars pass the ego: some points must be dropped";
  EXPECT_NE(r["moving_note"].get<std::string>().find("dropped as moving per frame"),
            std::string::npos);
}

}  // namespace
