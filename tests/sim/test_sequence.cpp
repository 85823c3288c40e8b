// Whole sequences: labels against the geometry, ground truth against the route, and
// determinism of the written files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"
#include "lidar_slam/io/labels.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "lidar_slam/io/trajectory_io.h"
#include "lidar_slam/sim/simulation.h"
#include "sim_test_util.h"

namespace lidar_slam::sim {
namespace {

namespace fs = std::filesystem;

TEST(Sequence, GroundLabelledPointsLieOnTheTerrain) {
  // offroad_atv: rolling ground and a tilted mount; campus_slopes: ramps and roads;
  // indoor_corridor: a floor under a pitched sensor.
  for (const char* name : {"offroad_atv", "campus_slopes", "indoor_corridor"}) {
    const Scenario scenario = test::load_sample(name);
    const Simulation sim(scenario);
    const double sigma = scenario.sensor.noise_sigma;
    // Range noise moves a point along its ray; on ground of gradient g its height above the
    // ground changes by at most sigma * (1 + g) per sigma.
    const double tolerance = 5.0 * sigma * (1.0 + sim.world().terrain.max_gradient());
    const Trajectory truth = sim.ground_truth(25);
    std::size_t ground = 0, other = 0;
    for (int k : {0, 12, 24}) {
      const LidarFrame frame = sim.frame(k, 1);
      ASSERT_EQ(frame.points.size(), frame.labels.size());
      const Eigen::Isometry3d sensor_to_world = truth[k].pose * sim.mount();
      for (std::size_t i = 0; i < frame.points.size(); ++i) {
        const Point& p = frame.points[i];
        const Eigen::Vector3d w = sensor_to_world * Eigen::Vector3d(p.x, p.y, p.z);
        const double above = w.z() - sim.world().terrain.height(w.x(), w.y());
        if (is_ground_label(frame.labels[i])) {
          ++ground;
          ASSERT_LT(std::abs(above), tolerance) << name << " frame " << k << " point " << i;
        } else {
          ++other;
        }
      }
    }
    EXPECT_GT(ground, 5000U) << name;
    EXPECT_GT(other, 1000U) << name;
  }
}

TEST(Sequence, NonGroundClassesAreWhereTheScenarioPutThem) {
  const Simulation sim(test::load_sample("indoor_corridor"));
  // Frame 100: 10 m down the corridor, the low ceiling ahead and behind.
  const LidarFrame frame = sim.frame(100, 1);
  const Eigen::Isometry3d sensor_to_world = sim.ground_truth(101)[100].pose * sim.mount();
  std::size_t ceiling = 0;
  for (std::size_t i = 0; i < frame.points.size(); ++i) {
    const Point& p = frame.points[i];
    const Eigen::Vector3d w = sensor_to_world * Eigen::Vector3d(p.x, p.y, p.z);
    if (frame.labels[i] == label_id::kCeiling) {
      ++ceiling;
      ASSERT_NEAR(w.z(), 2.7, 0.15) << "corridor ceiling underside is at 2.7 m";
    }
    if (frame.labels[i] == label_id::kBuilding) {
      // Side walls face the corridor at |y| = 1.2 m, the end walls at x = -1.9 m and 55.9 m.
      const bool on_a_wall = std::abs(w.y()) > 1.1 || w.x() < -1.8 || w.x() > 39.8;
      ASSERT_TRUE(on_a_wall) << w.transpose();
    }
  }
  std::printf("corridor frame 100: %zu ceiling points of %zu\n", ceiling, frame.points.size());
  EXPECT_GT(ceiling, 100U);
}

TEST(Sequence, GroundTruthFollowsTheRoute) {
  const Scenario scenario = test::load_sample("demo");
  const Simulation sim(scenario);
  const int frames = sim.max_frames();
  const Trajectory truth = sim.ground_truth(frames);
  ASSERT_EQ(static_cast<int>(truth.size()), frames);
  // Horizontal distance travelled equals the route length up to the last frame.
  double travelled = 0.0;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    travelled += (truth[k].pose.translation() - truth[k - 1].pose.translation()).head<2>().norm();
  }
  const double t_last = sim.frame_time(frames - 1);
  EXPECT_NEAR(travelled, sim.path().distance_at(t_last), 0.01);
  EXPECT_GT(sim.path().distance_at(t_last), sim.path().length() - 0.2);
  // Speed 1.5 m/s everywhere: distance at time t is 1.5 t.
  EXPECT_NEAR(sim.path().distance_at(5.0), 7.5, 1e-3);
  // The route starts and ends at the first and last waypoint and passes each inner waypoint
  // at the middle of its turn (within the frame spacing).
  const auto& wps = scenario.path.waypoints;
  EXPECT_NEAR(truth.front().pose.translation().x(), wps.front().x, 1e-9);
  EXPECT_NEAR(truth.front().pose.translation().y(), wps.front().y, 1e-9);
  const double spacing = scenario.path.speed * sim.sensor().scan_period;
  const PathPoint end = sim.path().at(sim.path().length());
  EXPECT_NEAR(end.xy.x(), wps.back().x, 1e-9);
  EXPECT_NEAR(end.xy.y(), wps.back().y, 1e-9);
  EXPECT_LT((truth.back().pose.translation().head<2>() - end.xy).norm(), spacing);
  const double r = scenario.path.turn_radius;
  const Eigen::Vector2d corner(wps[1].x, wps[1].y);
  double nearest = 1e9;
  for (const StampedPose& p : truth) {
    nearest = std::min(nearest, (p.pose.translation().head<2>() - corner).norm());
  }
  EXPECT_NEAR(nearest, r * (std::sqrt(2.0) - 1.0), spacing / 2);
  // Heights follow the terrain (the ramp on the second leg) and the vehicle z axis is the
  // ground normal there.
  for (const StampedPose& p : truth) {
    const Eigen::Vector3d t = p.pose.translation();
    // The body rests on its wheels, so at the ramp's knee its centre is up to
    // gradient * wheelbase / 4 off the ground below it.
    ASSERT_NEAR(t.z(), sim.world().terrain.height(t.x(), t.y()), 0.03);
  }
  EXPECT_NEAR(truth.back().pose.translation().z(), 0.06 * 8.0, 0.01);
  // Stamps: epoch of start_time plus the frame period.
  EXPECT_DOUBLE_EQ(truth[0].stamp, 1714564800.0);
  EXPECT_NEAR(truth[10].stamp - truth[0].stamp, 1.0, 1e-6);
}

/// All regular files under dir, relative path -> bytes.
std::map<std::string, std::string> folder_bytes(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) {
      out[fs::relative(entry.path(), dir).string()] = test::read_bytes(entry.path().string());
    }
  }
  return out;
}

