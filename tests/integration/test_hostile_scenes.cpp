// Scenes that break naive SLAM: missing, tiny, degenerate or repeated sweeps and a gap in
// time. None may crash or put a NaN into the trajectory; every frame keeps a pose, within
// bounds from the ground truth (tracked scenes), or held and reported as skipped (blind ones). Each
// scene runs through run_slam exactly as `lidar_slam run` does, on .bin folders made by
// hostile_scene.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hostile_scene.h"
#include "lidar_slam/app/run_job.h"
#include "lidar_slam/config/config.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using hostile::Scene;
using hostile::Sequence;

constexpr int kFrames = 12;
constexpr double kStep = 0.5;  // metres per frame: 5 m/s at 10 Hz

fs::path scratch(const std::string& name) {
  return fs::path(LIDAR_SLAM_DATA_DIR).parent_path() / "test_scratch" / "hostile" / name;
}

Config vlp16_config() {
  return load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml");
}

RunSummary run(Sequence& seq, const std::string& name, const std::string& ground = "") {
  hostile::write_sequence(seq, scratch(name) / "input");
  RunRequest request;
  request.input = seq.dir.string();
  request.out_dir = (scratch(name) / "out").string();
  request.force = true;
  request.quiet = true;
  request.ground_method = ground;
  fs::remove_all(request.out_dir);
  return run_slam(vlp16_config(), request);
}

// The outcome every hostile scene must have: a finite pose for every frame, in memory and in
// the written TUM file, and no jump to absurd places (the sensor moves < 1 m per frame).
void expect_sane(const RunSummary& s, std::size_t frames, const std::string& name) {
  ASSERT_EQ(s.trajectory.size(), frames) << name;
  EXPECT_TRUE(s.complete);
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    const Eigen::Matrix4d m = s.trajectory[i].pose.matrix();
    ASSERT_TRUE(m.allFinite()) << name << ": frame " << i << " pose\n" << m;
    EXPECT_LT(s.trajectory[i].pose.translation().norm(), 100.0) << name << ": frame " << i;
  }
  std::ifstream tum(scratch(name) / "out" / "trajectory.tum");
  ASSERT_TRUE(tum) << name;
  std::size_t lines = 0;
  for (std::string line; std::getline(tum, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++lines;
    EXPECT_EQ(line.find("nan"), std::string::npos) << name << ": " << line;
    EXPECT_EQ(line.find("inf"), std::string::npos) << name << ": " << line;
  }
  EXPECT_EQ(lines, frames) << name;
}

/// Where drive() put sweep i: (step * i, 0, 0), level and facing +x.
std::vector<double> driven_x(int frames) {
  std::vector<double> x;
  for (int i = 0; i < frames; ++i) x.push_back(kStep * i);
  return x;
}

// Bounds from the ground truth: on the undamaged street every frame's position is within
// 0.044 m of the truth and its rotation within 0.001 degrees (measured), so a damaged scene
// that is still tracked must stay within 0.1 m and 0.3 degrees of it at every frame.
constexpr double kMaxPositionError = 0.1;  // metres
constexpr double kMaxAngleError = 0.005;   // radians

void expect_tracked(const RunSummary& s, const std::vector<double>& truth_x,
                    const std::string& name) {
  ASSERT_EQ(s.trajectory.size(), truth_x.size()) << name;
  for (std::size_t i = 0; i < truth_x.size(); ++i) {
    const Eigen::Isometry3d& pose = s.trajectory[i].pose;
    const double error = (pose.translation() - Eigen::Vector3d(truth_x[i], 0.0, 0.0)).norm();
    EXPECT_LE(error, kMaxPositionError) << name << ": frame " << i;
    EXPECT_LE(Eigen::AngleAxisd(pose.linear()).angle(), kMaxAngleError) << name << ": frame " << i;
  }
}

// A scene without the features to match: every frame after the first must be reported as
// skipped, and each holds the last matched pose (the origin) instead of inventing motion, so
// the error is exactly the distance driven blind, never more.
void expect_held_while_blind(const RunSummary& s, const std::string& name) {
  EXPECT_EQ(s.skipped_frames, static_cast<std::size_t>(kFrames - 1)) << name;
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    const Eigen::Isometry3d& pose = s.trajectory[i].pose;
    EXPECT_LE(pose.translation().norm(), 0.05) << name << ": frame " << i;
    EXPECT_LE(Eigen::AngleAxisd(pose.linear()).angle(), kMaxAngleError) << name << ": frame " << i;
  }
}

// The control: without damage the generator's street is tracked (so the scenes below test
// the pipeline's handling of damage, not a scene it could never follow).
TEST(HostileScenes, UndamagedStreetIsTracked) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  const RunSummary s = run(seq, "street");
  expect_sane(s, kFrames, "street");
  expect_tracked(s, driven_x(kFrames), "street");
}

