// `lidar_slam run` as a user calls it: exit codes, refusal to overwrite, determinism, SIGINT.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "integration/cli_process.h"
#include "lidar_slam/io/trajectory_io.h"
#include "process_scratch.h"

namespace {

namespace fs = std::filesystem;
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml";

const lidar_slam::testing::ProcessScratch process_scratch("lidar_slam_test_run_cli_");
const fs::path& scratch_root() { return process_scratch.root(); }

fs::path scratch(const std::string& name) {
  const fs::path p = scratch_root() / name;
  fs::remove_all(p);
  return p;
}

int run(const std::string& args) {
  const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " run --quiet --config " + kConfig +
                          " --input " + kDrive + " " + args + " 2>/dev/null";
  return lidar_slam::testing::shell_exit_code(cmd.c_str());
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t lines(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// The second run on two threads (frames read and front-ended while the back end works on
// earlier ones): the same bytes as one thread.
TEST(RunCli, SameInputTwiceOnOneAndTwoThreadsGivesByteIdenticalTrajectories) {
  const fs::path a = scratch("a");
  const fs::path b = scratch("b");
  ASSERT_EQ(run("--frames 0:25 --out " + a.string()), 0);
  // The count N is 0:N; the second run on two threads.
  ASSERT_EQ(run("--frames 25 --jobs 2 --out " + b.string()), 0);
  EXPECT_EQ(lines(a / "trajectory.kitti"), 25U);
  EXPECT_EQ(slurp(a / "trajectory.kitti"), slurp(b / "trajectory.kitti"));
  EXPECT_EQ(slurp(a / "trajectory.tum"), slurp(b / "trajectory.tum"));
  EXPECT_EQ(slurp(a / "config.yaml"), slurp(b / "config.yaml"));
}

TEST(RunCli, RefusesANonEmptyFolderUnlessForced) {
  const fs::path out = scratch("busy");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "another run\n";
  EXPECT_EQ(run("--frames 0:3 --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out / "run.json"));
  // Not an earlier run (no run.json): --force does not delete it either.
  EXPECT_EQ(run("--frames 0:3 --force --out " + out.string()), 2);
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  // An earlier run is replaced as a whole with --force, and only with it.
  const fs::path earlier = scratch("earlier");
  ASSERT_EQ(run("--frames 0:5 --out " + earlier.string()), 0);
  EXPECT_EQ(run("--frames 0:3 --out " + earlier.string()), 2);
  EXPECT_EQ(lines(earlier / "trajectory.kitti"), 5U);
  EXPECT_EQ(run("--frames 0:3 --force --out " + earlier.string()), 0);
  EXPECT_EQ(lines(earlier / "trajectory.kitti"), 3U);
}

TEST(RunCli, BadArgumentsAreUsageErrors) {
  EXPECT_EQ(run("--frames 5:2 --out " + scratch("x").string()), 2);
  EXPECT_EQ(run("--frames abc --out " + scratch("x").string()), 2);
  EXPECT_EQ(run("--frames 500:600 --out " + scratch("x").string()), 2);
  EXPECT_EQ(run("--ground nope --out " + scratch("x").string()), 2);
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

// Scores a run's trajectory against the drive's OXTS, as the drift gate does.
nlohmann::json eval_against_oxts(const fs::path& run_dir) {
  const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " eval --config " + kConfig +
                          " --trajectory " + (run_dir / "trajectory.tum").string() + " --gps " +
                          kDrive + "/oxts --out " + (run_dir / "eval").string() +
                          " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return read_json(run_dir / "eval" / "result.json");
}

TEST(RunCli, StrideTwoRunsFramesZeroTwoFourAtTheirOwnTimesAndEvalScoresThemSo) {
  const fs::path every = scratch("stride1");
  const fs::path half = scratch("stride2");
  ASSERT_EQ(run("--frames 0:21 --out " + every.string()), 0);            // frames 0..20
  ASSERT_EQ(run("--stride 2 --frames 0:11 --out " + half.string()), 0);  // 0, 2, .., 20
  const lidar_slam::Trajectory a = lidar_slam::read_tum((every / "trajectory.tum").string());
  const lidar_slam::Trajectory b = lidar_slam::read_tum((half / "trajectory.tum").string());
  ASSERT_EQ(a.size(), 21U);
  ASSERT_EQ(b.size(), 11U);
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b[i].stamp, a[2 * i].stamp) << i;
  const nlohmann::json run_json = read_json(half / "run.json");
  EXPECT_EQ(run_json["stride"], 2);
  EXPECT_NE(run_json["time_source"].get<std::string>().find("stride 2"), std::string::npos);
  EXPECT_NE(run_json["command_line"].get<std::string>().find("--stride 2"), std::string::npos);

  // Both end at frame 20 (2 s, 6.74 m), so the reference spans the same metres and both end
  // at the same reference pose; a strided run stamped with its new indices' times would end
  // at frame 10, half way. The reference path through 11 poses is 0.17 mm shorter than
  // through 21; both runs end 0.337 m off (the reference's own uncertainty is 0.69 m there).
  const nlohmann::json ea = eval_against_oxts(every);
  const nlohmann::json eb = eval_against_oxts(half);
  EXPECT_EQ(ea["reference"]["frames_matched"], 21);
  EXPECT_EQ(eb["reference"]["frames_matched"], 11);
  const double distance = ea["distance_m"].get<double>();
  EXPECT_GT(distance, 6.0);
  EXPECT_NEAR(eb["distance_m"].get<double>(), distance, 1e-3 * distance);
  EXPECT_NEAR(eb["final_drift_m"].get<double>(), ea["final_drift_m"].get<double>(), 0.02);
}

TEST(RunCli, SaveMapWritesAPcd) {
  const fs::path out = scratch("map");
  ASSERT_EQ(run("--frames 0:3 --save-map --out " + out.string()), 0);
  const std::string pcd = slurp(out / "map.pcd");
  EXPECT_NE(pcd.find("FIELDS x y z"), std::string::npos);
  EXPECT_GT(pcd.size(), 1000U);
}

// A frame that cannot be read stops the run there on any number of threads: the frames
// before it are kept (marked incomplete), the same bytes, though with two threads the frames
// after it may already have been read when the back end reaches it.
TEST(RunCli, ABadFrameKeepsTheFramesBeforeItOnOneAndTwoThreads) {
  const fs::path input = scratch("bad_frame_input");
  fs::create_directories(input);
  const fs::path data = fs::path(kDrive) / "velodyne_points" / "data";
  for (int i = 0; i < 12; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%010d.pcd", i);
    fs::copy_file(data / name, input / name);
  }
  std::ofstream(input / "0000000007.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\n";
  std::string out[2], log[2];
  for (int jobs = 1; jobs <= 2; ++jobs) {
    out[jobs - 1] = scratch("bad_frame_" + std::to_string(jobs)).string();
    log[jobs - 1] = out[jobs - 1] + ".log";
    const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " run --quiet --config " + kConfig +
                            " --input " + input.string() + " --jobs " + std::to_string(jobs) +
                            " --out " + out[jobs - 1] + " 2>" + log[jobs - 1];
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << slurp(log[jobs - 1]);
    EXPECT_NE(slurp(log[jobs - 1]).find("0000000007.pcd"), std::string::npos)
        << slurp(log[jobs - 1]);
  }
  // A new folder keeps the unfinished run under its own name (StagedFolder, kKeepIfNew).
  const fs::path one = out[0], two = out[1];
  ASSERT_TRUE(fs::exists(one / "trajectory.kitti")) << one;
  EXPECT_EQ(lines(one / "trajectory.kitti"), 7U);
  EXPECT_EQ(slurp(one / "trajectory.kitti"), slurp(two / "trajectory.kitti"));
  EXPECT_EQ(slurp(one / "trajectory.tum"), slurp(two / "trajectory.tum"));
  EXPECT_EQ(nlohmann::json::parse(slurp(two / "run.json"))["complete"], false);
}

TEST(RunCli, SigintStopsAfterTheCurrentFrameAndMarksTheRunIncomplete) {
  const fs::path out = scratch("interrupted");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 2);
    execl(LIDAR_SLAM_BINARY, LIDAR_SLAM_BINARY, "run", "--quiet", "--config", kConfig.c_str(),
          "--input", kDrive.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Interrupt once the run is under way: its run.json (marked incomplete) is written just
  // before the frame loop, into the staging folder OUT.new-PID, and the whole drive takes
  // about three seconds even on a fast machine, so a third of a second later it is some
  // frames in. (A fixed wait of three seconds from the start let a fast run finish first.)
  const fs::path staging = out.string() + ".new-" + std::to_string(child);
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(staging / "run.json") &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  std::ifstream in(out / "run.json");
  const nlohmann::json run = nlohmann::json::parse(in);
  EXPECT_EQ(run["complete"], false);
  const std::size_t done = run["frames"].get<std::size_t>();
  EXPECT_LT(done, 154U);
  EXPECT_EQ(lines(out / "trajectory.kitti"), done);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_NE(entry.path().extension(), ".part") << "left a temporary file " << entry.path();
  }
}

}  // namespace