TEST(Sequence, FixedSeedReproducesEveryFileByteForByte) {
  const Scenario scenario = test::load_sample("demo");
  SimulateOptions options;
  options.frames = 6;
  const std::string dir_a = test::fresh_dir("repro_a"), dir_b = test::fresh_dir("repro_b");
  options.out_dir = dir_a;
  const SimulateSummary a = simulate_sequence(scenario, options);
  options.out_dir = dir_b;
  simulate_sequence(scenario, options);
  const auto bytes_a = folder_bytes(dir_a);
  const auto bytes_b = folder_bytes(dir_b);
  EXPECT_EQ(a.frames, 6);
  ASSERT_EQ(bytes_a.size(), 2U * 6U + 7U);  // frames, labels and 7 sequence files
  for (const auto& [name, content] : bytes_a) {
    ASSERT_TRUE(bytes_b.count(name)) << name;
    EXPECT_TRUE(content == bytes_b.at(name)) << name << " differs between two runs";
  }
}

TEST(Sequence, OtherSeedGivesOtherNoiseOverTheSameScene) {
  const Simulation sim(test::load_sample("demo"));
  const LidarFrame a = sim.frame(3, 1), b = sim.frame(3, 2);
  const LidarFrame a_again = sim.frame(3, 1);
  ASSERT_EQ(a.points.size(), a_again.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i].x, a_again.points[i].x);
  // Same scene: the point counts differ only by dropouts (0.5 %), the ranges by noise.
  EXPECT_NEAR(static_cast<double>(a.points.size()), static_cast<double>(b.points.size()),
              0.02 * a.points.size());
  std::size_t differing = 0;
  const std::size_t n = std::min(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < n; ++i) differing += a.points[i].x != b.points[i].x ? 1 : 0;
  EXPECT_GT(differing, n / 2);
}