TEST(HostileScenes, EmptyScanInTheMiddle) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  seq.frames[kFrames / 2].clear();  // a 0-byte .bin: the sensor sent nothing
  const RunSummary s = run(seq, "empty_scan");
  expect_sane(s, kFrames, "empty_scan");
  EXPECT_GE(s.skipped_frames, 1U);
  expect_tracked(s, driven_x(kFrames), "empty_scan");
}

TEST(HostileScenes, ScanWithAHandfulOfPoints) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  auto& frame = seq.frames[kFrames / 2];
  frame.resize(5);
  const RunSummary s = run(seq, "handful");
  expect_sane(s, kFrames, "handful");
  EXPECT_GE(s.skipped_frames, 1U);
  expect_tracked(s, driven_x(kFrames), "handful");
}

TEST(HostileScenes, AllGroundOpenField) {
  Scene field;  // ground only: x, y and yaw are unobservable
  Sequence seq = hostile::drive(field, kFrames, kStep);
  for (const char* method : {"lego", "refined", "gpf"}) {
    const std::string name = std::string("open_field_") + method;
    const RunSummary s = run(seq, name, method);
    expect_sane(s, kFrames, name);
    expect_held_while_blind(s, name);
  }
}

TEST(HostileScenes, FeaturelessCorridorDegenerateAlongItsAxis) {
  Scene corridor;
  corridor.walls_y = {-1.5, 1.5};
  corridor.ceiling = true;
  Sequence seq = hostile::drive(corridor, kFrames, kStep);
  const RunSummary s = run(seq, "corridor");
  expect_sane(s, kFrames, "corridor");
  // Every matched frame reports its weak direction. (The undamaged street reports as many
  // degenerate frames, so the count alone does not single out the corridor's axis.)
  EXPECT_EQ(s.degenerate_frames, static_cast<std::size_t>(kFrames - 1));
  // Across the corridor and in height the walls and floor pin the pose down; along the axis
  // nothing is observable, and the estimate must not run ahead of the truth.
  const std::vector<double> truth = driven_x(kFrames);
  for (std::size_t i = 0; i < s.trajectory.size(); ++i) {
    const Eigen::Vector3d t = s.trajectory[i].pose.translation();
    EXPECT_NEAR(t.y(), 0.0, 0.05) << "frame " << i;
    EXPECT_NEAR(t.z(), 0.0, 0.05) << "frame " << i;
    EXPECT_GE(t.x(), -0.05) << "frame " << i;
    EXPECT_LE(t.x(), truth[i] + 0.05) << "frame " << i;
    EXPECT_LE(Eigen::AngleAxisd(s.trajectory[i].pose.linear()).angle(), kMaxAngleError);
  }
}

TEST(HostileScenes, SensorSeesOnlyCeiling) {
  Scene hall;
  hall.ground = false;  // the downward beams see nothing (a black floor, a stairwell)
  hall.ceiling = true;
  hall.ceiling_z = 3.0;
  Sequence seq = hostile::drive(hall, kFrames, kStep);
  const RunSummary s = run(seq, "ceiling");
  expect_sane(s, kFrames, "ceiling");
  expect_held_while_blind(s, "ceiling");
}

TEST(HostileScenes, DuplicatedFrames) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  // The logger wrote frames 5 and 6 twice each (new stamps, same points).
  seq.frames[6] = seq.frames[5];
  seq.frames[8] = seq.frames[7];
  const RunSummary s = run(seq, "duplicated");
  expect_sane(s, kFrames, "duplicated");
  // A repeated sweep was taken where the first one was.
  std::vector<double> truth = driven_x(kFrames);
  truth[6] = truth[5];
  truth[8] = truth[7];
  expect_tracked(s, truth, "duplicated");
}

TEST(HostileScenes, FrameWithAllPointsAtMaxRange) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  // A sphere at exactly the configured max range (100 m): a fogged or blinded sensor.
  auto& frame = seq.frames[kFrames / 2];
  for (Point& p : frame) {
    const float r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    p.x *= 100.F / r;
    p.y *= 100.F / r;
    p.z *= 100.F / r;
  }
  const RunSummary s = run(seq, "max_range");
  expect_sane(s, kFrames, "max_range");
  EXPECT_GE(s.skipped_frames, 1U);
  expect_tracked(s, driven_x(kFrames), "max_range");
}

TEST(HostileScenes, TimeJumpOfTenSeconds) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  for (int i = kFrames / 2; i < kFrames; ++i) seq.times[static_cast<std::size_t>(i)] += 10.0;
  const RunSummary s = run(seq, "time_jump");
  expect_sane(s, kFrames, "time_jump");
  EXPECT_NEAR(s.trajectory[kFrames / 2].stamp - s.trajectory[kFrames / 2 - 1].stamp, 10.1, 1e-9);
  // The sensor still moved 0.5 m between the two sweeps; a velocity model that scaled the
  // prediction by the gap would put it 50 m away.
  expect_tracked(s, driven_x(kFrames), "time_jump");
}

}  // namespace
}  // namespace lidar_slam
