// The back end's accuracy targets on simulated sequences with exact ground truth, end to end
// through the CLI: `simulate`, `run`, `eval --gt-poses`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

/// The simulated sequences are shared by the tests of one process and removed when it ends.
const lidar_slam::testing::ProcessScratch process_scratch("lidar_slam_test_sim_drift_");
const fs::path& work_dir() { return process_scratch.root(); }

int shell(const std::string& cmd) {
  return lidar_slam::testing::shell_exit_code((cmd + " > /dev/null 2>&1").c_str());
}

fs::path simulate(const std::string& scenario, int frames) {
  const fs::path out = work_dir() / (scenario + "_" + std::to_string(frames));
  if (fs::exists(out / "poses.tum")) return out;
  fs::remove_all(out);
  EXPECT_EQ(shell(std::string(LIDAR_SLAM_BINARY) + " simulate --scenario " + LIDAR_SLAM_SOURCE_DIR +
                  "/data_samples/scenarios/" + scenario + ".yaml --frames " +
                  std::to_string(frames) + " --out " + out.string()),
            0);
  return out;
}

/// The scenario with every firing of a sweep seen from the pose at its own time, as a moving
/// spinning LiDAR sees it (the simulator's `sensor.motion_distortion`).
fs::path simulate_distorted(const std::string& scenario, int frames) {
  const fs::path out = work_dir() / (scenario + "_distorted_" + std::to_string(frames));
  if (fs::exists(out / "poses.tum")) return out;
  std::ifstream in(std::string(LIDAR_SLAM_SOURCE_DIR) + "/data_samples/scenarios/" + scenario +
                   ".yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("\nsensor:\n");
  EXPECT_NE(at, std::string::npos);
  text.insert(at + 9, "  motion_distortion: true\n");
  fs::create_directories(work_dir());
  const fs::path yaml = work_dir() / (scenario + "_distorted.yaml");
  std::ofstream(yaml) << text;
  fs::remove_all(out);
  EXPECT_EQ(shell(std::string(LIDAR_SLAM_BINARY) + " simulate --scenario " + yaml.string() +
                  " --frames " + std::to_string(frames) + " --out " + out.string()),
            0);
  return out;
}

/// Runs `method` on the sequence with `config` (default: the simulator's own); returns the
/// folder holding trajectory.tum and run.json.
fs::path run(const fs::path& sequence, const std::string& method, const fs::path& config = {},
             const std::string& tag = "") {
  const fs::path out = work_dir() / (sequence.filename().string() + "_" + method + tag);
  fs::remove_all(out);
  const fs::path cfg = config.empty() ? sequence / "config.yaml" : config;
  EXPECT_EQ(
      shell(std::string(LIDAR_SLAM_BINARY) + " run --quiet --config " + cfg.string() + " --input " +
            sequence.string() + " --ground " + method + " --out " + out.string()),
      0);
  return out;
}

/// The sequence's config with de-skew switched off.
fs::path config_without_deskew(const fs::path& sequence) {
  std::ifstream in(sequence / "config.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("deskew: true");
  EXPECT_NE(at, std::string::npos) << "the simulator turns de-skew on for distorted sweeps";
  if (at != std::string::npos) text.replace(at, 12, "deskew: false");
  const fs::path out = work_dir() / (sequence.filename().string() + "_no_deskew.yaml");
  std::ofstream(out) << text;
  return out;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

/// eval's result.json; the relative error over `rpe_delta_m` metres of path.
nlohmann::json evaluate(const fs::path& sequence, const fs::path& run_dir, double rpe_delta_m) {
  const fs::path eval = run_dir / "eval";
  EXPECT_EQ(shell(std::string(LIDAR_SLAM_BINARY) + " eval --trajectory " +
                  (run_dir / "trajectory.tum").string() + " --gt-poses " +
                  (sequence / "poses.tum").string() + " --rpe-delta " +
                  std::to_string(rpe_delta_m) + " --out " + eval.string()),
            0);
  const nlohmann::json r = read_json(eval / "result.json");
  std::printf("%s %s: drift %.3f %% of %.1f m, ATE %.3f m\n", sequence.filename().c_str(),
              run_dir.filename().c_str(), r["drift_pct"].get<double>(),
              r["distance_m"].get<double>(), r["ate_rmse_m"].get<double>());
  return r;
}

/// Final drift (% of distance) of a run against the simulator's poses.
double drift_pct(const fs::path& sequence, const fs::path& run_dir) {
  return evaluate(sequence, run_dir, 10.0)["drift_pct"].get<double>();
}

struct Position {
  double x, y, z;
};

std::vector<Position> read_tum_positions(const fs::path& p) {
  std::ifstream in(p);
  std::vector<Position> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    double t = 0, x = 0, y = 0, z = 0;
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf", &t, &x, &y, &z) == 4) out.push_back({x, y, z});
  }
  return out;
}

double step(const Position& a, const Position& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

/// The sequence's config with both solves on Ceres instead of the normal-equations solver.
/// The sequence's config with every `from` replaced by `to`, `count` times expected.
fs::path config_with(const fs::path& sequence, const std::string& from, const std::string& to,
                     int count, const std::string& suffix) {
  std::ifstream in(sequence / "config.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int replaced = 0;
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; ++replaced) {
    text.replace(at, from.size(), to);
  }
  EXPECT_EQ(replaced, count) << from;
  const fs::path out = work_dir() / (sequence.filename().string() + suffix + ".yaml");
  std::ofstream(out) << text;
  return out;
}

fs::path config_with_ceres(const fs::path& sequence) {
  // odometry.solver and mapping.solver
  return config_with(sequence, "solver: \"normal_equations\"", "solver: \"ceres\"", 2, "_ceres");
}

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Odometry and scan-to-map matching rank each point's kept candidates again instead of
// searching whenever they provably hold its nearest (FeatureSearches, CloudMatcher). That
// must change nothing: the trajectory is byte for byte the one of searching every point at
// every association.
TEST(SearchReuse, RankingKeptCandidatesGivesTheTrajectoryOfSearchingEveryTime) {
  const fs::path seq = simulate("campus_slopes", 200);
  // odometry.reuse_searches and mapping.reuse_searches
  const fs::path searching =
      config_with(seq, "reuse_searches: true", "reuse_searches: false", 2, "_searching");
  const std::string reused = file_text(run(seq, "refined") / "trajectory.kitti");
  const std::string searched =
      file_text(run(seq, "refined", searching, "_searching") / "trajectory.kitti");
  ASSERT_FALSE(reused.empty());
  EXPECT_TRUE(reused == searched) << "the trajectories differ";
}

// The hand-written minimiser takes Ceres' steps (tests/backend/test_pose_solver.cpp); over a
// whole run the two give the same trajectory (measured: within 4e-13 m on four sequences).
// Ceres stays the reference this pins the default to.
TEST(SolverChoice, CeresAndNormalEquationsGiveTheSameTrajectory) {
  const fs::path seq = simulate("demo", 60);
  const std::vector<Position> fast = read_tum_positions(run(seq, "refined") / "trajectory.tum");
  const std::vector<Position> ceres =
      read_tum_positions(run(seq, "refined", config_with_ceres(seq), "_ceres") / "trajectory.tum");
  ASSERT_EQ(fast.size(), 60U);
  ASSERT_EQ(ceres.size(), fast.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < fast.size(); ++i) worst = std::max(worst, step(fast[i], ceres[i]));
  EXPECT_LT(worst, 1e-6) << "metres between the two trajectories";
}

// Issue target: final drift under 1 % for refined. 200 frames: 34 m of campus (a ramp, turns,
// buildings, trees) and 118 m of the off-road trail (rolling ground, tilted mount).
// Measured 2026-12-13: campus_slopes 0.24 %, offroad_atv 0.57 %.
TEST(SimulatedDrift, RefinedStaysUnderOnePercentOnCampusSlopes) {
  const fs::path seq = simulate("campus_slopes", 200);
  EXPECT_LT(drift_pct(seq, run(seq, "refined")), 1.0);
}

TEST(SimulatedDrift, RefinedStaysUnderOnePercentOnOffroadAtv) {
  const fs::path seq = simulate("offroad_atv", 200);
  EXPECT_LT(drift_pct(seq, run(seq, "refined")), 1.0);
}

// Motion-distorted sweeps (each firing from the pose at its own time). De-skew must make the
// motion between nearby poses more accurate (the relative rotation error over 1 m of path) and
// must never make the estimate diverge: correcting each sweep once with the prior velocity fed
// the velocity error back with the opposite sign every frame (offroad_atv drifted 74 %).
// Measured 2026-12-13, refined, 200 frames, with / without de-skew: demo RPE(1 m) rotation
// 0.067 / 0.235 deg, final drift 0.32 / 0.11 %; offroad_atv 0.31 / 0.37 deg, 5.5 / 2.0 %.
// The final drift is worse with de-skew; docs/ALGORITHMS.md (back end, de-skew) says why it
// stays off by default.
/// One distorted sequence run with and without de-skew, evaluated with RPE over 1 m.
struct DeskewComparison {
  nlohmann::json with, without;
  double rpe_with = 0.0, rpe_without = 0.0;  ///< rotation, degrees
};

DeskewComparison compare_deskew(const std::string& scenario) {
  const fs::path seq = simulate_distorted(scenario, 200);
  DeskewComparison c;
  c.with = evaluate(seq, run(seq, "refined"), 1.0);
  c.without = evaluate(seq, run(seq, "refined", config_without_deskew(seq), "_no_deskew"), 1.0);
  c.rpe_with = c.with["rpe"]["rotation_rmse_deg"].get<double>();
  c.rpe_without = c.without["rpe"]["rotation_rmse_deg"].get<double>();
  std::printf("RPE rotation over 1 m: %.3f deg with de-skew, %.3f without\n", c.rpe_with,
              c.rpe_without);
  return c;
}

TEST(DistortedSweeps, DeskewMakesTheLocalMotionMoreAccurateOnTheDemoDrive) {
  const DeskewComparison c = compare_deskew("demo");
  EXPECT_LT(c.rpe_with, 0.5 * c.rpe_without);
  EXPECT_LT(c.with["rpe"]["rmse_m"].get<double>(), 0.5 * c.without["rpe"]["rmse_m"].get<double>());
  // The whole trajectory too (measured: ATE 0.018 m with de-skew, 0.066 m without). While
  // the first sweep stayed out of the map, the second frame's odometry-only pitch error
  // (0.11 deg) tilted the map and the trajectory sank: ATE 0.054 m, drift 0.35 %.
  EXPECT_LT(c.with["ate_rmse_m"].get<double>(), 0.5 * c.without["ate_rmse_m"].get<double>());
  EXPECT_LT(c.with["drift_pct"].get<double>(), 0.25);
}

TEST(DistortedSweeps, DeskewNeverDivergesOnTheOffroadTrail) {
  const DeskewComparison c = compare_deskew("offroad_atv");
  EXPECT_LT(c.rpe_with, c.rpe_without);
  EXPECT_LT(c.with["drift_pct"].get<double>(), 8.0);
}

// The corridor's first 400 frames (40 m between bare walls) leave the motion along its axis
// unobserved: no method may produce a NaN or jump, the weak direction must be reported, and
// the directions the walls and floor do observe (across the corridor) must stay right.
class CorridorDegeneracy : public ::testing::TestWithParam<std::string> {};

TEST_P(CorridorDegeneracy, FiniteSmoothPosesAndTheWeakDirectionReported) {
  const fs::path seq = simulate("indoor_corridor", 400);
  const fs::path out = run(seq, GetParam());
  const nlohmann::json r = read_json(out / "run.json");
  EXPECT_EQ(r["frames"].get<int>(), 400);
  EXPECT_GT(r["degenerate_frames"].get<int>(), 0);
  const std::vector<Position> est = read_tum_positions(out / "trajectory.tum");
  const std::vector<Position> truth = read_tum_positions(seq / "poses.tum");
  ASSERT_EQ(est.size(), 400U);
  ASSERT_EQ(truth.size(), 400U);
  double max_true_step = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    max_true_step = std::max(max_true_step, step(truth[i], truth[i - 1]));
  }
  for (std::size_t i = 0; i < est.size(); ++i) {
    ASSERT_TRUE(std::isfinite(est[i].x) && std::isfinite(est[i].y) && std::isfinite(est[i].z))
        << "frame " << i;
    if (i > 0) {
      EXPECT_LT(step(est[i], est[i - 1]), 3.0 * max_true_step) << "jump at frame " << i;
    }
    // The corridor runs along x from the start pose; y is observed by the walls.
    EXPECT_LT(std::abs(est[i].y - (truth[i].y - truth[0].y)), 0.2) << "frame " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, CorridorDegeneracy,
                         ::testing::Values("lego", "refined", "gpf"));

}  // namespace