TEST(Sequence, FolderIsAValidRunInput) {
  const Scenario scenario = test::load_sample("demo");
  SimulateOptions options;
  options.frames = 3;
  options.format = "pcd";
  options.out_dir = test::fresh_dir("layout");
  simulate_sequence(scenario, options);
  const fs::path dir = options.out_dir;
  for (const char* f : {"times.txt", "poses.tum", "poses.kitti", "gps.nmea", "gps.csv",
                        "config.yaml", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir.string() + ".partial"));
  // Points and labels read back, one label per point.
  const Scan scan = read_scan((dir / "frames" / "000002.pcd").string());
  const auto labels = read_labels((dir / "labels" / "000002.label").string());
  EXPECT_GT(scan.points.size(), 20000U);
  EXPECT_EQ(scan.points.size(), labels.size());
  // The written config loads and describes the simulated sensor.
  const Config config = load_config((dir / "config.yaml").string());
  EXPECT_EQ(config.sensor.rows, 16);
  EXPECT_EQ(config.ground.lego.ground_scan_index, 7);
  EXPECT_DOUBLE_EQ(config.sensor.mount.z, scenario.sensor.mount.z);
  EXPECT_DOUBLE_EQ(config.sensor.gps_antenna.z, scenario.sensor.lever_arm.z);
  // Times and poses agree.
  const Trajectory poses = read_tum((dir / "poses.tum").string());
  ASSERT_EQ(poses.size(), 3U);
  EXPECT_NEAR(poses[1].stamp, 1714564800.1, 1e-6);
  // The resolved scenario reproduces the run.
  const Scenario again = load_scenario((dir / "scenario.yaml").string());
  EXPECT_EQ(again.frames, 3);
  EXPECT_EQ(again.seed, scenario.seed);
}

TEST(Sequence, RefusesToReplaceAFolderThatIsNotASimulatorOutput) {
  const std::string dir = test::fresh_dir("foreign");
  fs::create_directories(dir);
  { std::ofstream(fs::path(dir) / "precious.txt") << "keep me"; }
  SimulateOptions options;
  options.frames = 1;
  options.out_dir = dir;
  EXPECT_THROW(simulate_sequence(test::load_sample("demo"), options), Error);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "precious.txt"));
}

TEST(Sequence, HdlModelsRender) {
  Scenario scenario = test::load_sample("demo");
  for (const char* model : {"hdl32e", "hdl64e"}) {
    scenario.sensor.model = model;
    const Simulation sim(scenario);
    const LidarFrame frame = sim.frame(0, 1);
    std::set<int> rings;
    for (const Point& p : frame.points) rings.insert(p.ring);
    EXPECT_EQ(static_cast<int>(rings.size()), sim.sensor().rows()) << model;
    const Config config = sim.run_config();
    validate_config(config, model);
    EXPECT_EQ(config.ground.lego.ground_scan_index, std::string(model) == "hdl64e" ? 50 : 20);
  }
}

TEST(Sequence, MotionDistortionMovesLaterFiringsAlongThePath) {
  Scenario scenario = test::load_sample("demo");
  scenario.sensor.noise_sigma = 0.0;
  scenario.sensor.dropout = 0.0;
  const Simulation still(scenario);
  scenario.sensor.motion_distortion = true;
  const Simulation moving(scenario);
  const LidarFrame a = still.frame(10, 1), b = moving.frame(10, 1);
  // The first column fires at the frame stamp in both; later columns differ.
  ASSERT_GT(a.points.size(), 100U);
  EXPECT_EQ(a.points[0].x, b.points[0].x);
  std::size_t moved = 0;
  const std::size_t n = std::min(a.points.size(), b.points.size());
  for (std::size_t i = n / 2; i < n; ++i) moved += a.points[i].x != b.points[i].x ? 1 : 0;
  EXPECT_GT(moved, n / 4);
}

}  // namespace
}  // namespace lidar_slam::sim
