// Scenes that break naive SLAM: missing, tiny, degenerate or repeated sweeps and a gap in
// time. None may crash or put a NaN into the trajectory; every frame keeps a pose. Each scene
// runs through run_slam exactly as `lidar_slam run` does, on .bin folders made by
// hostile_scene.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

double end_x(const RunSummary& s) { return s.trajectory.back().pose.translation().x(); }

// The control: without damage the generator's street is tracked (so the scenes below test
// the pipeline's handling of damage, not a scene it could never follow).
TEST(HostileScenes, UndamagedStreetIsTracked) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  const RunSummary s = run(seq, "street");
  expect_sane(s, kFrames, "street");
  EXPECT_NEAR(end_x(s), kStep * (kFrames - 1), 0.5);
}

TEST(HostileScenes, EmptyScanInTheMiddle) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  seq.frames[kFrames / 2].clear();  // a 0-byte .bin: the sensor sent nothing
  const RunSummary s = run(seq, "empty_scan");
  expect_sane(s, kFrames, "empty_scan");
  EXPECT_GE(s.skipped_frames, 1U);
}

TEST(HostileScenes, ScanWithAHandfulOfPoints) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  auto& frame = seq.frames[kFrames / 2];
  frame.resize(5);
  const RunSummary s = run(seq, "handful");
  expect_sane(s, kFrames, "handful");
  EXPECT_GE(s.skipped_frames, 1U);
}

TEST(HostileScenes, AllGroundOpenField) {
  Scene field;  // ground only: x, y and yaw are unobservable
  Sequence seq = hostile::drive(field, kFrames, kStep);
  for (const char* method : {"lego", "refined", "gpf"}) {
    const std::string name = std::string("open_field_") + method;
    const RunSummary s = run(seq, name, method);
    expect_sane(s, kFrames, name);
  }
}

TEST(HostileScenes, FeaturelessCorridorDegenerateAlongItsAxis) {
  Scene corridor;
  corridor.walls_y = {-1.5, 1.5};
  corridor.ceiling = true;
  Sequence seq = hostile::drive(corridor, kFrames, kStep);
  const RunSummary s = run(seq, "corridor");
  expect_sane(s, kFrames, "corridor");
  // Across the corridor and in height the walls and floor pin the pose down.
  for (const StampedPose& p : s.trajectory) {
    EXPECT_NEAR(p.pose.translation().y(), 0.0, 0.2);
    EXPECT_NEAR(p.pose.translation().z(), 0.0, 0.2);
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
}

TEST(HostileScenes, DuplicatedFrames) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  // The logger wrote frames 5 and 6 twice each (new stamps, same points).
  seq.frames[6] = seq.frames[5];
  seq.frames[8] = seq.frames[7];
  const RunSummary s = run(seq, "duplicated");
  expect_sane(s, kFrames, "duplicated");
  EXPECT_LT((s.trajectory[6].pose.translation() - s.trajectory[5].pose.translation()).norm(), 0.3);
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
}

TEST(HostileScenes, TimeJumpOfTenSeconds) {
  Sequence seq = hostile::drive(hostile::street(), kFrames, kStep);
  for (int i = kFrames / 2; i < kFrames; ++i) seq.times[static_cast<std::size_t>(i)] += 10.0;
  const RunSummary s = run(seq, "time_jump");
  expect_sane(s, kFrames, "time_jump");
  EXPECT_NEAR(s.trajectory[kFrames / 2].stamp - s.trajectory[kFrames / 2 - 1].stamp, 10.1, 1e-9);
  // The sensor still moved 0.5 m between the two sweeps; a velocity model that scaled the
  // prediction by the gap would put it 50 m away.
  EXPECT_NEAR(end_x(s), kStep * (kFrames - 1), 1.0);
}

}  // namespace
}  // namespace lidar_slam
